#include "nine_muscle/muscle_data.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

#include "io/input_error.hpp"
#include "io/yaml_document.hpp"

#ifndef ARMFIT_SOURCE_DATA_DIR
#define ARMFIT_SOURCE_DATA_DIR ""
#endif
#ifndef ARMFIT_INSTALL_DATA_DIR
#define ARMFIT_INSTALL_DATA_DIR ""
#endif

namespace armfit::nine_muscle {

namespace {

// Field access with the dotted path and line of the nearest node for messages.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& near, const std::string& field, const std::string& reason) const {
    throw InputError(file_, line_of(near), field, reason);
  }

  YAML::Node child(const YAML::Node& parent, const std::string& key, const std::string& field) const {
    if (!parent.IsMap()) fail(parent, field, fmt::format("expected a map, got {}", describe(parent)));
    const YAML::Node n = parent[key];
    if (!n.IsDefined()) fail(parent, field, "missing");
    return n;
  }

  double number(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(n, field, fmt::format("expected a number, got {}", describe(n)));
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, field, fmt::format("expected a number, got {}", describe(n)));
    }
    if (!std::isfinite(v)) fail(n, field, fmt::format("expected a finite number, got {}", describe(n)));
    return v;
  }

  double number(const YAML::Node& parent, const std::string& key, const std::string& prefix) const {
    const std::string field = prefix + "." + key;
    return number(child(parent, key, field), field);
  }

  std::string text(const YAML::Node& parent, const std::string& key, const std::string& prefix) const {
    const std::string field = prefix + "." + key;
    const YAML::Node n = child(parent, key, field);
    if (!n.IsScalar()) fail(n, field, fmt::format("expected a text, got {}", describe(n)));
    return n.Scalar();
  }

  std::vector<double> list(const YAML::Node& parent, const std::string& key, const std::string& prefix) const {
    const std::string field = prefix + "." + key;
    const YAML::Node n = child(parent, key, field);
    if (!n.IsSequence()) fail(n, field, fmt::format("expected a list of numbers, got {}", describe(n)));
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i) v.push_back(number(n[i], fmt::format("{}[{}]", field, i)));
    return v;
  }

  Vec3<double> vec3(const YAML::Node& parent, const std::string& key, const std::string& prefix) const {
    const std::vector<double> v = list(parent, key, prefix);
    if (v.size() != 3) fail(parent[key], prefix + "." + key, fmt::format("expected 3 numbers, got {}", v.size()));
    return {v[0], v[1], v[2]};
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

bool starts_with(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

PathPoint read_point(const Reader& r, const YAML::Node& n, const std::string& field) {
  if (!n.IsMap()) r.fail(n, field, fmt::format("expected a map, got {}", describe(n)));
  PathPoint p;
  p.p = r.vec3(n, "point_m", field);
  for (double c : p.p)
    if (!(std::fabs(c) < 1)) r.fail(n["point_m"], field + ".point_m", "coordinates must be below 1 m");
  const std::string frame = r.text(n, "frame", field);
  const std::string body = r.text(n, "body", field);
  if (frame == "forearm") {
    p.on_forearm = true;
  } else if (frame == "humerus_elbow") {
    p.on_forearm = false;
  } else {
    r.fail(n["frame"], field + ".frame", fmt::format("expected forearm or humerus_elbow, got {}", quote_text(frame)));
  }
  const bool forearm_body = starts_with(body, "ulna") || starts_with(body, "radius") || starts_with(body, "hand");
  if (forearm_body != p.on_forearm)
    r.fail(n["body"], field + ".body",
           fmt::format("body {} does not belong to frame {}", quote_text(body), quote_text(frame)));
  return p;
}

SegmentInertia read_segment(const Reader& r, const YAML::Node& n, const std::string& field) {
  SegmentInertia s;
  s.mass_kg = r.number(n, "mass_kg", field);
  s.com_forearm_m = r.vec3(n, "com_forearm_frame_m", field);
  s.J_about_axis_kgm2 = r.number(n, "moment_of_inertia_about_flexion_axis_kgm2", field);
  if (!(s.mass_kg > 0)) r.fail(n["mass_kg"], field + ".mass_kg", "must be > 0");
  if (!(s.J_about_axis_kgm2 > 0))
    r.fail(n["moment_of_inertia_about_flexion_axis_kgm2"], field + ".moment_of_inertia_about_flexion_axis_kgm2",
           "must be > 0");
  return s;
}

}  // namespace

MuscleData read_muscle_data(const std::string& path) {
  const YAML::Node doc = read_yaml_map_file(path);
  const Reader r(path);
  MuscleData d;
  d.file = path;

  const YAML::Node axis_node = r.child(r.child(doc, "frames", "frames"), "flexion_axis", "frames.flexion_axis");
  const Vec3<double> a = r.vec3(axis_node, "unit_vector", "frames.flexion_axis");
  const double norm = std::sqrt(dot(a, a));
  if (!(std::fabs(norm - 1) <= 1e-4))
    r.fail(axis_node["unit_vector"], "frames.flexion_axis.unit_vector",
           fmt::format("not a unit vector (length {:.6g}, allowed 1 +- 1e-4)", norm));
  d.axis = {a[0] / norm, a[1] / norm, a[2] / norm};

  const YAML::Node seg = r.child(doc, "forearm_hand_segment", "forearm_hand_segment");
  d.arm26 = read_segment(r, r.child(seg, "arm26", "forearm_hand_segment.arm26"), "forearm_hand_segment.arm26");
  d.mobl = read_segment(r, r.child(seg, "MoBL_ARMS_composite_neutral", "forearm_hand_segment.MoBL_ARMS_composite_neutral"),
                        "forearm_hand_segment.MoBL_ARMS_composite_neutral");

  const YAML::Node ms = r.child(doc, "muscles", "muscles");
  if (!ms.IsSequence() || ms.size() == 0)
    r.fail(ms, "muscles", fmt::format("expected a list of muscles, got {}", describe(ms)));
  for (std::size_t i = 0; i < ms.size(); ++i) {
    const YAML::Node m = ms[i];
    const std::string f = fmt::format("muscles[{}]", i);
    if (!m.IsMap()) r.fail(m, f, fmt::format("expected a map, got {}", describe(m)));
    MuscleSpec s;
    s.name = r.text(m, "name", f);
    const std::string fn = "muscles." + s.name;  // fields named by muscle from here on
    const double seed = r.number(m, "seed_index", fn);
    if (seed != std::floor(seed) || seed < 0 || seed > 9)
      r.fail(m["seed_index"], fn + ".seed_index", "expected an integer 0..9");
    s.seed_index = static_cast<int>(seed);
    s.path.push_back(read_point(r, r.child(m, "origin", fn + ".origin"), fn + ".origin"));
    if (m["via_points"].IsDefined()) {
      const YAML::Node v = m["via_points"];
      if (!v.IsSequence()) r.fail(v, fn + ".via_points", fmt::format("expected a list, got {}", describe(v)));
      for (std::size_t j = 0; j < v.size(); ++j)
        s.path.push_back(read_point(r, v[j], fmt::format("{}.via_points[{}]", fn, j)));
    }
    s.path.push_back(read_point(r, r.child(m, "insertion", fn + ".insertion"), fn + ".insertion"));
    s.max_isometric_force = r.number(m, "max_isometric_force_N", fn);
    s.optimal_fiber_length = r.number(m, "optimal_fiber_length_m", fn);
    s.tendon_slack_length = r.number(m, "tendon_slack_length_m", fn);
    if (!(s.max_isometric_force > 0)) r.fail(m["max_isometric_force_N"], fn + ".max_isometric_force_N", "must be > 0");
    if (!(s.optimal_fiber_length > 0))
      r.fail(m["optimal_fiber_length_m"], fn + ".optimal_fiber_length_m", "must be > 0");
    if (!(s.tendon_slack_length >= 0))
      r.fail(m["tendon_slack_length_m"], fn + ".tendon_slack_length_m", "must be >= 0");

    const std::string fc = fn + ".computed";
    const YAML::Node c = r.child(m, "computed", fc);
    ComputedTable t;
    t.flexion_deg = r.list(c, "flexion_deg", fc);
    t.mtu_length_m = r.list(c, "mtu_length_m", fc);
    t.moment_arm_m = r.list(c, "moment_arm_m", fc);
    if (t.mtu_length_m.size() != t.flexion_deg.size() || t.moment_arm_m.size() != t.flexion_deg.size())
      r.fail(c, fc, "flexion_deg, mtu_length_m and moment_arm_m differ in length");
    d.muscles.push_back(std::move(s));
    d.computed.push_back(std::move(t));
  }
  return d;
}

std::string default_muscle_data_path() {
  const std::string name = "elbow-nine-muscles.yaml";
  if (const char* env = std::getenv("ARMFIT_DATA_DIR"); env && *env) return (std::filesystem::path(env) / name).string();
  const std::filesystem::path source = std::filesystem::path(ARMFIT_SOURCE_DATA_DIR) / name;
  std::error_code ec;
  if (!std::string(ARMFIT_SOURCE_DATA_DIR).empty() && std::filesystem::exists(source, ec)) return source.string();
  return (std::filesystem::path(ARMFIT_INSTALL_DATA_DIR) / name).string();
}

}  // namespace armfit::nine_muscle
