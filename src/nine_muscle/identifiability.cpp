#include "nine_muscle/identifiability.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "nine_muscle/reduction.hpp"

namespace armfit::nine_muscle {

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::size_t index_of(const MuscleData& d, const std::string& name) {
  for (std::size_t i = 0; i < d.muscles.size(); ++i)
    if (d.muscles[i].name == name) return i;
  throw std::invalid_argument("no muscle named " + name + " in " + d.file);
}

// Smooth 0-1 ramp (raised cosine) from t0 to t1.
double ramp(double t, double t0, double t1) {
  if (t <= t0) return 0;
  if (t >= t1) return 1;
  return 0.5 - 0.5 * std::cos(M_PI * (t - t0) / (t1 - t0));
}

NineMuscleModel config_model(const MuscleData& d, const Subject& s, const StudyConfiguration& c,
                             const NinePassiveParams& p) {
  NineMuscleModel m = make_nine_muscle_model(d, s, c.experiment, c.load_kg, p, c.beta);
  m.gravity = gravity_in_humerus_frame(c.phi, c.beta, s.gravity);
  return m;
}

Start config_start(const NineMuscleModel& m, const Subject& s, const StudyConfiguration& c, bool natural) {
  if (!natural) return relaxed_start(m, c.alpha0, c.M_ext ? c.M_ext(0.0) : 0.0);
  const LumpingRange range = journal_range(s.limits);
  const std::vector<Group> groups = muscle_groups(m, range);
  const double alpha_nat[2] = {natural_length_alpha(s.arm, Group::flexor).alpha,
                               natural_length_alpha(s.arm, Group::extensor).alpha};
  return natural_length_start(m, groups, alpha_nat, c.alpha0);
}

ExternalInputs config_inputs(const StudyConfiguration& c, std::size_t muscles) {
  ExternalInputs in;
  if (c.M_ext) in.M_ext = c.M_ext;
  if (c.stimulated >= 0 && c.stimulation) {
    const std::size_t i = static_cast<std::size_t>(c.stimulated);
    const auto f = c.stimulation;
    in.internal_forces = [i, f, muscles](double t, InternalForces<double>* P) {
      for (std::size_t k = 0; k < muscles; ++k) P[k] = {0, 0, 0, 0, 0};
      const double F = f(t);
      P[i] = {F, F, F, F, F};
    };
  }
  return in;
}

nlohmann::json fisher_json(const FisherAnalysis& f) {
  nlohmann::json j;
  j["names"] = f.names;
  j["fim"] = f.fim;
  j["rank"] = f.rank;
  j["se_threshold"] = f.se_threshold;
  j["prior_sd"] = f.prior_sd;
  j["marginal_se"] = f.marginal_se;
  j["conditional_se"] = f.conditional_se;
  nlohmann::json dirs = nlohmann::json::array();
  for (const FisherDirection& d : f.directions)
    dirs.push_back({{"eigenvalue", d.eigenvalue},
                    {"singular_value", d.singular_value},
                    {"se", std::isfinite(d.se) ? nlohmann::json(d.se) : nlohmann::json(nullptr)},
                    {"vector", d.vector},
                    {"label", d.label}});
  j["directions"] = dirs;
  return j;
}

nlohmann::json directions_json(const std::vector<FisherDirection>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const FisherDirection& d : v) a.push_back({{"se", d.se}, {"vector", d.vector}, {"label", d.label}});
  return a;
}

nlohmann::json se_json(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

// 1/sqrt(smallest eigenvalue) of the 2 x 2 information of the coordinates along a and b.
double pair_se(const FisherAnalysis& f, const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = f.size();
  double aa = 0, ab = 0, bb = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      aa += a[i] * f.F(i, j) * a[j];
      ab += a[i] * f.F(i, j) * b[j];
      bb += b[i] * f.F(i, j) * b[j];
    }
  const double tr = aa + bb, det = aa * bb - ab * ab;
  const double lmin = 0.5 * tr - std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  // lmin by the stable form det / lmax (the difference above cancels).
  const double lmax = 0.5 * tr + std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  const double l = lmax > 0 ? std::max(0.0, det / lmax) : std::max(0.0, lmin);
  return l > 0 ? 1.0 / std::sqrt(l) : std::numeric_limits<double>::infinity();
}

std::string se_text(double x) {
  if (!std::isfinite(x)) return "inf";
  if (x >= 1e4) return fmt("%.1e", x);
  return fmt("%.3g", x);
}

}  // namespace

std::vector<std::string> parameter_names(const MuscleData& d) {
  std::vector<std::string> n;
  for (const auto& m : d.muscles) n.push_back("kappa_" + m.name);
  for (const auto& m : d.muscles) n.push_back("eta_" + m.name);
  n.push_back("K_lig");
  n.push_back("w_lig");
  n.push_back("b_arm");
  return n;
}

std::vector<double> to_log_vector(const NinePassiveParams& p, std::size_t muscles) {
  std::vector<double> q;
  const auto put = [&](double v, const char* what) {
    if (!(v > 0) || !std::isfinite(v)) throw std::invalid_argument(std::string("to_log_vector: ") + what + " must be > 0");
    q.push_back(std::log(v));
  };
  for (std::size_t i = 0; i < muscles; ++i) put(p.kappa.empty() ? NinePassiveParams::default_kappa : p.kappa.at(i), "kappa");
  for (std::size_t i = 0; i < muscles; ++i) put(p.eta.empty() ? NinePassiveParams::default_eta : p.eta.at(i), "eta");
  put(p.K_lig, "K_lig");
  put(p.w_lig, "w_lig");
  put(p.b_arm, "b_arm");
  return q;
}

NinePassiveParams from_log_vector(const std::vector<double>& q, std::size_t muscles) {
  if (q.size() != 2 * muscles + 3) throw std::invalid_argument("from_log_vector: wrong size");
  NinePassiveParams p;
  p.kappa.resize(muscles);
  p.eta.resize(muscles);
  for (std::size_t i = 0; i < muscles; ++i) {
    p.kappa[i] = std::exp(q[i]);
    p.eta[i] = std::exp(q[muscles + i]);
  }
  p.K_lig = std::exp(q[2 * muscles]);
  p.w_lig = std::exp(q[2 * muscles + 1]);
  p.b_arm = std::exp(q[2 * muscles + 2]);
  return p;
}

StudyProtocol journal_protocol(const Subject& s) {
  StudyProtocol p;
  p.name = "journal";
  p.description = "experiments 1-3 x hand loads 0, 1, 2 kg, free falls from the journal's starts";
  for (int e = 1; e <= 3; ++e)
    for (double load : {0.0, 1.0, 2.0}) {
      StudyConfiguration c;
      c.experiment = static_cast<Experiment>(e);
      c.load_kg = load;
      c.phi = posture_angle(c.experiment);
      c.alpha0 = M_PI - nominal_theta0(c.experiment, s.limits.theta_lim1);
      c.label = "exp" + std::to_string(e) + " " + std::to_string(static_cast<int>(load)) + "kg";
      p.configurations.push_back(c);
    }
  return p;
}

SensitivityMatrix protocol_sensitivities(const MuscleData& d, const Subject& s, const StudyProtocol& protocol,
                                         const std::vector<double>& q, double log_step, const std::vector<double>& t,
                                         const StudyOptions& options, std::vector<StudyTrajectory>* trajectories,
                                         int* failures, long* simulations) {
  const std::size_t np = q.size(), nm = d.muscles.size();
  const std::size_t nc = protocol.configurations.size();
  const std::size_t per = 1 + 2 * np;  // nominal, then (+h, -h) per parameter
  const std::size_t tasks = nc * per;
  std::vector<std::vector<double>> alpha(tasks);
  std::vector<char> failed(tasks, 0);
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(std::max(1u, options.threads));
  const auto work = [&](unsigned w) {
    try {
      NineMuscleSimulator sim(options.simulation);
      for (std::size_t k = next++; k < tasks; k = next++) {
        const std::size_t c = k / per, r = k % per;
        std::vector<double> qk = q;
        if (r > 0) qk[(r - 1) / 2] += (r % 2 == 1 ? log_step : -log_step);
        const StudyConfiguration& cfg = protocol.configurations[c];
        try {
          const NineMuscleModel m = config_model(d, s, cfg, from_log_vector(qk, nm));
          const Start st = config_start(m, s, cfg, options.natural_length_start);
          const SimulationResult res = sim.simulate(m, st, t, config_inputs(cfg, nm));
          std::vector<double> a(t.size());
          for (std::size_t n = 0; n < t.size(); ++n) a[n] = res.y[n][0];
          alpha[k] = std::move(a);
        } catch (const SimulationError&) {
          failed[k] = 1;
        }
      }
    } catch (...) {
      errors[w] = std::current_exception();
    }
  };
  const unsigned nt = std::max(1u, options.threads);
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < nt; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& th : pool) th.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  if (simulations) *simulations += static_cast<long>(tasks);
  SensitivityMatrix S(nc * t.size(), np);
  int nfail = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    if (trajectories && !failed[c * per])
      trajectories->push_back({protocol.name, protocol.configurations[c].label, t, alpha[c * per]});
    for (std::size_t j = 0; j < np; ++j) {
      const std::size_t kp = c * per + 1 + 2 * j, km = kp + 1;
      if (failed[kp] || failed[km]) {
        nfail += failed[kp] + failed[km];
        continue;
      }
      for (std::size_t n = 0; n < t.size(); ++n)
        S.at(c * t.size() + n, j) = (alpha[kp][n] - alpha[km][n]) / (2 * log_step);
    }
    nfail += failed[c * per];
  }
  if (failures) *failures += nfail;
  return S;
}

IdentifiabilityReport study_identifiability(const MuscleData& d, const Subject& s, const StudyOptions& o) {
  if (!(o.sigma > 0) || !(o.rate_hz > 0) || !(o.duration_s > 0) || !(o.log_step > 0) || o.threads < 1)
    throw std::invalid_argument("study_identifiability: sigma, rate, duration, log_step > 0 and threads >= 1 needed");
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t nm = d.muscles.size();
  IdentifiabilityReport rep;
  rep.names = parameter_names(d);
  rep.nominal_log = to_log_vector(o.nominal, nm);
  rep.subject = s.name;
  rep.sigma = o.sigma;
  rep.rate_hz = o.rate_hz;
  rep.duration_s = o.duration_s;
  rep.log_step = o.log_step;
  rep.log_step_check = o.log_step_check;
  rep.natural_length_start = o.natural_length_start;
  rep.threads = o.threads;
  std::vector<double> t;
  const long nsamples = std::lround(o.duration_s * o.rate_hz);
  for (long k = 0; k <= nsamples; ++k) t.push_back(static_cast<double>(k) / o.rate_hz);

  const auto analyse = [&](const SensitivityMatrix& S) {
    return fisher_analysis(S, o.sigma, rep.names, o.se_threshold, o.prior_sd);
  };

  // The journal's protocol.
  const StudyProtocol jp = journal_protocol(s);
  const SensitivityMatrix Sj =
      protocol_sensitivities(d, s, jp, rep.nominal_log, o.log_step, t, o, &rep.trajectories, &rep.journal.failures,
                             &rep.simulations);
  rep.journal.name = jp.name;
  rep.journal.description = jp.description;
  for (const auto& c : jp.configurations) rep.journal.configuration_labels.push_back(c.label);
  rep.journal.samples = Sj.rows;
  rep.journal.fisher = analyse(Sj);
  rep.journal.with_journal = rep.journal.fisher;

  if (o.log_step_check > 0) {
    int fails = 0;
    const SensitivityMatrix S2 =
        protocol_sensitivities(d, s, jp, rep.nominal_log, o.log_step_check, t, o, nullptr, &fails, &rep.simulations);
    rep.step_check.resize(Sj.cols);
    for (std::size_t j = 0; j < Sj.cols; ++j) {
      double dd = 0, nn = 0;
      for (std::size_t r = 0; r < Sj.rows; ++r) {
        dd += (Sj.at(r, j) - S2.at(r, j)) * (Sj.at(r, j) - S2.at(r, j));
        nn += Sj.at(r, j) * Sj.at(r, j);
      }
      rep.step_check[j] = nn > 0 ? std::sqrt(dd / nn) : 0;
    }
    rep.rank_check = analyse(S2).rank;
  }

  SensitivityMatrix S_all = Sj;
  if (o.extra_measurements) {
    std::vector<StudyProtocol> extras;
    {  // (a) a known external moment: a chirp in the same nine configurations
      StudyProtocol p = jp;
      p.name = "external moment";
      const double A = o.chirp_amplitude, f0 = o.chirp_f0, f1 = o.chirp_f1, T = o.duration_s;
      p.description = "the journal's nine with a known chirp M_ext = " + fmt("%g", A) + " N m sin(2 pi (f0 t + (f1-f0) t^2/(2T))), " +
                      fmt("%g", f0) + "-" + fmt("%g", f1) + " Hz over " + fmt("%g", T) + " s";
      for (auto& c : p.configurations) {
        c.M_ext = [A, f0, f1, T](double tt) { return A * std::sin(2 * M_PI * (f0 * tt + (f1 - f0) * tt * tt / (2 * T))); };
        c.label += " +chirp";
      }
      extras.push_back(p);
    }
    {  // (b) another posture: the upper arm overhead, a fall from full extension into flexion
      StudyProtocol p;
      p.name = "another posture";
      p.description = "upper arm at phi = " + fmt("%.0f", o.other_phi * 180 / M_PI) +
                      " deg (overhead for 180), 0/1/2 kg, from full extension (alpha0 = pi - theta_lim1)";
      for (double load : {0.0, 1.0, 2.0}) {
        StudyConfiguration c;
        c.experiment = Experiment::flexion_horizontal;  // its J and lever; gravity from phi
        c.load_kg = load;
        c.phi = o.other_phi;
        c.alpha0 = M_PI - s.limits.theta_lim1;
        c.label = "phi" + fmt("%.0f", o.other_phi * 180 / M_PI) + " " + std::to_string(static_cast<int>(load)) + "kg";
        p.configurations.push_back(c);
      }
      extras.push_back(p);
    }
    {  // (c) a stimulated muscle: known belly force on one muscle in the journal's nine
      StudyProtocol p = jp;
      const std::size_t i = index_of(d, o.stimulated_muscle);
      const double F = o.stimulation_force;
      p.name = "stimulated " + o.stimulated_muscle;
      p.description = "the journal's nine with a known belly force of " + o.stimulated_muscle + " (FES): " + fmt("%g", F) +
                      " N, raised-cosine ramps 0.2-0.4 s up, 1.0-1.2 s down";
      for (auto& c : p.configurations) {
        c.stimulated = static_cast<int>(i);
        c.stimulation = [F](double tt) { return F * (ramp(tt, 0.2, 0.4) - ramp(tt, 1.0, 1.2)); };
        c.label += " +FES " + o.stimulated_muscle;
      }
      extras.push_back(p);
    }
    for (const StudyProtocol& p : extras) {
      ProtocolIdentifiability pi;
      pi.name = p.name;
      pi.description = p.description;
      for (const auto& c : p.configurations) pi.configuration_labels.push_back(c.label);
      const SensitivityMatrix S =
          protocol_sensitivities(d, s, p, rep.nominal_log, o.log_step, t, o, &rep.trajectories, &pi.failures, &rep.simulations);
      pi.samples = S.rows;
      pi.fisher = analyse(S);
      pi.with_journal = combine(rep.journal.fisher, pi.fisher);
      pi.new_directions = new_directions(rep.journal.fisher, pi.with_journal);
      S_all = stack_rows(S_all, S);
      rep.extras.push_back(std::move(pi));
    }
  }
  rep.all = analyse(S_all);

  // Sec. 7.1: parallel muscles.
  const auto e = [&](const std::vector<std::string>& muscles, bool damping) {
    std::vector<double> v(rep.names.size(), 0.0);
    for (const std::string& m : muscles) v[(damping ? nm : 0) + index_of(d, m)] = 1.0;
    return v;
  };
  struct Pair {
    std::string label;
    std::vector<std::string> a, b;
  };
  const std::vector<Pair> pairs = {{"BIClong vs BICshort", {"BIClong"}, {"BICshort"}},
                                   {"biceps (both heads) vs BRA", {"BIClong", "BICshort"}, {"BRA"}},
                                   {"biceps vs BRD", {"BIClong", "BICshort"}, {"BRD"}},
                                   {"BRA vs BRD", {"BRA"}, {"BRD"}},
                                   {"TRIlat vs TRIlong", {"TRIlat"}, {"TRIlong"}},
                                   {"TRIlat vs TRImed", {"TRIlat"}, {"TRImed"}},
                                   {"TRIlong vs TRImed", {"TRIlong"}, {"TRImed"}}};
  for (int kind = 0; kind < 2; ++kind)
    for (const Pair& pr : pairs) {
      SeparationTest st;
      st.name = std::string(kind ? "eta" : "kappa") + ": " + pr.label;
      st.a = e(pr.a, kind == 1);
      st.b = e(pr.b, kind == 1);
      st.angle_deg = combination_angle_deg(Sj, st.a, st.b);
      const double na = static_cast<double>(pr.a.size()), nb = static_cast<double>(pr.b.size());
      std::vector<double> diff(rep.names.size());
      for (std::size_t j = 0; j < diff.size(); ++j) diff[j] = st.a[j] / na - st.b[j] / nb;
      st.se = direction_se(rep.journal.fisher, diff);
      st.se_all = direction_se(rep.all, diff);
      st.se_pair = pair_se(rep.journal.fisher, st.a, st.b);
      st.se_pair_all = pair_se(rep.all, st.a, st.b);
      rep.separation.push_back(std::move(st));
    }
  rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

std::string IdentifiabilityReport::to_markdown() const {
  std::ostringstream o;
  o << "Subject " << subject << "; sigma = " << sigma << " rad at " << rate_hz << " Hz over " << duration_s
    << " s per configuration; start: " << (natural_length_start ? "natural-length angles" : "relaxed (paper)")
    << "; log step " << log_step << " (check " << log_step_check << "); " << simulations << " simulations in "
    << fmt("%.1f", wall_s) << " s on " << threads << " threads.\n\n";
  const auto protocol_table = [&](const ProtocolIdentifiability& p, const FisherAnalysis& f) {
    o << "| # | singular value | eigenvalue | SE [log] | direction (largest entries) |\n|---|---|---|---|---|\n";
    for (std::size_t k = 0; k < f.directions.size(); ++k) {
      const FisherDirection& dd = f.directions[k];
      o << "| " << k + 1 << " | " << fmt("%.3g", dd.singular_value) << " | " << fmt("%.3g", dd.eigenvalue) << " | "
        << se_text(dd.se) << (dd.se < f.se_threshold ? " **det.**" : "") << " | " << dd.label << " |\n";
    }
    o << "\nRank (SE < " << f.se_threshold << "): **" << f.rank << "** of " << f.size() << ". Samples: " << p.samples
      << ", failed simulations: " << p.failures << ".\n\n";
  };
  o << "### Journal protocol\n\n" << journal.description << ".\n\n";
  protocol_table(journal, journal.fisher);
  o << "Per parameter (journal protocol): marginal SE (all estimated, weak prior SD " << journal.fisher.prior_sd
    << ") and conditional SE (all others known), log units; the step check |S_h - S_h2|/|S_h|.\n\n"
    << "| parameter | nominal | marginal SE | conditional SE | step check |\n|---|---|---|---|---|\n";
  for (std::size_t j = 0; j < names.size(); ++j)
    o << "| " << names[j] << " | " << fmt("%.4g", std::exp(nominal_log[j])) << " | " << se_text(journal.fisher.marginal_se[j])
      << " | " << se_text(journal.fisher.conditional_se[j]) << " | "
      << (step_check.empty() ? std::string("-") : fmt("%.2e", step_check[j])) << " |\n";
  if (rank_check >= 0) o << "\nRank with the second step: " << rank_check << ".\n";
  o << "\n### Sec. 7.1: parallel muscles\n\n"
    << "Column angle: between the two sensitivity columns (journal protocol). Pair alone: SE of the weaker combination of "
       "the two with every other parameter known. Difference: SE of log a - log b, marginal (all 21 estimated, weak "
       "prior SD "
    << journal.fisher.prior_sd << "). Log units; determined below " << journal.fisher.se_threshold << ".\n\n"
    << "| pair | column angle [deg] | pair alone: SE | difference: marginal SE | all protocols: pair alone | "
       "all protocols: difference |\n"
    << "|---|---|---|---|---|---|\n";
  for (const SeparationTest& st : separation)
    o << "| " << st.name << " | " << fmt("%.3g", st.angle_deg) << " | " << se_text(st.se_pair) << " | "
      << se_text(st.se.marginal) << " | " << se_text(st.se_pair_all) << " | " << se_text(st.se_all.marginal) << " |\n";
  o << "\n### Extra measurements\n\n| protocol | rank alone | rank with the journal's | new directions (SE) |\n|---|---|---|---|\n";
  for (const ProtocolIdentifiability& p : extras) {
    o << "| " << p.name << " | " << p.fisher.rank << " | " << p.with_journal.rank << " | ";
    if (p.new_directions.empty()) o << "none";
    for (std::size_t k = 0; k < p.new_directions.size(); ++k)
      o << (k ? "; " : "") << p.new_directions[k].label << " (" << se_text(p.new_directions[k].se) << ")";
    o << " |\n";
  }
  o << "| all together | - | " << all.rank << " | |\n";
  for (const ProtocolIdentifiability& p : extras) {
    o << "\n#### " << p.name << " (with the journal's)\n\n" << p.description << ".\n\n";
    protocol_table(p, p.with_journal);
  }
  o << "\n#### All protocols together\n\n";
  ProtocolIdentifiability allp;
  allp.samples = 0;
  protocol_table(allp, all);
  return o.str();
}

std::string IdentifiabilityReport::to_json() const {
  nlohmann::json j;
  j["subject"] = subject;
  j["names"] = names;
  j["nominal_log"] = nominal_log;
  j["sigma"] = sigma;
  j["rate_hz"] = rate_hz;
  j["duration_s"] = duration_s;
  j["log_step"] = log_step;
  j["log_step_check"] = log_step_check;
  j["natural_length_start"] = natural_length_start;
  j["step_check"] = step_check;
  j["rank_check"] = rank_check;
  const auto proto = [](const ProtocolIdentifiability& p) {
    return nlohmann::json{{"name", p.name},
                          {"description", p.description},
                          {"configurations", p.configuration_labels},
                          {"samples", p.samples},
                          {"failures", p.failures},
                          {"fisher", fisher_json(p.fisher)},
                          {"with_journal", fisher_json(p.with_journal)},
                          {"new_directions", directions_json(p.new_directions)}};
  };
  j["journal"] = proto(journal);
  j["extras"] = nlohmann::json::array();
  for (const auto& p : extras) j["extras"].push_back(proto(p));
  j["all"] = fisher_json(all);
  j["separation"] = nlohmann::json::array();
  for (const auto& st : separation)
    j["separation"].push_back({{"name", st.name},
                               {"angle_deg", st.angle_deg},
                               {"se_conditional", se_json(st.se.conditional)},
                               {"se_marginal", se_json(st.se.marginal)},
                               {"se_all_conditional", se_json(st.se_all.conditional)},
                               {"se_all_marginal", se_json(st.se_all.marginal)},
                               {"se_pair", se_json(st.se_pair)},
                               {"se_pair_all", se_json(st.se_pair_all)}});
  j["trajectories"] = nlohmann::json::array();
  for (const auto& tr : trajectories)
    j["trajectories"].push_back({{"protocol", tr.protocol}, {"label", tr.label}, {"t", tr.t}, {"alpha", tr.alpha}});
  j["simulations"] = simulations;
  j["wall_s"] = wall_s;
  j["threads"] = threads;
  return j.dump(1);
}

}  // namespace armfit::nine_muscle
