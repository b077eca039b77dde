#include "diagnose/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace armfit {

double normal_sf(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

namespace {

// Continued fraction of the incomplete beta (modified Lentz), for x < (a + 1) / (a + b + 2).
double beta_continued_fraction(double x, double a, double b) {
  constexpr double tiny = 1e-300, eps = 1e-15;
  double c = 1, d = 1 - (a + b) * x / (a + 1);
  if (std::fabs(d) < tiny) d = tiny;
  d = 1 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a + m2 - 1) * (a + m2));
    d = 1 + aa * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1 + aa / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1));
    d = 1 + aa * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1 + aa / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1) < eps) break;
  }
  return h;
}

// Q(a, x) = 1 - P(a, x) by its continued fraction (modified Lentz), for x >= a + 1.
double gamma_q_continued_fraction(double a, double x) {
  constexpr double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1) < 1e-16) break;
  }
  return std::exp(a * std::log(x) - x - std::lgamma(a)) * h;
}

}  // namespace

double incomplete_beta(double x, double a, double b) {
  if (!(x > 0)) return 0;
  if (!(x < 1)) return 1;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) +
                           b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1) / (a + b + 2)) return front * beta_continued_fraction(x, a, b) / a;
  return 1 - front * beta_continued_fraction(1 - x, b, a) / b;
}

double incomplete_gamma_p(double a, double x) {
  if (!(x > 0)) return 0;
  const double log_front = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1) {  // series
    double sum = 1 / a, term = sum;
    for (int n = 1; n < 1000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::fabs(term) < std::fabs(sum) * 1e-16) break;
    }
    return std::min(1.0, sum * std::exp(log_front));
  }
  return std::max(0.0, 1 - gamma_q_continued_fraction(a, x));
}

double chi2_sf(double x, double k) {
  if (!(k > 0)) return std::numeric_limits<double>::quiet_NaN();
  if (!(x > 0)) return 1;
  const double a = k / 2, z = x / 2;
  if (z < a + 1) return 1 - incomplete_gamma_p(a, z);
  return gamma_q_continued_fraction(a, z);  // directly: accurate far in the tail
}

double f_sf(double f, double d1, double d2) {
  if (!(d1 > 0) || !(d2 > 0)) return std::numeric_limits<double>::quiet_NaN();
  if (!(f > 0)) return 1;
  return incomplete_beta(d2 / (d2 + d1 * f), d2 / 2, d1 / 2);
}

double t_sf_two_sided(double t, double nu) {
  if (!(nu > 0)) return std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(t)) return 0;
  return incomplete_beta(nu / (nu + t * t), nu / 2, 0.5);
}

std::vector<double> moving_average(const std::vector<double>& v, std::size_t half_width) {
  const std::size_t n = v.size();
  std::vector<double> out(n, 0.0), prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + v[i];
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i >= half_width ? i - half_width : 0;
    const std::size_t b = std::min(n, i + half_width + 1);
    out[i] = (prefix[b] - prefix[a]) / static_cast<double>(b - a);
  }
  return out;
}

std::vector<double> autocorrelation(const std::vector<std::vector<double>>& series) {
  std::size_t n = 0;
  for (const auto& s : series) n = std::max(n, s.size());
  std::vector<double> rho{1.0};
  if (n < 4) return rho;
  auto lag_sum = [&](std::size_t lag) {
    double sum = 0;
    for (const auto& s : series)
      for (std::size_t k = 0; k + lag < s.size(); ++k) sum += s[k] * s[k + lag];
    return sum;
  };
  const double c0 = lag_sum(0);
  if (!(c0 > 0)) return rho;
  for (std::size_t lag = 1; lag < n / 2; ++lag) {
    // Normalised by the pairs available at this lag.
    const double r = lag_sum(lag) / c0 * static_cast<double>(n) / static_cast<double>(n - lag);
    if (!(r > 0.05)) break;
    rho.push_back(std::min(r, 1.0));
  }
  return rho;
}

double integrated_autocorrelation_time(const std::vector<std::vector<double>>& series) {
  std::size_t n = 0;
  for (const auto& s : series) n = std::max(n, s.size());
  if (n < 4) return 1;
  const std::vector<double> rho = autocorrelation(series);
  double tau = 1;
  for (std::size_t lag = 1; lag < rho.size(); ++lag) tau += 2 * rho[lag];
  return std::clamp(tau, 1.0, static_cast<double>(n) / 2);
}

}  // namespace armfit
