// Distribution functions for the diagnosis's tests, and the noise statistics of repeated
// trials whose samples are strongly correlated in time.
#pragma once

#include <cstddef>
#include <vector>

namespace armfit {

/// P(Z > z) for a standard normal Z.
double normal_sf(double z);

/// P(X > x) for X ~ chi^2 with k > 0 degrees of freedom (k need not be an integer):
/// the regularised upper incomplete gamma function Q(k/2, x/2).
double chi2_sf(double x, double k);

/// P(X > f) for X ~ F(d1, d2): the regularised incomplete beta I_{d2/(d2 + d1 f)}(d2/2, d1/2).
double f_sf(double f, double d1, double d2);

/// P(|T| > t) for T ~ Student's t with nu > 0 degrees of freedom: I_{nu/(nu+t^2)}(nu/2, 1/2).
double t_sf_two_sided(double t, double nu);

/// Regularised incomplete beta function I_x(a, b), a, b > 0, x in [0, 1].
double incomplete_beta(double x, double a, double b);

/// Regularised lower incomplete gamma function P(a, x), a > 0, x >= 0.
double incomplete_gamma_p(double a, double x);

/// Centred moving average of v over +-half_width samples (shorter at the ends).
std::vector<double> moving_average(const std::vector<double>& v, std::size_t half_width);

/// Integrated autocorrelation time [samples] of several equally long series (e.g. trials'
/// deviations from their mean, each standardised), tau = 1 + 2 sum_{L>=1} rho(L), summed while
/// rho(L) > 0.05 (the initial positive sequence), at least 1 and at most the length / 2:
/// N correlated samples carry the information of N / tau independent ones.
double integrated_autocorrelation_time(const std::vector<std::vector<double>>& series);

/// The autocorrelation function rho(0..) of the same series, cut to zero from the first lag
/// where it falls below 0.05 (so rho.size() - 1 is the last correlated lag).
std::vector<double> autocorrelation(const std::vector<std::vector<double>>& series);

}  // namespace armfit
