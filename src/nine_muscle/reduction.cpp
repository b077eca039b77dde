#include "nine_muscle/reduction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "armfit/muscle.hpp"
#include "pipeline/pipeline.hpp"

namespace armfit::nine_muscle {

namespace {

std::vector<double> range_angles(const LumpingRange& r) {
  if (r.points < 2 || !(r.alpha_hi > r.alpha_lo)) throw std::invalid_argument("LumpingRange: need points >= 2, hi > lo");
  std::vector<double> a(static_cast<std::size_t>(r.points));
  for (int k = 0; k < r.points; ++k) a[static_cast<std::size_t>(k)] = r.alpha_lo + (r.alpha_hi - r.alpha_lo) * k / (r.points - 1);
  return a;
}

double moment_arm(const MuscleSpec& mu, const Vec3<double>& k, double alpha) {
  return -path_state(mu.path, k, alpha).dl;
}

double sum_group(const NineMuscleModel& m, const std::vector<Group>& groups, Group g, double alpha, bool damping) {
  if (groups.size() != m.muscles.size()) throw std::invalid_argument("lumped: one group per muscle needed");
  double s = 0;
  for (std::size_t i = 0; i < m.muscles.size(); ++i) {
    if (groups[i] != g) continue;
    const double r = moment_arm(m.muscles[i], m.k, alpha);
    const double c = damping ? series_damping(m.muscles[i].chain) : series_stiffness(m.muscles[i].chain);
    s += c * r * r;
  }
  return s;
}

// Least-squares scale c minimising sum (y - c x)^2, and the relative RMS residual.
std::pair<double, double> ls_scale(const std::vector<double>& y, const std::vector<double>& x) {
  double xy = 0, xx = 0, yy = 0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    xy += x[k] * y[k];
    xx += x[k] * x[k];
    yy += y[k] * y[k];
  }
  const double c = xx > 0 ? xy / xx : 0;
  double rr = 0;
  for (std::size_t k = 0; k < y.size(); ++k) rr += (y[k] - c * x[k]) * (y[k] - c * x[k]);
  return {c, yy > 0 ? std::sqrt(rr / yy) : 0};
}

double rel_rms(const std::vector<double>& model, const std::vector<double>& target) {
  double rr = 0, tt = 0;
  for (std::size_t k = 0; k < model.size(); ++k) {
    rr += (model[k] - target[k]) * (model[k] - target[k]);
    tt += target[k] * target[k];
  }
  return tt > 0 ? std::sqrt(rr / tt) : 0;
}

}  // namespace

LumpingRange journal_range(const JointLimits<double>& limits) {
  LumpingRange r;
  r.alpha_lo = M_PI - limits.theta_lim1;
  r.alpha_hi = M_PI - limits.theta_lim2;
  return r;
}

std::vector<Group> muscle_groups(const NineMuscleModel& m, const LumpingRange& range) {
  const std::vector<double> a = range_angles(range);
  std::vector<Group> g(m.muscles.size());
  for (std::size_t i = 0; i < m.muscles.size(); ++i) {
    double integral = 0;  // trapezoid
    for (std::size_t k = 0; k + 1 < a.size(); ++k)
      integral += 0.5 * (moment_arm(m.muscles[i], m.k, a[k]) + moment_arm(m.muscles[i], m.k, a[k + 1])) * (a[k + 1] - a[k]);
    g[i] = integral > 0 ? Group::flexor : Group::extensor;
  }
  return g;
}

double series_damping(const ChainParams& c) {
  const double Ks = series_stiffness(c);
  double s = 0;
  for (int j = 0; j < 5; ++j) s += c.L[static_cast<std::size_t>(j)] / (c.K[static_cast<std::size_t>(j)] * c.K[static_cast<std::size_t>(j)]);
  return Ks * Ks * s;
}

double lumped_stiffness(const NineMuscleModel& m, const std::vector<Group>& groups, Group g, double alpha) {
  return sum_group(m, groups, g, alpha, false);
}

double lumped_damping(const NineMuscleModel& m, const std::vector<Group>& groups, Group g, double alpha) {
  return sum_group(m, groups, g, alpha, true);
}

double two_muscle_arm_squared(const ArmGeometry<double>& arm, Group g, double alpha) {
  const MusclePath<double> p = muscle_path(g == Group::flexor ? Muscle::biceps : Muscle::triceps, arm, M_PI - alpha);
  return p.dl * p.dl;
}

NaturalAngle natural_length_alpha(const ArmGeometry<double>& arm, Group g) {
  const Muscle mu = g == Group::flexor ? Muscle::biceps : Muscle::triceps;
  const auto excess = [&](double theta) {
    return bulk_length(mu, arm, muscle_path(mu, arm, theta).l) - natural_length(mu, arm);
  };
  double lo = 0, hi = M_PI;
  const double flo = excess(lo), fhi = excess(hi);
  NaturalAngle out;
  if (flo * fhi > 0) {
    out.reached = false;
    out.alpha = M_PI - (std::abs(flo) < std::abs(fhi) ? lo : hi);
    return out;
  }
  for (int it = 0; it < 200 && hi - lo > 1e-14; ++it) {
    const double mid = 0.5 * (lo + hi);
    if ((excess(mid) > 0) == (flo > 0))
      lo = mid;
    else
      hi = mid;
  }
  out.alpha = M_PI - 0.5 * (lo + hi);
  return out;
}

TwoFromNine two_from_nine(const NineMuscleModel& m, const std::vector<Group>& groups, const ArmGeometry<double>& arm,
                          const LumpingRange& range, const PassiveParams<double>& base) {
  const std::vector<double> a = range_angles(range);
  TwoFromNine out;
  out.params = base;
  double km[2], bm[2];
  for (int gi = 0; gi < 2; ++gi) {
    const Group g = static_cast<Group>(gi);
    std::vector<double> A(a.size()), k(a.size()), b(a.size());
    for (std::size_t n = 0; n < a.size(); ++n) {
      A[n] = two_muscle_arm_squared(arm, g, a[n]);
      k[n] = lumped_stiffness(m, groups, g, a[n]);
      b[n] = lumped_damping(m, groups, g, a[n]);
    }
    const auto [ck, rk] = ls_scale(k, A);
    const auto [cb, rb] = ls_scale(b, A);
    km[gi] = ck;
    bm[gi] = cb;
    out.rel_rms_k[gi] = rk;
    out.rel_rms_b[gi] = rb;
  }
  out.params.k_m1 = km[0];
  out.params.b_m1 = bm[0];
  out.params.k_m2 = km[1];
  out.params.b_m2 = bm[1];
  out.params.b_arm = m.b_arm;
  out.params.k_lim = M_E * m.ligament.K_lig / m.ligament.w;
  return out;
}

NineFromTwo nine_from_two(const MuscleData& d, const Subject& s, const PassiveParams<double>& two,
                          const LumpingRange& range, const NinePassiveParams& base, double ligament_depth) {
  if (!(ligament_depth > 0)) throw std::invalid_argument("nine_from_two: ligament_depth must be > 0");
  const std::vector<double> a = range_angles(range);
  NineFromTwo out;
  const std::size_t n = d.muscles.size();
  NinePassiveParams p0 = base;
  if (p0.kappa.empty()) p0.kappa.assign(n, NinePassiveParams::default_kappa);
  if (p0.eta.empty()) p0.eta.assign(n, NinePassiveParams::default_eta);
  // The geometry (and so the groups) does not depend on the parameters.
  const NineMuscleModel geo = make_nine_muscle_model(d, s, Experiment::extension_vertical, 0, p0);
  out.groups = muscle_groups(geo, range);
  std::vector<std::vector<double>> r2(n, std::vector<double>(a.size()));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < a.size(); ++k) {
      const double r = moment_arm(geo.muscles[i], geo.k, a[k]);
      r2[i][k] = r * r;
    }
  const double km[2] = {two.k_m1, two.k_m2};
  const double bm[2] = {two.b_m1, two.b_m2};
  for (int gi = 0; gi < 2; ++gi) {
    const Group g = static_cast<Group>(gi);
    std::vector<double> A(a.size());
    double AA = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      A[k] = two_muscle_arm_squared(s.arm, g, a[k]);
      AA += A[k] * A[k];
    }
    // Projection of a group curve onto A: sum c A / sum A^2 (what two_from_nine computes).
    const auto projection = [&](double kappa, double eta, bool damping) {
      double acc = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (out.groups[i] != g) continue;
        const ChainParams ch = default_chain(d.muscles[i], kappa, eta);
        const double coef = damping ? series_damping(ch) : series_stiffness(ch);
        for (std::size_t k = 0; k < a.size(); ++k) acc += coef * r2[i][k] * A[k];
      }
      return acc / AA;
    };
    const auto curve = [&](double kappa, double eta, bool damping) {
      std::vector<double> c(a.size(), 0.0);
      for (std::size_t i = 0; i < n; ++i) {
        if (out.groups[i] != g) continue;
        const ChainParams ch = default_chain(d.muscles[i], kappa, eta);
        const double coef = damping ? series_damping(ch) : series_stiffness(ch);
        for (std::size_t k = 0; k < a.size(); ++k) c[k] += coef * r2[i][k];
      }
      return c;
    };
    // kappa: bisection on log kappa for projection(kappa) = k_m (monotone increasing).
    double lo = std::log(1e-9), hi = std::log(1e4);
    if (!(km[gi] > 0)) throw std::invalid_argument("nine_from_two: k_m of each group must be > 0");
    for (int it = 0; it < 200 && hi - lo > 1e-13; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (projection(std::exp(mid), NinePassiveParams::default_eta, false) < km[gi])
        lo = mid;
      else
        hi = mid;
    }
    const double kappa = std::exp(0.5 * (lo + hi));
    // eta: the damping projection is affine in eta.
    const double p0b = projection(kappa, 0.0, true), p1b = projection(kappa, 1.0, true);
    const double eta = p1b > p0b ? std::max(0.0, (bm[gi] - p0b) / (p1b - p0b)) : 0.0;
    out.kappa[gi] = kappa;
    out.eta[gi] = eta;
    std::vector<double> tk(a.size()), tb(a.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      tk[k] = km[gi] * A[k];
      tb[k] = bm[gi] * A[k];
    }
    out.rel_rms_k[gi] = rel_rms(curve(kappa, NinePassiveParams::default_eta, false), tk);
    out.rel_rms_b[gi] = rel_rms(curve(kappa, eta, true), tb);
    for (std::size_t i = 0; i < n; ++i)
      if (out.groups[i] == g) {
        p0.kappa[i] = kappa;
        p0.eta[i] = eta;
      }
  }
  out.params = p0;
  out.params.b_arm = two.b_arm;
  out.params.w_lig = ligament_depth;
  out.params.K_lig = two.k_lim * ligament_depth / M_E;
  return out;
}

Start natural_length_start(const NineMuscleModel& m, const std::vector<Group>& groups, const double alpha_nat[2],
                           double alpha0) {
  const std::size_t n = m.muscles.size();
  if (groups.size() != n) throw std::invalid_argument("natural_length_start: one group per muscle needed");
  Start st;
  st.l0.resize(n);
  st.y.assign(static_cast<std::size_t>(m.state_size()), 0.0);
  st.taut.assign(n, 0);
  st.y[0] = alpha0;
  std::vector<char> undecided(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int gi = static_cast<int>(groups[i]);
    st.l0[i] = path_state(m.muscles[i].path, m.k, alpha_nat[gi]).l;
    const double u0 = path_state(m.muscles[i].path, m.k, alpha0).l - st.l0[i];
    if (u0 > 0) {
      const auto s = chain_at_rest(m.muscles[i].chain, u0);
      std::copy(s.begin(), s.end(), st.y.begin() + static_cast<std::ptrdiff_t>(2 + chain_states * i));
      st.taut[i] = 1;
    } else if (u0 == 0) {
      undecided[i] = 1;
    }
  }
  // A muscle exactly at its reference length: taut when the start's acceleration lengthens it.
  std::vector<double> dy(st.y.size());
  Inputs<double> in;
  rhs(m, st.l0.data(), st.taut.data(), st.y.data(), in, dy.data());
  for (std::size_t i = 0; i < n; ++i)
    if (undecided[i]) st.taut[i] = path_state(m.muscles[i].path, m.k, alpha0).dl * dy[1] > 0 ? 1 : 0;
  return st;
}

}  // namespace armfit::nine_muscle

// ---- Comparison on a subject's recordings ---------------------------------------------

namespace armfit::nine_muscle {

namespace {

double mae_over(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k)
    if (std::isfinite(a[k]) && std::isfinite(b[k])) {
      s += std::abs(a[k] - b[k]);
      ++n;
    }
  return n ? s / static_cast<double>(n) : std::nan("");
}

std::string num(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

ReductionComparison compare_reduction(const MuscleData& d, const Subject& s,
                                      const std::vector<ConfigurationAverage>& averages,
                                      const PassiveParams<double>& two, const std::string& params_source,
                                      const ReductionOptions& o) {
  if (!(o.window_s > 0)) throw std::invalid_argument("compare_reduction: window_s must be > 0");
  ReductionComparison out;
  out.subject = s.name;
  out.params_source = params_source;
  out.two = two;
  out.range = o.range ? *o.range : journal_range(s.limits);
  out.nine = nine_from_two(d, s, two, out.range, o.base, o.ligament_depth);
  for (const auto& m : d.muscles) out.muscles.push_back(m.name);
  out.alpha_nat[0] = natural_length_alpha(s.arm, Group::flexor);
  out.alpha_nat[1] = natural_length_alpha(s.arm, Group::extensor);
  const double alpha_nat[2] = {out.alpha_nat[0].alpha, out.alpha_nat[1].alpha};
  {
    const NineMuscleModel m = make_nine_muscle_model(d, s, Experiment::extension_vertical, 0, out.nine.params);
    out.round_trip = two_from_nine(m, out.nine.groups, s.arm, out.range, two);
  }
  Simulator sim2(o.two);
  NineMuscleSimulator sim9(o.nine);
  double sums[5] = {0, 0, 0, 0, 0};
  std::size_t counted = 0;
  for (const ConfigurationAverage& av : averages) {
    ReductionRow row;
    row.experiment = av.experiment;
    row.load_kg = av.load_kg;
    row.n_trials = av.n_trials;
    row.theta0 = av.theta0_mean;
    for (std::size_t k = 0; k < av.t.size(); ++k)
      if (av.t[k] <= o.window_s + 1e-9) {
        row.t.push_back(av.t[k]);
        row.measured.push_back(av.mean[k]);
      }
    if (row.t.empty()) continue;
    Trajectory tr;
    const SimResult r2 = sim2.simulate(make_model(s, two, av.experiment, av.load_kg), row.theta0, row.t, tr);
    row.two = r2.ok() ? tr.theta : std::vector<double>(row.t.size(), std::nan(""));
    if (!r2.ok()) row.failure = std::string("two-muscle: ") + r2.message;
    PassiveParams<double> nolim = two;
    nolim.k_lim = nolim.b_lim = 0;
    const SimResult r3 = sim2.simulate(make_model(s, nolim, av.experiment, av.load_kg), row.theta0, row.t, tr);
    row.two_nolimits = r3.ok() ? tr.theta : std::vector<double>(row.t.size(), std::nan(""));
    if (!r3.ok()) row.failure += std::string(row.failure.empty() ? "" : "; ") + "two-muscle, no limits: " + r3.message;
    const NineMuscleModel m9 = make_nine_muscle_model(d, s, av.experiment, av.load_kg, out.nine.params);
    const double alpha0 = M_PI - row.theta0;
    const auto run9 = [&](const Start& st, std::vector<double>& theta) {
      try {
        const SimulationResult r = sim9.simulate(m9, st, row.t);
        theta.resize(row.t.size());
        for (std::size_t k = 0; k < row.t.size(); ++k) theta[k] = M_PI - r.y[k][0];
      } catch (const SimulationError& e) {
        theta.assign(row.t.size(), std::nan(""));
        row.failure += std::string(row.failure.empty() ? "" : "; ") + "nine-muscle: " + e.what();
      }
    };
    run9(natural_length_start(m9, out.nine.groups, alpha_nat, alpha0), row.nine);
    run9(relaxed_start(m9, alpha0), row.nine_relaxed);
    NineMuscleModel m9n = m9;
    m9n.ligament.K_lig = 0;
    {
      const Start st = natural_length_start(m9n, out.nine.groups, alpha_nat, alpha0);
      try {
        const SimulationResult r = sim9.simulate(m9n, st, row.t);
        row.nine_nolimits.resize(row.t.size());
        for (std::size_t k = 0; k < row.t.size(); ++k) row.nine_nolimits[k] = M_PI - r.y[k][0];
      } catch (const SimulationError& e) {
        row.nine_nolimits.assign(row.t.size(), std::nan(""));
        row.failure += std::string(row.failure.empty() ? "" : "; ") + "nine-muscle, no ligament: " + e.what();
      }
    }
    row.mae_two = mae_over(row.two, row.measured);
    row.mae_nine = mae_over(row.nine, row.measured);
    row.mae_nine_two = mae_over(row.nine, row.two);
    row.mae_nine_relaxed = mae_over(row.nine_relaxed, row.measured);
    row.mae_lumping = mae_over(row.nine_nolimits, row.two_nolimits);
    sums[0] += row.mae_two;
    sums[1] += row.mae_nine;
    sums[2] += row.mae_nine_two;
    sums[3] += row.mae_nine_relaxed;
    sums[4] += row.mae_lumping;
    ++counted;
    out.rows.push_back(std::move(row));
  }
  if (counted) {
    const double c = static_cast<double>(counted);
    out.mean_mae_two = sums[0] / c;
    out.mean_mae_nine = sums[1] / c;
    out.mean_mae_nine_two = sums[2] / c;
    out.mean_mae_nine_relaxed = sums[3] / c;
    out.mean_mae_lumping = sums[4] / c;
  }
  return out;
}

ReductionComparison compare_reduction(const MuscleData& d, const std::filesystem::path& subject_file,
                                      const std::optional<PassiveParams<double>>& two, const ReductionOptions& o) {
  const SubjectInput in = read_subject_input(subject_file);
  const Recordings rec = recordings_from_files(in.loaded);
  PassiveParams<double> p{};
  std::string source;
  if (two) {
    p = *two;
    source = "given";
  } else if (o.fit_two_muscle) {
    FitProblem problem(in.loaded.subject, make_target_set(rec, in.loaded), std::max(1u, o.threads));
    const FitRun fit = run_fit(problem, fit_seeds(in.earlier), fit_procedure_options(in.loaded.fit));
    p = fit.outcome.params;
    source = "armfit's fit of " + subject_file.string() + " (MAE " + num("%.5f", fit.outcome.mae) + " rad)";
  } else if (in.earlier) {
    p = *in.earlier;
    source = "fit.earlier_fit of " + subject_file.string();
  } else {
    throw std::invalid_argument("compare_reduction: " + subject_file.string() +
                                " has no fit.earlier_fit and no parameters were given");
  }
  return compare_reduction(d, in.loaded.subject, rec.result.averages, p, source, o);
}

std::string ReductionComparison::to_markdown() const {
  std::ostringstream o;
  o << "Subject " << subject << ", two-muscle parameters: " << params_source << " (b_arm " << two.b_arm << ", k_m1 "
    << two.k_m1 << ", b_m1 " << two.b_m1 << ", k_m2 " << two.k_m2 << ", b_m2 " << two.b_m2 << ", k_lim " << two.k_lim
    << ", b_lim " << two.b_lim << ").\n\n";
  o << "Lumping range alpha " << num("%.1f", range.alpha_lo * 180 / M_PI) << "-" << num("%.1f", range.alpha_hi * 180 / M_PI)
    << " deg (" << range.points << " angles). Groups:";
  for (std::size_t i = 0; i < muscles.size(); ++i)
    o << " " << muscles[i] << (nine.groups[i] == Group::flexor ? " (F)" : " (E)");
  o << ".\n\n| group | kappa | eta [s] | shape rel. RMS, stiffness | damping | natural-length alpha [deg] |\n|---|---|---|---|---|---|\n";
  for (int g = 0; g < 2; ++g)
    o << "| " << (g ? "extensors" : "flexors") << " | " << num("%.4g", nine.kappa[g]) << " | " << num("%.4g", nine.eta[g])
      << " | " << num("%.3f", nine.rel_rms_k[g]) << " | " << num("%.3f", nine.rel_rms_b[g]) << " | "
      << num("%.1f", alpha_nat[g].alpha * 180 / M_PI) << (alpha_nat[g].reached ? "" : " (not reached)") << " |\n";
  o << "\nRound trip nine -> two: k_m1 " << num("%.6g", round_trip.params.k_m1) << ", b_m1 " << num("%.6g", round_trip.params.b_m1)
    << ", k_m2 " << num("%.6g", round_trip.params.k_m2) << ", b_m2 " << num("%.6g", round_trip.params.b_m2) << ", k_lim "
    << num("%.6g", round_trip.params.k_lim) << ". Ligament: K_lig " << num("%.4g", nine.params.K_lig) << " N m, w_lig "
    << num("%.4g", nine.params.w_lig * 180 / M_PI) << " deg.\n\n";
  o << "| configuration | trials | theta0 [deg] | MAE two vs rec. [mrad] | nine vs rec. | nine vs two | nine vs two, limits off in both | nine (relaxed start) vs rec. |\n"
    << "|---|---|---|---|---|---|---|---|\n";
  for (const ReductionRow& r : rows) {
    o << "| exp" << number(r.experiment) << " " << num("%g", r.load_kg) << " kg | " << r.n_trials << " | "
      << num("%.1f", r.theta0 * 180 / M_PI) << " | " << num("%.1f", 1e3 * r.mae_two) << " | " << num("%.1f", 1e3 * r.mae_nine)
      << " | " << num("%.1f", 1e3 * r.mae_nine_two) << " | " << num("%.1f", 1e3 * r.mae_lumping) << " | "
      << num("%.1f", 1e3 * r.mae_nine_relaxed) << " |";
    if (!r.failure.empty()) o << " " << r.failure;
    o << "\n";
  }
  o << "| **mean (eq. 20)** | | | " << num("%.1f", 1e3 * mean_mae_two) << " | " << num("%.1f", 1e3 * mean_mae_nine) << " | "
    << num("%.1f", 1e3 * mean_mae_nine_two) << " | " << num("%.1f", 1e3 * mean_mae_lumping) << " | "
    << num("%.1f", 1e3 * mean_mae_nine_relaxed) << " |\n";
  return o.str();
}

std::string ReductionComparison::to_json() const {
  nlohmann::json j;
  j["subject"] = subject;
  j["params_source"] = params_source;
  j["two"] = {{"b_arm", two.b_arm}, {"k_m1", two.k_m1}, {"b_m1", two.b_m1}, {"k_m2", two.k_m2},
              {"b_m2", two.b_m2},   {"k_lim", two.k_lim}, {"b_lim", two.b_lim}};
  j["muscles"] = muscles;
  std::vector<int> g;
  for (Group x : nine.groups) g.push_back(static_cast<int>(x));
  j["groups"] = g;
  j["kappa"] = {nine.kappa[0], nine.kappa[1]};
  j["eta"] = {nine.eta[0], nine.eta[1]};
  j["alpha_nat"] = {alpha_nat[0].alpha, alpha_nat[1].alpha};
  j["range"] = {range.alpha_lo, range.alpha_hi};
  j["mean_mae"] = {{"two", mean_mae_two}, {"nine", mean_mae_nine}, {"nine_two", mean_mae_nine_two}, {"nine_relaxed", mean_mae_nine_relaxed}, {"lumping", mean_mae_lumping}};
  j["rows"] = nlohmann::json::array();
  const auto clean = [](const std::vector<double>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (double x : v) a.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
    return a;
  };
  for (const ReductionRow& r : rows)
    j["rows"].push_back({{"experiment", number(r.experiment)}, {"load_kg", r.load_kg}, {"n_trials", r.n_trials},
                         {"theta0", r.theta0}, {"mae_two", r.mae_two}, {"mae_nine", r.mae_nine},
                         {"mae_nine_two", r.mae_nine_two}, {"mae_nine_relaxed", r.mae_nine_relaxed}, {"mae_lumping", r.mae_lumping},
                         {"failure", r.failure}, {"t", clean(r.t)}, {"measured", clean(r.measured)},
                         {"two", clean(r.two)}, {"nine", clean(r.nine)}, {"nine_relaxed", clean(r.nine_relaxed)}, {"two_nolimits", clean(r.two_nolimits)}, {"nine_nolimits", clean(r.nine_nolimits)}});
  return j.dump(1);
}

}  // namespace armfit::nine_muscle
