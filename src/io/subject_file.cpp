// Reading and checking subject and parameters files. Every problem becomes an InputError
// naming file, line and dotted key, because these files are written by hand from tables and
// the typical mistake (a typo, mm instead of m, a swapped pair) must be found before a fit
// runs for minutes on it.
#include "io/subject_file.hpp"

#include "io/text_file.hpp"
#include "io/yaml_document.hpp"

#include <sys/stat.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cerrno>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <optional>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "armfit/effects.hpp"
#include "armfit/experiment.hpp"
#include "armfit/inertia.hpp"

namespace armfit {
namespace {

namespace fs = std::filesystem;
using Keys = std::initializer_list<std::string_view>;

/// Optimal string alignment distance (Levenshtein plus adjacent transpositions): "hieght"
/// is one edit from "height", as a typist would count it.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

/// "unknown key (did you mean X?)" when a known key is within two edits (all the nearest ones
/// when several tie, e.g. d23 -> d21 or d22), else the list of known keys.
template <class Known>
std::string unknown_key_reason(std::string_view key, const Known& known) {
  // A key that differs only in case (wria for WriA) means that key, not every key two
  // case edits away (WriA and WriB).
  const auto lower = [](std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
  };
  for (std::string_view k : known) {
    if (lower(k) == lower(key)) return fmt::format("unknown key (did you mean {}?)", k);
  }
  constexpr std::size_t max_hint_distance = 2;
  std::size_t best = max_hint_distance + 1;
  std::vector<std::string_view> nearest;
  for (std::string_view k : known) {
    const std::size_t d = edit_distance(key, k);
    if (d < best) {
      best = d;
      nearest.clear();
    }
    if (d == best) nearest.push_back(k);
  }
  if (!nearest.empty()) return fmt::format("unknown key (did you mean {}?)", fmt::join(nearest, " or "));
  return fmt::format("unknown key (known keys: {})", fmt::join(known, ", "));
}

/// Plausibility limits of the subject file's values, generous for any adult: a value above
/// one is in the wrong unit (165 for a height in m is cm), and the fit would run on it.
constexpr double max_body_height_m = 2.5;
constexpr double max_body_mass_kg = 300;
constexpr double max_forearm_mass_kg = 10;
constexpr double max_arm_length_m = 1.0;
constexpr double max_inertia_kg_m2 = 5.0;
constexpr double max_gravity_m_s2 = 100;
constexpr std::string_view hand_load = "a hand load in kg";
constexpr std::string_view hand_load_hint = "g or lb instead of kg";

/// One YAML map of a file being read, with its dotted path, and the checks on its values.
class MapReader {
 public:
  MapReader(std::string file, YAML::Node map, std::string path)
      : file_(std::move(file)), map_(std::move(map)), path_(std::move(path)) {}

  std::string field(std::string_view key) const {
    if (key.empty()) return path_;
    return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
  }

  [[noreturn]] void fail(const YAML::Node& at, std::string_view key, const std::string& reason) const {
    throw InputError(file_, line_of(at), field(key), reason);
  }

  /// Rejects keys that are not plain names, duplicated keys (yaml-cpp 0.7 keeps both and
  /// lookups silently take the first) and keys not in `known`.
  void check_keys(Keys known) const { check_keys_in(known); }
  void check_keys(const std::vector<std::string_view>& known) const { check_keys_in(known); }

  template <class Known>
  void check_keys_in(const Known& known) const {
    std::map<std::string, int> seen;
    for (const auto& kv : map_) {
      const YAML::Node& k = kv.first;
      if (!k.IsScalar()) fail(k, "", fmt::format("a key must be a plain name, got {}", describe(k)));
      const std::string& name = k.Scalar();
      if (const auto it = seen.find(name); it != seen.end()) {
        fail(k, name, fmt::format("duplicated key (first given on line {})", it->second));
      }
      seen.emplace(name, line_of(k));
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        fail(k, name, unknown_key_reason(name, known));
      }
    }
  }

  /// The value of a key, or an undefined node when absent.
  YAML::Node optional(std::string_view key) const { return map_[std::string(key)]; }

  YAML::Node required(std::string_view key) const {
    const YAML::Node n = optional(key);
    if (!n.IsDefined()) fail(map_, key, "missing key");
    return n;
  }

  /// A required sub-map.
  MapReader section(std::string_view key) const { return as_section(required(key), key); }

  MapReader as_section(const YAML::Node& n, std::string_view key) const {
    if (!n.IsMap()) fail(n, key, fmt::format("expected a map, got {}", describe(n)));
    return MapReader(file_, n, field(key));
  }

  /// Any finite number; YAML's .nan and .inf are rejected (they parse as numbers).
  double number(const YAML::Node& n, std::string_view key) const {
    if (!n.IsScalar()) fail(n, key, fmt::format("expected a number, got {}", describe(n)));
    const std::string& s = n.Scalar();
    static const std::initializer_list<std::string_view> non_finite = {
        ".nan", ".NaN", ".NAN", ".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF",
        "-.inf", "-.Inf", "-.INF"};
    if (std::find(non_finite.begin(), non_finite.end(), s) != non_finite.end()) {
      fail(n, key, fmt::format("must be a finite number, got {}", s));
    }
    // from_chars, not yaml-cpp's stream conversion: locale-independent and correctly
    // rounded, which format_params_yaml's bit-exact round trip relies on.
    std::string_view t = s;
    if (t.size() > 1 && t[0] == '+' && t[1] != '-') t.remove_prefix(1);
    double v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec == std::errc::result_out_of_range) {
      fail(n, key, fmt::format("number {} is out of range", quote_text(s)));
    }
    if (ec != std::errc() || end != t.data() + t.size()) {
      fail(n, key, fmt::format("expected a number, got {}", quote_text(s)));
    }
    if (!std::isfinite(v)) fail(n, key, fmt::format("must be a finite number, got {}", s));
    return v;
  }

  double number(std::string_view key) const { return number(required(key), key); }

  /// A required number > 0; `what` names its kind and unit, e.g. "a length in m".
  double positive(std::string_view key, std::string_view what) const {
    const YAML::Node n = required(key);
    const double v = number(n, key);
    if (!(v > 0)) fail(n, key, fmt::format("must be > 0 ({}), got {}", what, n.Scalar()));
    return v;
  }

  /// A required number > 0 and <= max: beyond max it is not plausible in the unit the file
  /// uses (a height of 165 is in cm, not m). `hint` names the likely mistake.
  double plausible(std::string_view key, std::string_view what, double max, std::string_view hint) const {
    const double v = positive(key, what);
    if (v > max) upper_check(required(key), key, what, max, hint);
    return v;
  }

  [[noreturn]] void upper_check(const YAML::Node& n, std::string_view key, std::string_view what, double max,
                                std::string_view hint) const {
    fail(n, key, fmt::format("{} is not a plausible value ({}, at most {}; {}?)", n.Scalar(), what, max, hint));
  }

  /// Text (a scalar); an absent key gives `fallback`.
  std::string text(std::string_view key, const std::string& fallback) const {
    const YAML::Node n = optional(key);
    if (!n.IsDefined()) return fallback;
    if (n.IsNull()) return "";
    if (!n.IsScalar()) fail(n, key, fmt::format("expected text, got {}", describe(n)));
    return n.Scalar();
  }

  const std::string& file() const { return file_; }
  const YAML::Node& node() const { return map_; }

 private:
  std::string file_;
  YAML::Node map_;
  std::string path_;
};

std::string read_subject_name(const MapReader& top) {
  const YAML::Node n = top.required("subject");
  if (!n.IsScalar() && !n.IsNull()) {
    top.fail(n, "subject", fmt::format("expected a name, got {}", describe(n)));
  }
  const std::string name = n.IsNull() ? "" : n.Scalar();
  if (name.find_first_not_of(" \t") == std::string::npos) {
    top.fail(n, "subject", "must be a non-empty name");
  }
  return name;
}

ArmGeometry<double> read_arm(const MapReader& arm) {
  constexpr std::string_view length = "a length in m";
  // Plausibility limits far above any forearm: beyond them the unit is wrong.
  constexpr double max_length = max_arm_length_m;
  constexpr std::string_view mm = "mm or cm instead of m";
  const auto len = [&](std::string_view key) { return arm.plausible(key, length, max_length, mm); };
  ArmGeometry<double> a{};
  a.m_arm = arm.plausible("m_arm", "a mass in kg", max_forearm_mass_kg, "g instead of kg");
  a.d11 = len("d11");
  a.d12 = len("d12");
  a.d21 = len("d21");
  a.d22 = len("d22");
  a.x1t = len("x1t");
  a.x2t = len("x2t");
  a.x10 = len("x10");
  a.x20 = len("x20");
  a.l_arm = len("l_arm");
  a.d_arm = len("d_arm");
  a.d_load = len("d_load");
  a.r_arm = len("r_arm");
  if (!(a.d22 > a.d21)) {
    const YAML::Node n = arm.required("d22");
    arm.fail(n, "d22",
             fmt::format("must be greater than d21 = {} m (the triceps path, eq. 6, needs "
                         "sqrt(d22^2 - d21^2)), got {}",
                         a.d21, n.Scalar()));
  }
  return a;
}

/// Listed J per hand load. Loads are compared as numbers, so "1" and "1.0" are one load.
std::map<double, double> read_listed_J(const MapReader& arm) {
  std::map<double, double> J;
  const YAML::Node n = arm.optional("J");
  if (!n.IsDefined()) return J;
  if (!n.IsMap()) {
    arm.fail(n, "J", fmt::format("expected a map of hand load [kg] to J [kg m^2], got {}", describe(n)));
  }
  std::map<double, int> load_line;
  for (const auto& kv : n) {
    const YAML::Node& k = kv.first;
    const YAML::Node& v = kv.second;
    // The key is read with the value checks, but reported as a key of the J map.
    double load = 0;
    try {
      load = arm.number(k, "J");
    } catch (const InputError&) {
      arm.fail(k, "J", fmt::format("load key {} is not a hand load (a finite number of kg, >= 0)",
                                   describe(k)));
    }
    if (load < 0) arm.fail(k, "J", fmt::format("load key {} must be >= 0 kg", k.Scalar()));
    if (load > max_hand_load_kg) {
      arm.fail(k, "J", fmt::format("load key {} is not a plausible hand load (kg, at most {}; {}?)", k.Scalar(),
                                   max_hand_load_kg, hand_load_hint));
    }
    if (const auto it = load_line.find(load); it != load_line.end()) {
      arm.fail(k, "J", fmt::format("load {} kg listed twice (first on line {})", load, it->second));
    }
    load_line.emplace(load, line_of(k));
    const std::string field = fmt::format("J.{}", k.Scalar());
    const double value = arm.number(v, field);
    if (!(value > 0)) {
      arm.fail(v, field, fmt::format("must be > 0 (a moment of inertia in kg m^2), got {}", v.Scalar()));
    }
    if (value > max_inertia_kg_m2) {
      arm.upper_check(v, field, "a moment of inertia in kg m^2", max_inertia_kg_m2, "g or cm instead of kg and m");
    }
    J.emplace(load, value);
  }
  return J;
}

JointLimits<double> read_limits(const MapReader& lim) {
  JointLimits<double> l{};
  const YAML::Node n1 = lim.required("theta_lim1");
  const YAML::Node n2 = lim.required("theta_lim2");
  l.theta_lim1 = lim.number(n1, "theta_lim1");
  l.theta_lim2 = lim.number(n2, "theta_lim2");
  if (l.theta_lim1 > M_PI) {
    lim.fail(n1, "theta_lim1",
             fmt::format("must be <= pi (3.14159 rad, the straight arm), got {}", n1.Scalar()));
  }
  if (l.theta_lim2 < 0) lim.fail(n2, "theta_lim2", fmt::format("must be >= 0 rad, got {}", n2.Scalar()));
  if (!(l.theta_lim2 < l.theta_lim1)) {
    lim.fail(n2, "theta_lim2",
             fmt::format("must be less than theta_lim1 ({} rad), got {}", l.theta_lim1, n2.Scalar()));
  }
  return l;
}

MuscleTorqueSign read_muscle_torque_sign(const MapReader& map, const YAML::Node& n) {
  constexpr std::string_view key = "muscle_torque_sign";
  if (!n.IsScalar()) map.fail(n, key, fmt::format("expected consistent|as_printed, got {}", describe(n)));
  try {
    return parse_muscle_torque_sign(n.Scalar());
  } catch (const std::invalid_argument&) {
    map.fail(n, key,
             fmt::format("unknown value {} (expected consistent|as_printed)", quote_text(n.Scalar())));
  }
}

void read_model_options(const MapReader& model, Subject& s) {
  model.check_keys({"muscle_torque_sign", "gravity"});
  if (const YAML::Node n = model.optional("muscle_torque_sign"); n.IsDefined()) {
    s.sign = read_muscle_torque_sign(model, n);
  }
  if (const YAML::Node n = model.optional("gravity"); n.IsDefined()) {
    s.gravity = model.number(n, "gravity");
    if (!(s.gravity > 0)) {
      model.fail(n, "gravity", fmt::format("must be > 0 (m/s^2), got {}", n.Scalar()));
    }
    if (s.gravity > max_gravity_m_s2) {
      model.upper_check(n, "gravity", "an acceleration in m/s^2", max_gravity_m_s2, "cm/s^2 instead of m/s^2");
    }
  }
}

/// Table 2 of the journal lists J values that eq. 12 does not reproduce; say which are used.
std::vector<std::string> inertia_warnings(const std::string& file, const Subject& s) {
  constexpr double tolerance = 0.05;
  std::vector<std::string> w;
  for (const auto& [load, J] : s.J_listed) {
    const double eq12 = inertia_eq12(s.arm, load);
    const double rel = (J - eq12) / eq12;
    if (std::abs(rel) > tolerance) {
      w.push_back(fmt::format(
          "{}: subject {}, load {} kg: listed J = {} kg m^2 differs from eq. 12 ({:.3g} kg m^2) "
          "by {:+.0f} %; using the listed value",
          file, s.name, load, J, eq12, 100 * rel));
    }
  }
  return w;
}

/// Table 1's markers and the trigger block's two, as the keys of `markers:`.
const Keys canonical_markers = {"ShoTop", "ShoFro", "ShoRea", "ElbOut", "ElbIn",
                                "WriA",   "WriB",   "Hand",   "TrigA",  "TrigB"};

bool is_blank(const std::string& s) { return s.find_first_not_of(" \t") == std::string::npos; }

/// `markers:`: canonical name -> name in the recording files. Names are checked against the
/// names every marker is finally looked up under (MarkerNameMap::in_file), so a marker
/// mapped onto an unlisted marker's own name is caught too.
MarkerNameMap read_markers(const MapReader& top) {
  MarkerNameMap m;
  const YAML::Node n = top.optional("markers");
  if (!n.IsDefined()) return m;
  if (!n.IsMap()) {
    top.fail(n, "markers",
             fmt::format("expected a map of marker name (ShoTop, ..., TrigB) to the name in the "
                         "recording files, got {}{}",
                         describe(n), n.IsNull() ? " (leave the key out for none)" : ""));
  }
  const MapReader markers(top.file(), n, "markers");
  markers.check_keys(canonical_markers);
  for (const auto& kv : n) {
    const std::string& canonical = kv.first.Scalar();
    const YAML::Node& v = kv.second;
    if (!v.IsScalar() && !v.IsNull()) {
      markers.fail(v, canonical,
                   fmt::format("expected the marker's name in the recording files, got {}", describe(v)));
    }
    const std::string name = v.IsNull() ? "" : v.Scalar();
    if (is_blank(name)) markers.fail(v, canonical, "must be a non-empty marker name");
    if (const std::size_t colon = name.find(':'); colon != std::string::npos) {
      markers.fail(v, canonical,
                   fmt::format("{} contains ':'; give the name without the subject prefix (e.g. {})",
                               quote_text(name), quote_text(name.substr(colon + 1))));
    }
    m.file_name_of.emplace(canonical, name);
  }
  std::map<std::string, std::pair<std::string, int>> taken;  // file name -> canonical, line
  for (const auto& kv : n) {
    const std::string& canonical = kv.first.Scalar();
    const YAML::Node& v = kv.second;
    const std::string& name = v.Scalar();
    if (const auto it = taken.find(name); it != taken.end()) {
      markers.fail(v, canonical,
                   fmt::format("{} is already the file name of {} (line {}); two markers cannot "
                               "share one name",
                               quote_text(name), it->second.first, it->second.second));
    }
    taken.emplace(name, std::make_pair(canonical, line_of(v)));
    const bool other_canonical =
        name != canonical &&
        std::find(canonical_markers.begin(), canonical_markers.end(), name) != canonical_markers.end();
    if (other_canonical && m.file_name_of.count(name) == 0) {
      markers.fail(v, canonical,
                   fmt::format("{} is the file name of marker {} too, which is not listed and so "
                               "keeps its own name; map {} as well (e.g. {}: {} for a swap)",
                               quote_text(name), name, name, name, canonical));
    }
  }
  return m;
}

/// A boolean (recordings' exclude, fit.weight_by_spread): only YAML 1.2 booleans. yaml-cpp
/// would also take YAML 1.1's yes/no/on/off, whose meaning many readers no longer share (and
/// "no" as a country code or a word is common).
bool read_boolean(const MapReader& entry, const YAML::Node& n, std::string_view key) {
  static const Keys yes = {"true", "True", "TRUE"};
  static const Keys no = {"false", "False", "FALSE"};
  static const Keys yaml11 = {"y",   "Y",   "yes", "Yes", "YES", "n",   "N",  "no",
                              "No",  "NO",  "on",  "On",  "ON",  "off", "Off", "OFF"};
  const auto in = [](Keys set, const std::string& s) {
    return std::find(set.begin(), set.end(), s) != set.end();
  };
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (in(yes, s)) return true;
    if (in(no, s)) return false;
    if (in(yaml11, s)) {
      entry.fail(n, key,
                 fmt::format("expected true or false, got {} (yes/no/on/off are not accepted as "
                             "booleans; write true or false)",
                             quote_text(s)));
    }
  }
  entry.fail(n, key, fmt::format("expected true or false, got {}", describe(n)));
}

/// An experiment number, 1, 2 or 3 (also written 2.0 or "2"); `key` names it in messages.
Experiment read_experiment(const MapReader& entry, const YAML::Node& n,
                           std::string_view key = "experiment") {
  constexpr std::string_view expected = "expected the experiment number 1, 2 or 3";
  if (!n.IsScalar()) entry.fail(n, key, fmt::format("{}, got {}", expected, describe(n)));
  double v = 0;
  try {
    v = entry.number(n, key);
  } catch (const InputError&) {
    entry.fail(n, key, fmt::format("{}, got {}", expected, quote_text(n.Scalar())));
  }
  if (v >= 1 && v <= 3 && v == std::floor(v)) {
    if (const auto e = experiment_from_number(static_cast<long>(v))) return *e;
  }
  entry.fail(n, key, fmt::format("unknown experiment {} (expected 1, 2 or 3)", n.Scalar()));
}

/// A list of marker names (>= `min` of them, each non-empty, no ':' and none twice).
std::vector<std::string> read_marker_list(const MapReader& m, const YAML::Node& n, std::string_view key,
                                          std::size_t min) {
  if (!n.IsSequence())
    m.fail(n, key, fmt::format("expected a list of marker names, e.g. [RELB, RMEL], got {}", describe(n)));
  std::vector<std::string> out;
  for (const YAML::Node& v : n) {
    if (!v.IsScalar() || is_blank(v.Scalar()))
      m.fail(v, key, fmt::format("expected a marker name, got {}", describe(v)));
    const std::string& name = v.Scalar();
    if (name.find(':') != std::string::npos)
      m.fail(v, key, fmt::format("{} contains ':'; give the name without the subject prefix", quote_text(name)));
    if (std::find(out.begin(), out.end(), name) != out.end())
      m.fail(v, key, fmt::format("{} listed twice", quote_text(name)));
    out.push_back(name);
  }
  if (out.size() < min)
    m.fail(n, key, fmt::format("needs at least {} marker{}, got {}", min, min == 1 ? "" : "s", out.size()));
  return out;
}

/// `joint_centres:` {shoulder|elbow|wrist: {mean: [...]} | {marker: X} | {functional: {...}}}.
JointCentresSection read_joint_centres(const MapReader& top, const fs::path& subject_file) {
  JointCentresSection out;
  const YAML::Node n = top.optional("joint_centres");
  if (!n.IsDefined()) return out;
  const MapReader jc = top.as_section(n, "joint_centres");
  jc.check_keys({"shoulder", "elbow", "wrist"});
  for (const char* centre : {"shoulder", "elbow", "wrist"}) {
    const YAML::Node c = jc.optional(centre);
    if (!c.IsDefined()) continue;
    constexpr std::string_view forms = "{mean: [MARKERS]}, {marker: NAME} or {functional: {calibration: FILE, "
                                       "reference: [MARKERS], moving: [MARKERS]}}";
    if (!c.IsMap() || c.size() != 1)
      jc.fail(c, centre, fmt::format("expected one of {}, got {}", forms, describe(c)));
    const MapReader m = jc.as_section(c, centre);
    m.check_keys({"mean", "marker", "functional"});
    JointCentreSpec spec;
    if (const YAML::Node v = m.optional("mean"); v.IsDefined()) {
      spec.kind = JointCentreSpec::Kind::mean_of_markers;
      spec.markers = read_marker_list(m, v, "mean", 1);
    } else if (const YAML::Node one = m.optional("marker"); one.IsDefined()) {
      spec.kind = JointCentreSpec::Kind::marker;
      if (!one.IsScalar() || is_blank(one.Scalar()))
        m.fail(one, "marker", fmt::format("expected a marker name, got {}", describe(one)));
      spec.markers = {one.Scalar()};
    } else {
      const MapReader f = m.as_section(m.optional("functional"), "functional");
      f.check_keys({"calibration", "reference", "moving", "axis_markers"});
      spec.kind = JointCentreSpec::Kind::functional;
      const YAML::Node cal = f.required("calibration");
      if (!cal.IsScalar() || is_blank(cal.Scalar()))
        f.fail(cal, "calibration", fmt::format("expected the calibration recording's path, got {}", describe(cal)));
      spec.calibration_file = (subject_file.parent_path() / fs::path(cal.Scalar())).lexically_normal().string();
      spec.reference = read_marker_list(f, f.required("reference"), "reference", 3);
      spec.moving = read_marker_list(f, f.required("moving"), "moving", 1);
      if (const YAML::Node a = f.optional("axis_markers"); a.IsDefined())
        spec.axis_markers = read_marker_list(f, a, "axis_markers", 1);
      for (const std::string& r : spec.reference)
        if (std::find(spec.moving.begin(), spec.moving.end(), r) != spec.moving.end())
          f.fail(f.required("moving"), "moving",
                 fmt::format("{} is a reference marker too: the moving markers are on the other segment",
                             quote_text(r)));
    }
    (std::string_view(centre) == "shoulder" ? out.shoulder
                                            : std::string_view(centre) == "elbow" ? out.elbow : out.wrist) = spec;
  }
  return out;
}

/// `release:` (an entry's, or the top-level default): a method name (automatic, trigger,
/// motion, file_zero) or a map {time: SECONDS} | {event: LABEL} | {analog: CHANNEL[, threshold: LEVEL]}.
ReleaseSpec read_release(const MapReader& map, const YAML::Node& n, std::string_view key) {
  ReleaseSpec r;
  r.line = line_of(n);
  constexpr std::string_view forms =
      "automatic, trigger, motion, file_zero, {time: SECONDS}, {event: LABEL} or {analog: CHANNEL, threshold: LEVEL}";
  if (n.IsScalar()) {
    const std::string& v = n.Scalar();
    for (ReleaseMethod m : {ReleaseMethod::automatic, ReleaseMethod::trigger, ReleaseMethod::motion,
                            ReleaseMethod::file_zero}) {
      if (v == to_string(m)) {
        r.method = m;
        return r;
      }
    }
    if (v == "time" || v == "event" || v == "analog")
      map.fail(n, key, fmt::format("{} needs its value: write {{{}: ...}}", v, v));
    map.fail(n, key, fmt::format("unknown release method {} (expected {})", quote_text(v), forms));
  }
  if (!n.IsMap()) map.fail(n, key, fmt::format("expected {}, got {}", forms, describe(n)));
  const MapReader m = map.as_section(n, key);
  m.check_keys({"time", "event", "analog", "threshold"});
  int given = 0;
  for (const char* k : {"time", "event", "analog"}) given += m.optional(k).IsDefined() ? 1 : 0;
  if (given != 1) map.fail(n, key, fmt::format("expected exactly one of time, event, analog, got {}", given));
  if (const YAML::Node t = m.optional("time"); t.IsDefined()) {
    r.method = ReleaseMethod::time;
    r.time_s = m.number(t, "time");
  } else if (const YAML::Node e = m.optional("event"); e.IsDefined()) {
    r.method = ReleaseMethod::event;
    if (!e.IsScalar()) m.fail(e, "event", fmt::format("expected an event label, got {}", describe(e)));
    r.event = e.Scalar();
  } else {
    const YAML::Node a = m.optional("analog");
    r.method = ReleaseMethod::analog;
    if (!a.IsScalar() || is_blank(a.Scalar()))
      m.fail(a, "analog", fmt::format("expected an analog channel's label, got {}", describe(a)));
    r.channel = a.Scalar();
  }
  if (const YAML::Node th = m.optional("threshold"); th.IsDefined()) {
    if (r.method != ReleaseMethod::analog) m.fail(th, "threshold", "a threshold belongs to {analog: CHANNEL}");
    r.threshold = m.number(th, "threshold");
  }
  return r;
}

/// An entry's `columns:` {time: NAME, angle: NAME, time_unit: s|ms|us, angle_unit: rad|deg}.
AngleColumns read_columns(const MapReader& entry, const YAML::Node& n) {
  AngleColumns c;
  c.line = line_of(n);
  if (!n.IsMap())
    entry.fail(n, "columns",
               fmt::format("expected a map {{time: NAME, angle: NAME, time_unit: s|ms, angle_unit: rad|deg}}, got {}",
                           describe(n)));
  const MapReader m = entry.as_section(n, "columns");
  m.check_keys({"time", "angle", "time_unit", "angle_unit"});
  for (const char* k : {"time", "angle"}) {
    const YAML::Node v = m.optional(k);
    if (!v.IsDefined()) continue;
    if (!v.IsScalar() || is_blank(v.Scalar()))
      m.fail(v, k, fmt::format("expected the column's name in the file's header, got {}", describe(v)));
    (std::string_view(k) == "time" ? c.time : c.angle) = v.Scalar();
  }
  if (const YAML::Node u = m.optional("time_unit"); u.IsDefined()) {
    const std::string v = u.IsScalar() ? u.Scalar() : "";
    if (v == "s") c.time_unit_s = 1.0;
    else if (v == "ms") c.time_unit_s = 1e-3;
    else if (v == "us") c.time_unit_s = 1e-6;
    else m.fail(u, "time_unit", fmt::format("expected s, ms or us, got {}", describe(u)));
  }
  if (const YAML::Node u = m.optional("angle_unit"); u.IsDefined()) {
    const std::string v = u.IsScalar() ? u.Scalar() : "";
    if (v == "rad") c.angle_unit_rad = 1.0;
    else if (v == "deg") c.angle_unit_rad = M_PI / 180;
    else m.fail(u, "angle_unit", fmt::format("expected rad or deg, got {}", describe(u)));
  }
  return c;
}

/// `recordings:`, paths resolved against the subject file's folder. The files are not opened.
std::vector<RecordingEntry> read_recordings(const MapReader& top, const fs::path& subject_file) {
  std::vector<RecordingEntry> out;
  ReleaseSpec default_release;
  if (const YAML::Node d = top.optional("release"); d.IsDefined()) default_release = read_release(top, d, "release");
  const YAML::Node list = top.optional("recordings");
  if (!list.IsDefined()) return out;
  constexpr std::string_view entry_form = "{file: PATH, experiment: 1|2|3, load: KG}";
  if (!list.IsSequence()) {
    top.fail(list, "recordings",
             fmt::format("expected a list of entries {}, got {}{}", entry_form, describe(list),
                         list.IsNull() ? " (leave the key out, or write [], for none)" : ""));
  }
  const fs::path folder = subject_file.parent_path();
  std::map<fs::path, std::size_t> first_of;  // resolved path -> index into out
  std::map<std::pair<std::uintmax_t, std::uintmax_t>, std::size_t> same_file;  // (device, inode) -> index
  std::size_t index = 0;
  for (const YAML::Node& item : list) {
    ++index;
    const std::string path = fmt::format("recordings[{}]", index);
    if (!item.IsMap()) {
      throw InputError(top.file(), line_of(item), path,
                       fmt::format("expected a map {}, got {}", entry_form, describe(item)));
    }
    const MapReader entry(top.file(), item, path);
    entry.check_keys({"file", "experiment", "load", "exclude", "note", "release", "columns"});
    RecordingEntry r;
    r.line = line_of(item);

    const YAML::Node f = entry.required("file");
    if (!f.IsScalar() && !f.IsNull()) {
      entry.fail(f, "file", fmt::format("expected a file path, got {}", describe(f)));
    }
    r.file_as_written = f.IsNull() ? "" : f.Scalar();
    if (is_blank(r.file_as_written)) entry.fail(f, "file", "must be a non-empty file path");
    const fs::path raw = folder / fs::path(r.file_as_written);
    r.file = raw.lexically_normal();
    struct stat st {};
    const bool exists = ::stat(raw.c_str(), &st) == 0;
    if (exists) {
      // lexically_normal folds "dir/.." without looking at dir, which is wrong when dir is a
      // symbolic link: then the path as written is the one that names the file.
      struct stat norm {};
      if (::stat(r.file.c_str(), &norm) != 0 || norm.st_dev != st.st_dev || norm.st_ino != st.st_ino) r.file = raw;
    }

    r.experiment = read_experiment(entry, entry.required("experiment"));

    const YAML::Node load = entry.required("load");
    r.load_kg = entry.number(load, "load");
    if (r.load_kg < 0) {
      entry.fail(load, "load", fmt::format("must be >= 0 (a hand load in kg), got {}", load.Scalar()));
    }
    if (r.load_kg > max_hand_load_kg) entry.upper_check(load, "load", hand_load, max_hand_load_kg, hand_load_hint);
    r.load_kg += 0.0;  // -0 -> +0

    if (const YAML::Node x = entry.optional("exclude"); x.IsDefined()) r.exclude = read_boolean(entry, x, "exclude");
    r.note = entry.text("note", "");
    r.release = default_release;
    if (const YAML::Node x = entry.optional("release"); x.IsDefined()) r.release = read_release(entry, x, "release");
    if (const YAML::Node x = entry.optional("columns"); x.IsDefined()) r.columns = read_columns(entry, x);

    if (const auto it = first_of.find(r.file); it != first_of.end()) {
      const RecordingEntry& first = out[it->second];
      const std::string written =
          first.file_as_written == r.file_as_written
              ? ""
              : fmt::format(", written {}", quote_text(first.file_as_written));
      entry.fail(f, "file",
                 fmt::format("{} listed twice (also recordings[{}] on line {}{})",
                             quote_text(r.file_as_written), it->second + 1, first.line, written));
    }
    // The same file under another spelling (absolute path, symbolic link, "a/../x.csv", a
    // hard link): compared by identity, device and inode, when it exists.
    if (exists) {
      const auto id = std::make_pair(static_cast<std::uintmax_t>(st.st_dev), static_cast<std::uintmax_t>(st.st_ino));
      if (const auto it = same_file.find(id); it != same_file.end()) {
        const RecordingEntry& first = out[it->second];
        entry.fail(f, "file",
                   fmt::format("{} is the same file as recordings[{}] on line {}, written {} (same device and "
                               "inode): a recording may be listed only once",
                               quote_text(r.file_as_written), it->second + 1, first.line,
                               quote_text(first.file_as_written)));
      }
      same_file.emplace(id, out.size());
    }
    first_of.emplace(r.file, out.size());
    out.push_back(std::move(r));
  }
  return out;
}

/// A list of `fit:`, checked for its form: a sequence, non-empty unless `may_be_empty`.
/// `items` describes the entries, e.g. "experiment numbers 1, 2 or 3, e.g. [2, 3]".
void check_list(const MapReader& map, const YAML::Node& n, std::string_view key,
                std::string_view items, bool may_be_empty) {
  if (!n.IsSequence()) {
    map.fail(n, key, fmt::format("expected a list of {}, got {}{}", items, describe(n),
                                 n.IsNull() ? " (leave the key out for the default)" : ""));
  }
  if (n.size() == 0 && !may_be_empty) map.fail(n, key, fmt::format("must list at least one entry ({})", items));
}

/// "[2, 3]", for messages about the default lists.
std::string experiment_list_text(const std::vector<Experiment>& list) {
  std::vector<int> numbers;
  for (const Experiment e : list) numbers.push_back(number(e));
  return fmt::format("[{}]", fmt::join(numbers, ", "));
}

/// A list of distinct experiments; entries named key[N], N counted from 1.
std::vector<Experiment> read_experiment_list(const MapReader& map, const YAML::Node& list,
                                             std::string_view key, bool may_be_empty) {
  check_list(map, list, key, "experiment numbers 1, 2 or 3, e.g. [2, 3]", may_be_empty);
  std::vector<Experiment> out;
  std::size_t index = 0;
  for (const YAML::Node& item : list) {
    ++index;
    const std::string field = fmt::format("{}[{}]", key, index);
    const Experiment e = read_experiment(map, item, field);
    if (const auto it = std::find(out.begin(), out.end(), e); it != out.end()) {
      map.fail(item, field,
               fmt::format("experiment {} listed twice (also {}[{}])", number(e), map.field(key),
                           it - out.begin() + 1));
    }
    out.push_back(e);
  }
  return out;
}

/// A time window [s] of `fit:`, > 0 and, when `max_s` is given, <= max_s.
double read_window(const MapReader& map, const YAML::Node& n, std::string_view key,
                   std::optional<double> max_s) {
  const double v = map.number(n, key);
  if (!(v > 0) || (max_s && v > *max_s)) {
    const std::string range = max_s ? fmt::format("> 0 and <= {}", *max_s) : "> 0";
    map.fail(n, key, fmt::format("must be {} (a time window in s), got {}", range, n.Scalar()));
  }
  return v;
}

/// Longest MAE window accepted [s]: the free swings are over well before; a larger value is
/// more likely ms than s.
constexpr double max_fit_window_s = 10.0;

/// `fit:`, every key optional (FitSettings' defaults otherwise); earlier_fit resolved against
/// the subject file's folder, not opened.
FitSettings read_fit(const MapReader& top, const fs::path& subject_file) {
  FitSettings fit;
  const YAML::Node n = top.optional("fit");
  if (!n.IsDefined()) return fit;
  if (!n.IsMap()) {
    top.fail(n, "fit",
             fmt::format("expected a map of fit settings, got {}{}", describe(n),
                         n.IsNull() ? " (leave the key out, or write {}, for the defaults)" : ""));
  }
  const MapReader map(top.file(), n, "fit");
  map.check_keys({"experiments", "loads", "window", "weight_by_spread", "validation", "earlier_fit",
                  "algorithm", "muscle_torque_sign"});

  const YAML::Node experiments = map.optional("experiments");
  if (experiments.IsDefined()) {
    fit.experiments = read_experiment_list(map, experiments, "experiments", false);
  }

  if (const YAML::Node loads = map.optional("loads"); loads.IsDefined()) {
    check_list(map, loads, "loads", "hand loads in kg, e.g. [0, 1, 2]", false);
    fit.loads.clear();
    std::size_t index = 0;
    for (const YAML::Node& item : loads) {
      ++index;
      const std::string field = fmt::format("loads[{}]", index);
      double load = map.number(item, field);
      if (load < 0) {
        map.fail(item, field, fmt::format("must be >= 0 (a hand load in kg), got {}", item.Scalar()));
      }
      if (load > max_hand_load_kg) map.upper_check(item, field, hand_load, max_hand_load_kg, hand_load_hint);
      load += 0.0;  // -0 -> +0
      // Compared as numbers, so 1 and 1.0 are one load.
      if (const auto it = std::find(fit.loads.begin(), fit.loads.end(), load); it != fit.loads.end()) {
        map.fail(item, field,
                 fmt::format("load {} kg listed twice (also fit.loads[{}])", load,
                             it - fit.loads.begin() + 1));
      }
      fit.loads.push_back(load);
    }
  }

  if (const YAML::Node w = map.optional("window"); w.IsDefined()) {
    fit.window_s = read_window(map, w, "window", max_fit_window_s);
  }
  if (const YAML::Node b = map.optional("weight_by_spread"); b.IsDefined()) {
    fit.weight_by_spread = read_boolean(map, b, "weight_by_spread");
  }

  if (const YAML::Node v = map.optional("validation"); v.IsDefined()) {
    if (!v.IsMap()) {
      map.fail(v, "validation",
               fmt::format("expected a map {{experiments: [1], window: S}}, got {}{}", describe(v),
                           v.IsNull() ? " (leave the key out, or write {}, for the defaults)" : ""));
    }
    const MapReader val = map.as_section(v, "validation");
    val.check_keys({"experiments", "window"});
    if (const YAML::Node e = val.optional("experiments"); e.IsDefined()) {
      fit.validation_experiments = read_experiment_list(val, e, "experiments", true);
    }
    if (const YAML::Node w = val.optional("window"); w.IsDefined()) {
      fit.validation_window_s = read_window(val, w, "window", std::nullopt);
    }
  }
  // A held-out experiment must not also be fitted. The message points at the entry the user
  // wrote: the held-out one, or the fitted one when the held-out list is the default.
  const YAML::Node v = map.optional("validation");
  const bool held_out_given = v.IsDefined() && v["experiments"].IsDefined();
  for (std::size_t i = 0; i < fit.validation_experiments.size(); ++i) {
    const Experiment e = fit.validation_experiments[i];
    const auto fitted = std::find(fit.experiments.begin(), fit.experiments.end(), e);
    if (fitted == fit.experiments.end()) continue;
    const std::string reason = fmt::format("experiment {} is both fitted and held out", number(e));
    if (held_out_given) {
      const MapReader val(map.file(), v, map.field("validation"));
      val.fail(v["experiments"][i], fmt::format("experiments[{}]", i + 1),
               experiments.IsDefined()
                   ? reason
                   : fmt::format("{} (fit.experiments is {} by default)", reason,
                                 experiment_list_text(FitSettings{}.experiments)));
    }
    const std::size_t j = static_cast<std::size_t>(fitted - fit.experiments.begin());
    map.fail(experiments[j], fmt::format("experiments[{}]", j + 1),
             fmt::format("{} (fit.validation.experiments is {} by default; write "
                         "validation: {{experiments: []}} to hold none out)",
                         reason, experiment_list_text(FitSettings{}.validation_experiments)));
  }

  if (const YAML::Node f = map.optional("earlier_fit"); f.IsDefined()) {
    if (!f.IsScalar() && !f.IsNull()) {
      map.fail(f, "earlier_fit", fmt::format("expected the path of a parameters file, got {}", describe(f)));
    }
    const std::string written = f.IsNull() ? "" : f.Scalar();
    if (is_blank(written)) {
      map.fail(f, "earlier_fit", "must be a non-empty file path (leave the key out for no earlier fit)");
    }
    fit.earlier_fit = (subject_file.parent_path() / fs::path(written)).lexically_normal();
  }

  if (const YAML::Node a = map.optional("algorithm"); a.IsDefined()) {
    constexpr std::string_view accepted = "subplex|nelder_mead";
    if (!a.IsScalar()) map.fail(a, "algorithm", fmt::format("expected {}, got {}", accepted, describe(a)));
    const std::string& name = a.Scalar();
    if (name == "subplex") {
      fit.algorithm = FitAlgorithm::subplex;
    } else if (name == "nelder_mead") {
      fit.algorithm = FitAlgorithm::nelder_mead;
    } else {
      map.fail(a, "algorithm", fmt::format("unknown algorithm {} (expected {})", quote_text(name), accepted));
    }
  }

  if (const YAML::Node m = map.optional("muscle_torque_sign"); m.IsDefined()) {
    fit.muscle_torque_sign = read_muscle_torque_sign(map, m);
  }
  return fit;
}

std::string yaml_quoted(const std::string& s) {
  YAML::Emitter e;
  e << YAML::DoubleQuoted << s;
  if (!e.good()) throw std::invalid_argument("cannot write as YAML text: " + e.GetLastError());
  return e.c_str();
}

}  // namespace

LoadedSubject load_subject(const std::filesystem::path& file) {
  const std::string name = file.string();
  const MapReader top(name, read_yaml_map_file(file), "");
  top.check_keys({"subject", "body", "arm", "limits", "model", "markers", "joint_centres", "release", "recordings",
                  "fit"});

  LoadedSubject out;
  out.file = file;
  Subject& s = out.subject;
  s.name = read_subject_name(top);

  const MapReader body = top.section("body");
  body.check_keys({"height", "mass"});
  s.height = body.plausible("height", "a length in m", max_body_height_m, "cm instead of m");
  s.body_mass = body.plausible("mass", "a mass in kg", max_body_mass_kg, "g or lb instead of kg");

  const MapReader arm = top.section("arm");
  arm.check_keys({"m_arm", "d11", "d12", "d21", "d22", "x1t", "x2t", "x10", "x20", "l_arm",
                  "d_arm", "d_load", "r_arm", "J"});
  s.arm = read_arm(arm);
  s.J_listed = read_listed_J(arm);

  const MapReader limits = top.section("limits");
  limits.check_keys({"theta_lim1", "theta_lim2"});
  s.limits = read_limits(limits);

  if (const YAML::Node n = top.optional("model"); n.IsDefined()) {
    read_model_options(top.as_section(n, "model"), s);
  }

  out.markers = read_markers(top);
  out.joint_centres = read_joint_centres(top, file);
  out.recordings = read_recordings(top, file);
  out.fit = read_fit(top, file);

  out.warnings = inertia_warnings(name, s);
  return out;
}

namespace {

/// Reads a parameters file: the seven passive parameters (required) and, when `terms` is
/// true, any candidate term's parameters (optional; the term's defaults otherwise).
ModelParams read_params_file(const std::filesystem::path& file, bool terms) {
  const MapReader top(file.string(), read_yaml_map_file(file), "");
  const auto& names = PassiveParams<double>::names;
  std::vector<std::string_view> keys = {"subject", "note"};
  for (const ParamSpec& p : terms ? model_parameters() : std::vector<ParamSpec>(passive_parameters.begin(),
                                                                                 passive_parameters.end()))
    keys.push_back(p.name);
  try {
    top.check_keys(keys);
  } catch (const InputError&) {
    if (terms) throw;
    // A final model given where only the seven are read: say so, not just "unknown key".
    for (const EffectInfo& e : effect_catalogue())
      for (const EffectParameterInfo& p : e.all)
        if (const YAML::Node n = top.optional(p.name); n.IsDefined())
          top.fail(n, p.name,
                   fmt::format("is a parameter of the candidate term {} (a final-model file); this reader "
                               "takes the seven passive parameters only (load_model_params reads both)",
                               e.name));
    throw;
  }
  top.text("subject", "");
  top.text("note", "");
  ModelParams m;
  std::array<double, PassiveParams<double>::size> v{};
  for (std::size_t i = 0; i < v.size(); ++i) {
    const YAML::Node n = top.required(names[i]);
    v[i] = top.number(n, names[i]);
    if (const std::string problem = passive_param_range_problem(i, v[i], n.Scalar()); !problem.empty()) {
      top.fail(n, names[i], problem);
    }
  }
  m.passive = PassiveParams<double>::from_array(v);
  if (!terms) return m;
  auto e = m.effects.as_array();
  for (const EffectInfo& info : effect_catalogue()) {
    bool given = false;
    for (const EffectParameterInfo& p : info.all) {
      const YAML::Node n = top.optional(p.name);
      if (!n.IsDefined()) continue;
      given = true;
      const auto read_one = [&](const YAML::Node& x, const std::string& field) {
        const double value = top.number(x, field);
        if (const std::string problem = param_range_problem(p, value, x.Scalar()); !problem.empty())
          top.fail(x, field, problem);
        return value;
      };
      if (!p.per_experiment) {
        e[p.index] = read_one(n, std::string(p.name));
        continue;
      }
      if (!n.IsSequence() || n.size() != experiment_slots)
        top.fail(n, p.name,
                 fmt::format("expected a list of {} numbers, one per experiment (1, 2, 3), got {}", experiment_slots,
                             describe(n)));
      for (std::size_t j = 0; j < experiment_slots; ++j)
        e[p.index + j] = read_one(n[j], fmt::format("{}[{}]", p.name, j + 1));
    }
    if (given) m.terms.emplace_back(info.name);
  }
  m.effects = EffectParams<double>::from_array(e);
  return m;
}

/// "name: value  # unit" with the value in shortest round-trip form ("{}" is the shortest
/// text that reads back as the same double), the name padded to `width`.
std::string param_line(std::string_view name, const std::string& value, std::string_view unit, std::size_t width) {
  // At least one space after the colon: YAML reads "reflex_threshold:0.37" as one scalar.
  return fmt::format("{:<{}}{:<24} # {}\n", fmt::format("{}:", name), std::max(width, name.size() + 2), value, unit);
}

std::string format_passive_lines(const PassiveParams<double>& p, const std::string& subject,
                                 const std::string& note) {
  std::string out;
  if (!subject.empty()) out += fmt::format("subject: {}\n", yaml_quoted(subject));
  if (!note.empty()) out += fmt::format("note: {}\n", yaml_quoted(note));
  const auto values = p.as_array();
  for (std::size_t i = 0; i < values.size(); ++i)
    out += param_line(passive_parameters[i].name, fmt::format("{}", values[i]), passive_parameters[i].unit, 7);
  return out;
}

}  // namespace

PassiveParams<double> load_params(const std::filesystem::path& file) { return read_params_file(file, false).passive; }

ModelParams load_model_params(const std::filesystem::path& file) { return read_params_file(file, true); }

std::string param_range_problem(const ParamSpec& r, double value, std::string_view text) {
  if (value >= r.lower && value <= r.upper) return "";
  const bool low = value < r.lower;
  return fmt::format("must be {} {} (valid range [{}, {}] {}), got {}", low ? ">=" : "<=", low ? r.lower : r.upper,
                     r.lower, r.upper, r.unit, text);
}

std::string passive_param_range_problem(std::size_t index, double value, std::string_view text) {
  return param_range_problem(passive_parameters.at(index), value, text);
}

std::string format_params_yaml(const PassiveParams<double>& p, const std::string& subject,
                               const std::string& note) {
  return "# armfit passive parameters (symbols of Yu & Wilson, Table 3; SI units)\n" +
         format_passive_lines(p, subject, note);
}

std::string format_model_params_yaml(const ModelParams& m, const std::string& subject, const std::string& note) {
  std::string out =
      "# armfit final model: the passive parameters (symbols of Yu & Wilson, Table 3) refitted with the\n"
      "# candidate terms below, and the terms' parameters (include/armfit/terms/); SI units\n";
  out += format_passive_lines(m.passive, subject, note);
  const auto& v = m.effects.as_array();
  for (std::size_t t = 0; t < effect_count; ++t) {
    if (!effect_active(m.effects, t)) continue;
    const EffectInfo& info = effect_catalogue()[t];
    out += fmt::format("# {}: {}\n", info.name, info.physics);
    for (const EffectParameterInfo& p : info.all) {
      std::string value = fmt::format("{}", v[p.index]);
      if (p.per_experiment) {
        value = "[";
        for (std::size_t j = 0; j < experiment_slots; ++j) value += fmt::format("{}{}", j ? ", " : "", v[p.index + j]);
        value += "]";
      }
      std::string unit(p.unit);
      if (profiled(p)) {
        std::string grid;
        for (std::size_t g = 0; g < p.grid_size; ++g) grid += fmt::format("{}{}", g ? ", " : "", p.grid[g]);
        unit += fmt::format(" (chosen by the diagnosis from {}; held fixed by a fit)", grid);
      } else if (!p.fitted) {
        unit += " (held fixed by the fit)";
      }
      out += param_line(p.name, value, unit, 18);
    }
  }
  return out;
}

MuscleTorqueSign parse_muscle_torque_sign(std::string_view text) {
  if (text == "consistent") return MuscleTorqueSign::consistent;
  if (text == "as_printed") return MuscleTorqueSign::as_printed;
  throw std::invalid_argument(
      fmt::format("unknown muscle torque sign {} (expected consistent|as_printed)", quote_text(text)));
}

std::string_view to_string(MuscleTorqueSign s) {
  switch (s) {
    case MuscleTorqueSign::consistent: return "consistent";
    case MuscleTorqueSign::as_printed: return "as_printed";
  }
  return "consistent";
}

}  // namespace armfit
