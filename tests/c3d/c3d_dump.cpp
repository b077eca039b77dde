// c3d_dump FILE: what recordings/c3d.hpp read_c3d reads from FILE, as one JSON object on
// standard output (for tests/c3d/test_c3d_ezc3d.py, which compares it with another reader).
// Positions in metres, gaps null, analog samples scaled. Also "c3d_dump --rewrite IN OUT
// PROCESSOR float32|int16": IN's markers written again by format_c3d. Exit 0; 1 with the InputError's
// message on standard error for a file armfit refuses; 2 for a wrong command line.
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>
#include <iostream>

#include <nlohmann/json.hpp>

#include "io/input_error.hpp"
#include "recordings/c3d.hpp"

namespace {

nlohmann::json events_json(const std::vector<armfit::C3dEvent>& events) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& e : events) out.push_back({{"label", e.label}, {"context", e.context}, {"time_s", e.time_s}});
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 6 && std::string(argv[1]) == "--rewrite") {
    // c3d_dump --rewrite IN OUT PROCESSOR float32|int16: IN's markers written by format_c3d.
    try {
      const armfit::C3dFile c = armfit::read_c3d(argv[2]);
      armfit::C3dWriteOptions o;
      o.processor = argv[4];
      o.storage = std::string(argv[5]) == "int16" ? armfit::C3dWriteOptions::Storage::int16
                                                  : armfit::C3dWriteOptions::Storage::float32;
      o.units = c.units;
      std::ofstream out(argv[3], std::ios::binary);
      out << armfit::format_c3d(c.points, o);
      return out.good() ? 0 : 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 1;
    }
  }
  if (argc != 2) {
    std::fprintf(stderr, "usage: c3d_dump FILE.c3d | c3d_dump --rewrite IN OUT PROCESSOR float32|int16\n");
    return 2;
  }
  try {
    const armfit::C3dFile c = armfit::read_c3d(argv[1]);
    nlohmann::json j;
    j["processor"] = c.processor;
    j["float_storage"] = c.float_storage;
    j["point_scale"] = c.point_scale;
    j["first_frame"] = c.first_frame;
    j["frames"] = c.points.frames();
    j["rate_hz"] = c.points.rate_hz;
    j["units"] = c.units;
    j["subject_prefix"] = c.points.subject_prefix;
    j["names"] = c.points.names;
    j["descriptions"] = c.descriptions;
    nlohmann::json points = nlohmann::json::array();
    for (const auto& marker : c.points.xyz) {
      nlohmann::json col = nlohmann::json::array();
      for (const auto& p : marker) {
        if (std::isnan(p[0])) col.push_back(nullptr);
        else col.push_back({p[0], p[1], p[2]});
      }
      points.push_back(std::move(col));
    }
    j["points_m"] = std::move(points);
    j["residual_m"] = c.residual_m;  // NaN (gaps) as null
    j["analog"] = {{"rate_hz", c.analog.rate_hz},
                   {"names", c.analog.names},
                   {"units", c.analog.units},
                   {"samples", c.analog.samples}};
    j["events"] = events_json(c.events);
    j["header_events"] = events_json(c.header_events);
    std::cout << j.dump() << "\n";
    return 0;
  } catch (const armfit::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
