// Reading and checking truth files of the synthetic-recording generator. The document is read
// like every YAML input (io/yaml_document.hpp); the checks of its values are local but follow
// the subject-file reader's rules: unknown and duplicated keys are errors, numbers are parsed
// locale-independently, the passive parameters have their one valid range, every message
// names file, line and dotted key.
#include "synth/truth_file.hpp"

#include "io/subject_file.hpp"
#include "io/text_file.hpp"
#include "io/yaml_document.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "synth/marker_kinematics.hpp"

namespace armfit {

double protocol_trial_load(int trial) {
  if (trial >= 1 && trial <= 5) return 0.0;
  if (trial >= 6 && trial <= 10) return 1.0;
  if (trial >= 11 && trial <= 13) return 2.0;
  if (trial >= 14 && trial <= 16) return 0.0;
  throw std::out_of_range(fmt::format("trial number {} is not in 1-{}", trial, trials_per_experiment));
}

namespace {

using Keys = std::initializer_list<std::string_view>;

/// One map of the truth file with its dotted path.
class Reader {
 public:
  Reader(std::string file, YAML::Node map, std::string path)
      : file_(std::move(file)), map_(std::move(map)), path_(std::move(path)) {}

  std::string field(std::string_view key) const {
    if (key.empty()) return path_;
    return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
  }

  [[noreturn]] void fail(const YAML::Node& at, std::string_view key, const std::string& reason) const {
    throw InputError(file_, line_of(at), field(key), reason);
  }

  void check_keys(Keys known) const {
    std::map<std::string, int> seen;
    for (const auto& kv : map_) {
      const YAML::Node& k = kv.first;
      if (!k.IsScalar()) fail(k, "", fmt::format("a key must be a plain name, got {}", describe(k)));
      const std::string& name = k.Scalar();
      if (const auto it = seen.find(name); it != seen.end())
        fail(k, name, fmt::format("duplicated key (first given on line {})", it->second));
      seen.emplace(name, line_of(k));
      if (std::find(known.begin(), known.end(), name) == known.end())
        fail(k, name, fmt::format("unknown key (known keys: {})", fmt::join(known, ", ")));
    }
  }

  YAML::Node optional(std::string_view key) const { return map_[std::string(key)]; }

  YAML::Node required(std::string_view key) const {
    const YAML::Node n = optional(key);
    if (!n.IsDefined()) fail(map_, key, "missing key");
    return n;
  }

  Reader section(std::string_view key) const {
    const YAML::Node n = required(key);
    if (!n.IsMap()) fail(n, key, fmt::format("expected a map, got {}", describe(n)));
    return Reader(file_, n, field(key));
  }

  double number(const YAML::Node& n, std::string_view key) const {
    if (!n.IsScalar()) fail(n, key, fmt::format("expected a number, got {}", describe(n)));
    std::string_view t = n.Scalar();
    if (t.size() > 1 && t[0] == '+' && t[1] != '-') t.remove_prefix(1);
    double v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v))
      fail(n, key, fmt::format("expected a finite number, got {}", describe(n)));
    return v;
  }

  double non_negative(std::string_view key, std::string_view unit) const {
    const YAML::Node n = required(key);
    const double v = number(n, key);
    if (v < 0) fail(n, key, fmt::format("must be >= 0 ({}), got {}", unit, n.Scalar()));
    return v;
  }

  long integer(const YAML::Node& n, std::string_view key, long lo, long hi) const {
    if (!n.IsScalar()) fail(n, key, fmt::format("expected a whole number, got {}", describe(n)));
    const std::string& s = n.Scalar();
    long v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size())
      fail(n, key, fmt::format("expected a whole number, got {}", describe(n)));
    if (v < lo || v > hi) fail(n, key, fmt::format("must be in {}-{}, got {}", lo, hi, s));
    return v;
  }

  long integer(std::string_view key, long lo, long hi) const { return integer(required(key), key, lo, hi); }

  const YAML::Node& node() const { return map_; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  YAML::Node map_;
  std::string path_;
};

Experiment read_experiment(const Reader& r) {
  return static_cast<Experiment>(r.integer("experiment", 1, 3));
}

int read_trial(const Reader& r) { return static_cast<int>(r.integer("trial", 1, trials_per_experiment)); }

NotRelaxedTrial read_not_relaxed(const Reader& r) {
  r.check_keys({"experiment", "load", "trial", "muscle", "force"});
  NotRelaxedTrial n;
  n.experiment = read_experiment(r);
  n.trial = read_trial(r);
  const YAML::Node load = r.required("load");
  n.load_kg = r.number(load, "load");
  const double expected = protocol_trial_load(n.trial);
  if (n.load_kg != expected)
    r.fail(load, "load",
           fmt::format("trial {} of the protocol is a {} kg trial, got {} (trials 1-5 and 14-16: "
                       "0 kg, 6-10: 1 kg, 11-13: 2 kg)",
                       n.trial, expected, load.Scalar()));
  const YAML::Node muscle = r.required("muscle");
  if (!muscle.IsScalar() || (muscle.Scalar() != "biceps" && muscle.Scalar() != "triceps"))
    r.fail(muscle, "muscle", fmt::format("expected biceps or triceps, got {}", describe(muscle)));
  n.muscle = muscle.Scalar() == "biceps" ? Muscle::biceps : Muscle::triceps;
  n.force = r.non_negative("force", "a contractile force in N");
  return n;
}

GapSpec read_gap(const Reader& r) {
  r.check_keys({"experiment", "trial", "marker", "start", "frames"});
  GapSpec g;
  g.experiment = read_experiment(r);
  g.trial = read_trial(r);
  const YAML::Node m = r.required("marker");
  const auto& names = canonical_marker_names();
  if (!m.IsScalar() || std::find(names.begin(), names.end(), m.Scalar()) == names.end())
    r.fail(m, "marker", fmt::format("expected one of {}, got {}", fmt::join(names, " "), describe(m)));
  g.marker = m.Scalar();
  g.start = r.number(r.required("start"), "start");
  g.frames = static_cast<int>(r.integer("frames", 1, 100000));
  return g;
}

void read_gaps(const Reader& top, SyntheticTruth& t) {
  const YAML::Node n = top.required("gaps");
  if (n.IsScalar()) {
    t.gaps_explicit = false;
    t.gap_count = static_cast<int>(top.integer(n, "gaps", 0, 3 * trials_per_experiment));
    return;
  }
  if (!n.IsSequence())
    top.fail(n, "gaps", fmt::format("expected a count or a list of gaps, got {}", describe(n)));
  t.gaps_explicit = true;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node e = n[i];
    const std::string key = fmt::format("gaps[{}]", i);
    if (!e.IsMap()) top.fail(e, key, fmt::format("expected a map, got {}", describe(e)));
    t.gap_list.push_back(read_gap(Reader(top.file(), e, key)));
  }
}

/// Optimal-string-alignment distance (adjacent transpositions count as one edit).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

/// The names within a few edits of `word` (the nearest ones), for a "did you mean" hint: up
/// to 2 edits, or a quarter of the name's length for the long catalogue names.
std::vector<std::string_view> nearest_names(std::string_view word, const std::vector<std::string_view>& names) {
  std::size_t best = std::numeric_limits<std::size_t>::max();
  std::vector<std::string_view> out;
  for (std::string_view n : names) {
    const std::size_t d = edit_distance(word, n);
    if (d > std::max<std::size_t>(2, n.size() / 4)) continue;
    if (d < best) {
      best = d;
      out.clear();
    }
    if (d == best) out.push_back(n);
  }
  return out;
}

/// `effects:`: a list of {name: CATALOGUE_NAME, PARAM: value, ...}.
void read_effects(const Reader& top, SyntheticTruth& t) {
  const YAML::Node list = top.required("effects");
  const auto& catalogue = effect_catalogue();
  if (!list.IsSequence()) {
    const EffectParameterInfo& example = catalogue.front().params.front();
    top.fail(list, "effects",
             fmt::format("expected a list of effects (none: []), e.g. [{{name: {}, {}: {:g}}}], got {}",
                         catalogue.front().name, example.name, example.scale, describe(list)));
  }
  std::vector<std::string_view> names;
  for (const EffectInfo& e : catalogue) names.push_back(e.name);
  std::map<std::size_t, int> seen;  // catalogue index -> line
  auto values = t.effects.as_array();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node entry = list[i];
    const std::string key = fmt::format("effects[{}]", i);
    if (!entry.IsMap())
      top.fail(entry, key,
               fmt::format("expected a map {{name: EFFECT, PARAMETER: value}}, got {}", describe(entry)));
    const Reader r(top.file(), entry, key);
    const YAML::Node name = r.required("name");
    if (!name.IsScalar()) r.fail(name, "name", fmt::format("expected an effect name, got {}", describe(name)));
    const std::size_t idx = find_effect(name.Scalar());
    if (idx == effect_count) {
      const auto near = nearest_names(name.Scalar(), names);
      r.fail(name, "name",
             near.empty() ? fmt::format("unknown effect \"{}\" (known effects: {})", name.Scalar(), fmt::join(names, ", "))
                          : fmt::format("unknown effect \"{}\" (did you mean {}?)", name.Scalar(), fmt::join(near, " or ")));
    }
    if (const auto it = seen.find(idx); it != seen.end())
      r.fail(name, "name", fmt::format("effect {} listed twice (first on line {})", name.Scalar(), it->second));
    seen.emplace(idx, line_of(name));
    const EffectInfo& info = catalogue[idx];
    std::vector<std::string_view> params;
    for (std::size_t k = 0; k < info.n_params; ++k) params.push_back(info.params[k].name);
    // Keys: name and this effect's parameters (with a hint for a misspelt or foreign one).
    std::map<std::string, int> keys;
    for (const auto& kv : entry) {
      const YAML::Node& k = kv.first;
      if (!k.IsScalar()) r.fail(k, "", fmt::format("a key must be a plain name, got {}", describe(k)));
      const std::string& kn = k.Scalar();
      if (const auto it = keys.find(kn); it != keys.end())
        r.fail(k, kn, fmt::format("duplicated key (first given on line {})", it->second));
      keys.emplace(kn, line_of(k));
      if (kn == "name" || std::find(params.begin(), params.end(), kn) != params.end()) continue;
      std::string hint;
      for (const EffectInfo& other : catalogue)
        for (std::size_t k2 = 0; k2 < other.n_params; ++k2)
          if (other.params[k2].name == kn && &other != &info) hint = fmt::format("; {} is a parameter of {}", kn, other.name);
      const auto near = nearest_names(kn, params);
      if (!near.empty()) r.fail(k, kn, fmt::format("unknown key (did you mean {}?)", fmt::join(near, " or ")));
      r.fail(k, kn, fmt::format("unknown key (keys of {}: name, {}){}", info.name, fmt::join(params, ", "), hint));
    }
    if (keys.size() < 2)
      r.fail(entry, "", fmt::format("no parameter value given for {} (expected {})", info.name, fmt::join(params, " and/or ")));
    for (std::size_t k = 0; k < info.n_params; ++k) {
      const EffectParameterInfo& p = info.params[k];
      const YAML::Node v = r.optional(p.name);
      if (!v.IsDefined()) continue;
      const double x = r.number(v, p.name);
      if (x < p.lower || x > p.upper)
        r.fail(v, p.name, fmt::format("must be within [{}, {}] ({}), got {}", p.lower, p.upper, p.unit, v.Scalar()));
      values[p.index] = x;
    }
    t.effect_names.emplace_back(info.name);
  }
  t.effects = EffectParams<double>::from_array(values);
}

}  // namespace

SyntheticTruth parse_truth(std::string_view text, const std::string& file) {
  const Reader top(file, parse_yaml_map(text, file), "");
  top.check_keys({"synthetic", "subject", "params", "noise", "not_relaxed", "gaps", "effects"});
  SyntheticTruth t;
  t.file = file;

  const YAML::Node syn = top.required("synthetic");
  if (!syn.IsScalar() || syn.Scalar() != "true")
    top.fail(syn, "synthetic",
             fmt::format("must be true (a truth file of the synthetic generator says so), got {}",
                         describe(syn)));

  const YAML::Node subject = top.required("subject");
  if (!subject.IsScalar() || subject.Scalar().find_first_not_of(" \t") == std::string::npos)
    top.fail(subject, "subject", fmt::format("expected a subject name, got {}", describe(subject)));
  t.subject = subject.Scalar();

  const Reader params = top.section("params");
  const auto& names = PassiveParams<double>::names;
  params.check_keys({names[0], names[1], names[2], names[3], names[4], names[5], names[6]});
  std::array<double, PassiveParams<double>::size> v{};
  for (std::size_t i = 0; i < v.size(); ++i) {
    const YAML::Node n = params.required(names[i]);
    v[i] = params.number(n, names[i]);
    if (const std::string problem = passive_param_range_problem(i, v[i], n.Scalar()); !problem.empty())
      params.fail(n, names[i], problem);
  }
  t.params = PassiveParams<double>::from_array(v);

  const Reader noise = top.section("noise");
  noise.check_keys({"marker_sd_mm", "drift_mm", "theta0_sd_deg"});
  t.marker_sd = noise.non_negative("marker_sd_mm", "mm") * 1e-3;
  t.drift = noise.non_negative("drift_mm", "mm") * 1e-3;
  t.theta0_sd = noise.non_negative("theta0_sd_deg", "deg") * M_PI / 180;

  const YAML::Node nr = top.required("not_relaxed");
  if (!nr.IsNull()) {
    if (!nr.IsMap())
      top.fail(nr, "not_relaxed", fmt::format("expected a map or null, got {}", describe(nr)));
    t.not_relaxed = read_not_relaxed(Reader(file, nr, "not_relaxed"));
  }

  read_gaps(top, t);

  read_effects(top, t);
  return t;
}

SyntheticTruth load_truth(const std::filesystem::path& file) {
  return parse_truth(read_text_file(file), file.string());
}

}  // namespace armfit
