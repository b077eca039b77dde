// Geometry of the nine-muscle elbow (Wojnicz & Wittbrodt, Part II, sec. 2, eq. 3): each
// muscle is a chain of straight segments through 3-D points, from its origin on the humerus
// (or scapula) through via points to its insertion on the forearm. The forearm turns about
// one hinge axis k through the elbow centre; alpha is the flexion angle, 0 at the data's full
// extension, positive in flexion.
//
// Departures from the paper, each decided in docs/nine-muscle-model.md:
// - the hinge is the data's anatomical axis k (3.5 deg from the paper's Y); every point's
//   coordinate along Y is therefore not constant, as eq. 3's planar projection assumes;
// - a path has via points where the data give them; eq. 3's single line In-Or would make
//   the triceps a flexor past 120 deg (docs/nine-muscle-data.md, finding 4). The moment arm
//   r = -dl/dalpha of the path is what eq. 3's cos(gamma_x) z_in - cos(gamma_z) x_in is for
//   one segment crossing a Y hinge, so the equation of motion keeps its form.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace armfit::nine_muscle {

template <typename T>
using Vec3 = std::array<T, 3>;

namespace detail {
// The scalar type of a product of T and U: the one that is not double (an AD type), so that
// dot and cross return plain scalars, never an expression template of temporaries (Eigen's
// AutoDiffScalar products are expression types that do not convert into each other).
template <typename T, typename U>
struct ProductScalar {
  using type = T;
};
template <typename U>
struct ProductScalar<double, U> {
  using type = U;
};
}  // namespace detail

template <typename T, typename U>
typename detail::ProductScalar<T, U>::type dot(const Vec3<T>& a, const Vec3<U>& b) {
  using R = typename detail::ProductScalar<T, U>::type;
  R r = R(a[0] * b[0]);
  r += R(a[1] * b[1]);
  r += R(a[2] * b[2]);
  return r;
}

template <typename T, typename U>
Vec3<typename detail::ProductScalar<T, U>::type> cross(const Vec3<T>& a, const Vec3<U>& b) {
  using R = typename detail::ProductScalar<T, U>::type;
  return Vec3<R>{R(a[1] * b[2]) - R(a[2] * b[1]), R(a[2] * b[0]) - R(a[0] * b[2]), R(a[0] * b[1]) - R(a[1] * b[0])};
}

/// cos(alpha) and sin(alpha) of the flexion angle, computed once for every point of every path.
template <typename T>
struct Rotation {
  T c, s;
  explicit Rotation(const T& alpha) {
    using std::cos;
    using std::sin;
    c = cos(alpha);
    s = sin(alpha);
  }
};

/// Rodrigues' rotation of p (forearm frame) by angle alpha [rad] about the unit axis k:
/// R p = p cos(alpha) + (k x p) sin(alpha) + k (k . p)(1 - cos(alpha)).
template <typename T>
Vec3<T> rotate(const Vec3<double>& k, const Rotation<T>& rot, const Vec3<double>& p) {
  const Vec3<double> kxp = cross(k, p);
  const double kp = dot(k, p);
  Vec3<T> r;
  for (int i = 0; i < 3; ++i) r[i] = T(p[i]) * rot.c + T(kxp[i]) * rot.s + T(k[i] * kp) * (T(1) - rot.c);
  return r;
}
template <typename T>
Vec3<T> rotate(const Vec3<double>& k, const T& alpha, const Vec3<double>& p) {
  return rotate(k, Rotation<T>(alpha), p);
}

/// One point of a muscle path: coordinates in the humerus-elbow frame for a point on the
/// humerus or scapula, in the forearm frame for a point on the ulna, radius or hand.
struct PathPoint {
  Vec3<double> p{};         ///< [m], |p| < 1
  bool on_forearm = false;  ///< moves with the forearm (rotated by alpha about k)
};

/// Length of a path and its first two derivatives by alpha at one angle.
template <typename T>
struct PathState {
  T l;    ///< path length l_i [m], > 0
  T dl;   ///< dl_i/dalpha [m/rad]; the moment arm is r_i = -dl_i/dalpha (flexor > 0)
  T d2l;  ///< d^2 l_i/dalpha^2 [m/rad^2]
};

/// Path length and its derivatives, summed over the segments a -> b:
///   s = |b - a|,  ds/dalpha = u . (b' - a'),
///   d^2 s/dalpha^2 = (|b' - a'|^2 - (u . (b' - a'))^2) / s + u . (b'' - a''),
/// with u = (b - a)/s, p' = k x p and p'' = k x (k x p) for a rotated forearm point, 0 for a
/// humerus point. Analytic, so exact for any scalar type T (an AD type differentiates it).
template <typename T>
PathState<T> path_state(const std::vector<PathPoint>& path, const Vec3<double>& k, const Rotation<T>& rot) {
  using std::sqrt;
  PathState<T> out{T(0), T(0), T(0)};
  Vec3<T> a{}, a1{}, a2{};
  for (std::size_t n = 0; n < path.size(); ++n) {
    Vec3<T> b{}, b1{}, b2{};
    if (path[n].on_forearm) {
      b = rotate(k, rot, path[n].p);
      b1 = cross(k, b);
      b2 = cross(k, b1);
    } else {
      for (int i = 0; i < 3; ++i) b[i] = T(path[n].p[i]);
      b1 = b2 = Vec3<T>{T(0), T(0), T(0)};
    }
    if (n > 0) {
      Vec3<T> d, d1, d2;
      for (int i = 0; i < 3; ++i) {
        d[i] = b[i] - a[i];
        d1[i] = b1[i] - a1[i];
        d2[i] = b2[i] - a2[i];
      }
      const T s = sqrt(dot(d, d));
      const T ud1 = dot(d, d1) / s;
      out.l += s;
      out.dl += ud1;
      out.d2l += (dot(d1, d1) - ud1 * ud1) / s + dot(d, d2) / s;
    }
    a = b;
    a1 = b1;
    a2 = b2;
  }
  return out;
}
template <typename T>
PathState<T> path_state(const std::vector<PathPoint>& path, const Vec3<double>& k, const T& alpha) {
  return path_state(path, k, Rotation<T>(alpha));
}

}  // namespace armfit::nine_muscle
