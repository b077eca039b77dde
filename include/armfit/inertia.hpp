// Moment of inertia of forearm + hand + hand load about the elbow (journal eq. 12).
#pragma once

#include "armfit/parameters.hpp"

namespace armfit {

/// J = m_arm r_arm^2 / 4 + m_arm l_arm^2 / 3 + m_load d_load^2   (journal eq. 12)
/// Forearm and hand as a uniform cylinder rotating about one end, the load as a point mass.
/// m_load [kg] >= 0; returns [kg m^2].
template <typename T>
T inertia_eq12(const ArmGeometry<T>& a, const T& m_load) {
  return a.m_arm * a.r_arm * a.r_arm / T(4) + a.m_arm * a.l_arm * a.l_arm / T(3) +
         m_load * a.d_load * a.d_load;
}

}  // namespace armfit
