#include "nine_muscle/nine_params_file.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <set>
#include <system_error>

#include "io/input_error.hpp"
#include "io/yaml_document.hpp"

namespace armfit::nine_muscle {

namespace {

// Shortest round-trip text of a double (fmt's default is shortest-exact).
std::string num(double v) { return fmt::format("{}", v); }

std::string yaml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
      continue;
    }
    out += c;
  }
  return out + "\"";
}

// The line of a node, 0 for a missing one (yaml-cpp's zombie nodes have no mark).
int line_or_0(const YAML::Node& n) { return n.IsDefined() ? line_of(n) : 0; }

double read_number(const std::string& file, const YAML::Node& n, const std::string& key) {
  if (!n.IsDefined()) throw InputError(file, 0, key, "missing (a number)");
  if (!n.IsScalar()) throw InputError(file, line_of(n), key, "expected a number, got " + describe(n));
  const std::string s = n.Scalar();
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
    throw InputError(file, line_of(n), key, "expected a finite number, got " + quote_text(s));
  return v;
}

}  // namespace

std::string format_nine_params_yaml(const NinePassiveParams& p, const GroupParams& g, const MuscleData& data,
                                    const std::vector<bool>& flexor, const std::string& subject,
                                    const std::string& statement, const std::string& note) {
  std::string out =
      "# armfit nine-muscle passive parameters (Wojnicz & Wittbrodt, Part II; chains of default_chain); SI units\n";
  out += "# " + note + "\n";
  out += "model: nine-muscle\n";
  out += "subject: " + yaml_string(subject) + "\n";
  out += "fitted: " + yaml_string(statement) + "\n";
  out += fmt::format(
      "groups: {{log_kappa_flexors: {}, log_kappa_extensors: {}, log_eta: {}, b_arm: {}, K_lig: {}, b_lig: {}}}\n",
      num(g.log_kappa_flexors), num(g.log_kappa_extensors), num(g.log_eta), num(g.b_arm), num(g.K_lig), num(g.b_lig));
  out += fmt::format("b_arm: {}   # joint damping [N m s/rad]\n", num(p.b_arm));
  out += fmt::format("K_lig: {}   # ligament moment at a border [N m]\n", num(p.K_lig));
  out += fmt::format("w_lig: {}   # ligament stiffening width [rad] (fixed)\n", num(p.w_lig));
  out += fmt::format("b_lig: {}   # ligaments' damper at a border [N m s/rad]\n", num(p.b_lig));
  out += "muscles:   # kappa [-]: belly stiffness k_m = kappa F_max / l_opt; eta [s]: damping b_m = eta F_max / l_opt\n";
  for (std::size_t i = 0; i < data.muscles.size(); ++i)
    out += fmt::format("  {}: {{kappa: {}, eta: {}, group: {}}}\n", data.muscles[i].name, num(p.kappa.at(i)),
                       num(p.eta.at(i)), flexor.at(i) ? "flexor" : "extensor");
  return out;
}

NinePassiveParams load_nine_params(const std::filesystem::path& path, const MuscleData& data) {
  const std::string file = path.string();
  const YAML::Node root = read_yaml_map_file(path);
  const YAML::Node model = root["model"];
  if (!model.IsDefined())
    throw InputError(file, 0, "model",
                     "missing: expected `model: nine-muscle` (a nine-muscle parameters file, as fit --model nine-muscle "
                     "writes; a two-muscle parameters file is for --model two-muscle)");
  if (!model.IsScalar() || model.Scalar() != "nine-muscle")
    throw InputError(file, line_of(model), "model",
                     "expected `model: nine-muscle` (a nine-muscle parameters file, as fit --model nine-muscle writes), "
                     "got " + describe(model));
  NinePassiveParams p;
  p.b_arm = read_number(file, root["b_arm"], "b_arm");
  if (!(p.b_arm >= 0)) throw InputError(file, line_or_0(root["b_arm"]), "b_arm", "must be >= 0 [N m s/rad]");
  p.K_lig = read_number(file, root["K_lig"], "K_lig");
  if (!(p.K_lig >= 0)) throw InputError(file, line_or_0(root["K_lig"]), "K_lig", "must be >= 0 [N m]");
  p.w_lig = read_number(file, root["w_lig"], "w_lig");
  if (!(p.w_lig > 0)) throw InputError(file, line_or_0(root["w_lig"]), "w_lig", "must be > 0 [rad]");
  p.b_lig = read_number(file, root["b_lig"], "b_lig");
  if (!(p.b_lig >= 0)) throw InputError(file, line_or_0(root["b_lig"]), "b_lig", "must be >= 0 [N m s/rad]");
  const YAML::Node muscles = root["muscles"];
  if (!muscles.IsDefined() || !muscles.IsMap())
    throw InputError(file, line_or_0(muscles), "muscles", "expected a map of muscles, got " + describe(muscles));
  std::set<std::string> known;
  for (const MuscleSpec& m : data.muscles) known.insert(m.name);
  for (const auto& kv : muscles) {
    const std::string name = kv.first.Scalar();
    if (!known.count(name))
      throw InputError(file, line_of(kv.first), "muscles." + name,
                       "not a muscle of the data file " + data.file);
  }
  for (const MuscleSpec& m : data.muscles) {
    const YAML::Node n = muscles[m.name];
    const std::string key = "muscles." + m.name;
    if (!n.IsDefined() || !n.IsMap()) throw InputError(file, line_of(muscles), key, "missing (every muscle of the data file needs kappa and eta)");
    const double kappa = read_number(file, n["kappa"], key + ".kappa");
    if (!(kappa > 0)) throw InputError(file, line_or_0(n["kappa"]), key + ".kappa", "must be > 0");
    const double eta = read_number(file, n["eta"], key + ".eta");
    if (!(eta >= 0)) throw InputError(file, line_or_0(n["eta"]), key + ".eta", "must be >= 0 [s]");
    p.kappa.push_back(kappa);
    p.eta.push_back(eta);
  }
  return p;
}

}  // namespace armfit::nine_muscle
