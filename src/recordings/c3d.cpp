// C3D files in and out (recordings/c3d.hpp). The reader checks every offset and count
// against the size of the bytes before it touches or allocates anything, so a damaged or
// hostile file gives an InputError, never a read out of bounds or a huge allocation.
#include "recordings/c3d.hpp"

#include "io/text_file.hpp"
#include "recordings/vicon_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include <fmt/format.h>

namespace armfit {

namespace {

using csv_detail::quote;

constexpr std::size_t block_bytes = 512;
constexpr double max_coordinate_m = 100;  // as the Vicon reader: beyond this a unit or data error
constexpr int processor_byte_intel = 84, processor_byte_dec = 85, processor_byte_mips = 86;
constexpr int max_header_events = 18;
constexpr const char* axis_name[3] = {"X", "Y", "Z"};

enum class Proc { intel, dec, mips };

const char* proc_name(Proc p) { return p == Proc::intel ? "Intel" : p == Proc::dec ? "DEC" : "MIPS"; }

std::uint16_t le16(const unsigned char* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::uint16_t be16(const unsigned char* p) { return static_cast<std::uint16_t>((p[0] << 8) | p[1]); }
std::uint32_t le32(const unsigned char* p) { return std::uint32_t{le16(p)} | (std::uint32_t{le16(p + 2)} << 16); }
std::uint32_t be32(const unsigned char* p) { return (std::uint32_t{be16(p)} << 16) | std::uint32_t{be16(p + 2)}; }

float float_from_bits(std::uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

std::uint32_t bits_of(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

/// A VAX F-float given as its 32 bits in sign | 8-bit exponent | 23-bit fraction order:
/// value = 0.1f (binary, hidden bit) x 2^(exponent - 128), i.e. (1 + f/2^23) x 2^(e - 129).
/// Exponent 0 is zero with sign 0 and the "reserved operand" (returned as NaN) with sign 1.
double vax_value(std::uint32_t u) {
  const unsigned e = (u >> 23) & 0xffu;
  const bool negative = (u >> 31) != 0;
  if (e == 0) return negative ? std::numeric_limits<double>::quiet_NaN() : 0.0;
  // Exponents 3 to 255 are IEEE single exponents 1 to 253 (the same fraction, 2 less in the
  // exponent: a factor 1/4); 1 and 2 fall below IEEE's normal range, computed directly.
  if (e > 2) return static_cast<double>(float_from_bits(u - (2u << 23)));
  const double magnitude = std::ldexp(1.0 + static_cast<double>(u & 0x7fffffu) / 8388608.0, static_cast<int>(e) - 129);
  return negative ? -magnitude : magnitude;
}

/// The VAX F-float bits (sign | exponent | fraction) of float `f`: false when |f| is beyond
/// the VAX range (about 1.7e38) or not finite. Values below the VAX range become 0.
bool vax_bits(float f, std::uint32_t& u) {
  if (!std::isfinite(f)) return false;
  if (f == 0) {
    u = 0;
    return true;
  }
  int x = 0;
  const double frac = std::frexp(static_cast<double>(std::fabs(f)), &x);  // [0.5, 1)
  const int e = x + 128;
  if (e > 255) return false;
  if (e < 1) {
    u = 0;
    return true;
  }
  // frac has at most 24 significant bits (it came from a float), so this is exact.
  const auto fraction = static_cast<std::uint32_t>(std::ldexp(frac * 2 - 1, 23));
  u = (f < 0 ? 0x80000000u : 0u) | (static_cast<std::uint32_t>(e) << 23) | fraction;
  return true;
}

template <Proc P>
std::uint16_t get_u16(const unsigned char* p) {
  if constexpr (P == Proc::mips) return be16(p);
  else return le16(p);
}

template <Proc P>
double get_f32(const unsigned char* p) {
  if constexpr (P == Proc::intel) {
    return static_cast<double>(float_from_bits(le32(p)));
  } else if constexpr (P == Proc::mips) {
    return static_cast<double>(float_from_bits(be32(p)));
  } else {
    // DEC: two little-endian 16-bit words, the one with sign and exponent first.
    return vax_value((std::uint32_t{le16(p)} << 16) | le16(p + 2));
  }
}

std::uint16_t get_u16(Proc proc, const unsigned char* p) { return proc == Proc::mips ? be16(p) : le16(p); }
std::int16_t get_i16(Proc proc, const unsigned char* p) { return static_cast<std::int16_t>(get_u16(proc, p)); }
double get_f32(Proc proc, const unsigned char* p) {
  switch (proc) {
    case Proc::intel: return get_f32<Proc::intel>(p);
    case Proc::dec: return get_f32<Proc::dec>(p);
    case Proc::mips: break;
  }
  return get_f32<Proc::mips>(p);
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return out;
}

/// `s` without leading and trailing spaces, NULs and tabs (C3D pads strings with spaces; some
/// writers with NULs).
std::string_view trim_padding(std::string_view s) {
  std::size_t b = 0, e = s.size();
  const auto pad = [](char c) { return c == ' ' || c == '\0' || c == '\t'; };
  while (b < e && pad(s[b])) ++b;
  while (e > b && pad(s[e - 1])) --e;
  return s.substr(b, e - b);
}

/// One parameter record of the parameter section.
struct Param {
  std::string name;    ///< "POINT:SCALE" once its group is known
  int group_id = 0;
  int type = 0;                    ///< -1 char, 1 byte, 2 int16, 4 float
  std::vector<std::size_t> dims;   ///< as written
  std::size_t data = 0;            ///< byte offset of the data
  std::size_t count = 0;           ///< elements (product of dims; 1 for a scalar)
  std::size_t at = 0;              ///< byte offset of the record
};

class Reader {
 public:
  Reader(std::string_view bytes, const std::string& file)
      : b_(reinterpret_cast<const unsigned char*>(bytes.data())), n_(bytes.size()), file_(file) {}

  C3dFile parse() {
    C3dFile out;
    header();
    parameters();
    out.processor = proc_name(proc_);
    out.max_interpolation_gap = max_gap_;
    points_layout(out);
    frames(out);
    analog_layout(out);
    data(out);
    events(out);
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& field, const std::string& reason) const {
    throw InputError(file_, 0, field, reason);
  }

  // ---- header -------------------------------------------------------------------------

  void header() {
    if (n_ < block_bytes) {
      fail("header", fmt::format("truncated: the file has {} bytes; a C3D file starts with a {}-byte header", n_,
                                 block_bytes));
    }
    if (b_[1] != 0x50) {
      fail("header", fmt::format("not a C3D file: byte 1 is 0x{:02x}, expected 0x50 (the C3D key)", b_[1]));
    }
    param_block_ = b_[0];
    if (param_block_ < 2) {
      fail("header", fmt::format("the parameter block number (byte 0) is {}; the parameters start at block 2 or later "
                                 "(block 1 is the header)", param_block_));
    }
    param_at_ = (param_block_ - 1) * block_bytes;
    if (param_at_ + 4 > n_) {
      fail("header", fmt::format("the parameter section (block {}) starts at byte {}, past the end of the file ({} "
                                 "bytes)", param_block_, param_at_, n_));
    }
    const int pbyte = b_[param_at_ + 3];
    switch (pbyte) {
      case processor_byte_intel: proc_ = Proc::intel; break;
      case processor_byte_dec: proc_ = Proc::dec; break;
      case processor_byte_mips: proc_ = Proc::mips; break;
      default:
        fail("parameter section",
             fmt::format("unknown processor type {} at byte {} (expected 84 Intel, 85 DEC or 86 MIPS)", pbyte,
                         param_at_ + 3));
    }
    points_h_ = word(2);
    analog_per_frame_ = word(3);
    first_h_ = word(4);
    last_h_ = word(5);
    max_gap_ = word(6);
    scale_h_ = get_f32(proc_, b_ + 12);
    data_start_h_ = word(9);
    analog_spf_ = word(10);
    rate_h_ = get_f32(proc_, b_ + 20);
  }

  /// Header word k (1-based, as the C3D User Guide counts them).
  unsigned word(std::size_t k) const { return get_u16(proc_, b_ + 2 * (k - 1)); }

  // ---- parameter section --------------------------------------------------------------

  void parameters() {
    // The section ends at its terminator (a name length 0 or an offset 0), or where the data
    // begins (header word 9, when it points after the parameters), or at the end of the file.
    std::size_t limit = n_;
    if (data_start_h_ > param_block_) limit = std::min(n_, (data_start_h_ - 1) * block_bytes);
    std::map<int, std::pair<std::string, std::size_t>> groups;  // id -> name, byte
    std::vector<Param> records;
    std::size_t pos = param_at_ + 4;
    while (pos + 2 <= limit) {
      const int name_len = static_cast<signed char>(b_[pos]);
      if (name_len == 0) break;
      const int id = static_cast<signed char>(b_[pos + 1]);
      const std::size_t len = static_cast<std::size_t>(std::abs(name_len));  // negative: locked
      const std::size_t off_at = pos + 2 + len;
      if (off_at + 2 > limit) truncated_item(pos, limit);
      const std::string name = upper(std::string_view(reinterpret_cast<const char*>(b_ + pos + 2), len));
      if (id == 0) {
        fail("parameter section", fmt::format("the item {} at byte {} has group id 0 (groups have negative ids, "
                                              "parameters their group's positive id)", quote(name), pos));
      }
      const int offset = get_i16(proc_, b_ + off_at);
      if (offset < 0) {
        fail("parameter section", fmt::format("the item {} at byte {}: the offset to the next item is {}, backwards",
                                              quote(name), pos, offset));
      }
      const std::size_t next = off_at + static_cast<std::size_t>(offset);
      if (offset != 0 && next > n_) {
        fail("parameter section", fmt::format("the item {} at byte {}: the offset to the next item ({}) points to byte "
                                              "{}, past the end of the file ({} bytes)", quote(name), pos, offset,
                                              next, n_));
      }
      if (id < 0) {
        if (const auto it = groups.find(-id); it != groups.end()) {
          fail("parameter section", fmt::format("group id {} defined twice: {} at byte {} and {} at byte {}", -id,
                                                quote(it->second.first), it->second.second, quote(name), pos));
        }
        groups[-id] = {name, pos};
        if (offset != 0 && next < off_at + 3) {
          fail("parameter section", fmt::format("group {} at byte {}: the offset to the next item ({}) points inside "
                                                "the group's own record", quote(name), pos, offset));
        }
      } else {
        Param p;
        p.name = name;
        p.group_id = id;
        p.at = pos;
        std::size_t q = off_at + 2;
        if (q + 2 > limit) truncated_item(pos, limit);
        p.type = static_cast<signed char>(b_[q]);
        const std::size_t ndims = b_[q + 1];
        q += 2;
        if (p.type != -1 && p.type != 1 && p.type != 2 && p.type != 4) {
          fail("parameter section", fmt::format("parameter {} at byte {}: data type {} (expected -1 char, 1 byte, 2 "
                                                "int16 or 4 float)", quote(name), pos, p.type));
        }
        if (q + ndims > limit) truncated_item(pos, limit);
        std::size_t count = 1;
        for (std::size_t d = 0; d < ndims; ++d) {
          const std::size_t dim = b_[q + d];
          p.dims.push_back(dim);
          count *= dim;
          // Bounded by the file before it can overflow (dims are at most 255 each).
          if (count > n_) fail("parameter section", fmt::format("parameter {} at byte {}: dimensions give more than "
                                                                 "{} elements, more than the file holds",
                                                                 quote(name), pos, n_));
        }
        q += ndims;
        p.count = count;
        p.data = q;
        const std::size_t data_bytes = count * static_cast<std::size_t>(std::abs(p.type));
        if (q + data_bytes > limit) {
          fail("parameter section", fmt::format("parameter {} at byte {}: {} bytes of data from byte {} run past the "
                                                "end of the {} ({} bytes)", quote(name), pos, data_bytes, q,
                                                limit == n_ ? "file" : "parameter section", limit));
        }
        if (offset != 0 && next < q + data_bytes) {
          fail("parameter section", fmt::format("parameter {} at byte {}: the offset to the next item ({}) points "
                                                "inside the parameter's data (bytes {} to {})", quote(name), pos,
                                                offset, q, q + data_bytes));
        }
        records.push_back(std::move(p));
      }
      if (offset == 0) break;
      pos = next;
    }
    if (pos + 2 > limit && pos < limit) truncated_item(pos, limit);
    for (Param& p : records) {
      const auto g = groups.find(p.group_id);
      if (g == groups.end()) continue;  // a parameter of no group: nothing can look it up
      p.name = g->second.first + ":" + p.name;
      const auto [it, added] = params_.emplace(p.name, p);
      if (!added) {
        fail("parameter section", fmt::format("parameter {} given twice (bytes {} and {})", p.name, it->second.at, p.at));
      }
    }
  }

  [[noreturn]] void truncated_item(std::size_t pos, std::size_t limit) const {
    fail("parameter section", fmt::format("truncated: the item at byte {} runs past the end of the {} ({} bytes)", pos,
                                          limit == n_ ? "file" : "parameter section", limit));
  }

  const Param* find(const char* name) const {
    const auto it = params_.find(name);
    return it == params_.end() ? nullptr : &it->second;
  }

  std::string field(const Param& p) const { return "parameter " + p.name; }

  double number(const Param& p, std::size_t i) const {
    const unsigned char* at = b_ + p.data;
    switch (p.type) {
      case 1: return at[i];
      case 2: return get_i16(proc_, at + 2 * i);
      case 4: return get_f32(proc_, at + 4 * i);
      default: break;
    }
    fail(field(p), "expected numbers, found characters");
  }

  /// The first value of `p`, which must be a finite number.
  double scalar(const Param& p) const {
    if (p.count == 0) fail(field(p), "no value (dimensions with a 0)");
    const double v = number(p, 0);
    if (!std::isfinite(v)) fail(field(p), fmt::format("{} is not a finite number", v));
    return v;
  }

  /// Element i of `p` as a count: an int16 is read as unsigned (C3D counts go to 65535), a
  /// float must hold a whole number >= 0.
  long count_at(const Param& p, std::size_t i) const {
    if (i >= p.count) fail(field(p), fmt::format("{} values, expected at least {}", p.count, i + 1));
    if (p.type == 2) return get_u16(proc_, b_ + p.data + 2 * i);
    const double v = number(p, i);
    if (!(v >= 0 && v <= 4294967295.0) || v != std::floor(v)) {
      fail(field(p), fmt::format("{} is not a whole number from 0 to 4294967295", v));
    }
    return static_cast<long>(v);
  }

  /// A character parameter as strings: dims (L) one string of L characters, (L, N, ...) N x
  /// ... strings of L characters; trimmed.
  std::vector<std::string> strings(const Param& p) const {
    if (p.type != -1) fail(field(p), fmt::format("expected characters, found data type {}", p.type));
    std::vector<std::string> out;
    const char* at = reinterpret_cast<const char*>(b_ + p.data);
    if (p.dims.empty()) {
      out.emplace_back(trim_padding(std::string_view(at, 1)));
      return out;
    }
    const std::size_t len = p.dims[0];
    const std::size_t k = len == 0 ? 0 : p.count / len;  // zero-length strings: none
    out.reserve(k);
    for (std::size_t i = 0; i < k; ++i) out.emplace_back(trim_padding(std::string_view(at + i * len, len)));
    return out;
  }

  /// BASE, BASE2, BASE3, ... of a group as one list (labels past 255 entries continue so).
  std::vector<std::string> string_list(const std::string& base) const {
    std::vector<std::string> out;
    const Param* p = find(base.c_str());
    for (int i = 2; p != nullptr; ++i) {
      std::vector<std::string> part = strings(*p);
      out.insert(out.end(), std::make_move_iterator(part.begin()), std::make_move_iterator(part.end()));
      p = find((base + std::to_string(i)).c_str());
    }
    return out;
  }

  /// Numbers of BASE, BASE2, ... as one list; `what` names the first for messages.
  std::vector<double> number_list(const std::string& base, bool as_unsigned) const {
    std::vector<double> out;
    const Param* p = find(base.c_str());
    for (int i = 2; p != nullptr; ++i) {
      for (std::size_t k = 0; k < p->count; ++k) {
        const double v = as_unsigned && p->type == 2 ? get_u16(proc_, b_ + p->data + 2 * k) : number(*p, k);
        if (!std::isfinite(v)) fail(field(*p), fmt::format("value {} is {}, not a finite number", k + 1, v));
        out.push_back(v);
      }
      p = find((base + std::to_string(i)).c_str());
    }
    return out;
  }

  // ---- points ---------------------------------------------------------------------------

  void points_layout(C3dFile& out) {
    n_points_ = points_h_;
    if (const Param* used = find("POINT:USED")) {
      const long u = count_at(*used, 0);
      if (u != static_cast<long>(points_h_)) {
        fail(field(*used), fmt::format("{} points, but header word 2 says {}", u, points_h_));
      }
    }
    if (n_points_ == 0) fail("header", "no points (word 2 is 0): a C3D file without marker trajectories");

    // Scale: the parameter when there is one (writers keep both; the parameter is the one
    // the User Guide calls authoritative).
    double scale = scale_h_;
    std::string scale_field = "header";
    if (const Param* p = find("POINT:SCALE")) {
      scale = scalar(*p);
      scale_field = field(*p);
    }
    if (!std::isfinite(scale) || scale == 0) {
      fail(scale_field, fmt::format("point scale {} (expected a finite number: < 0 floating-point data, > 0 the size "
                                    "of one integer count)", scale));
    }
    out.point_scale = scale;
    out.float_storage = scale < 0;

    double rate = rate_h_;
    std::string rate_field = "header";
    if (const Param* p = find("POINT:RATE")) {
      rate = number(*p, 0);
      rate_field = field(*p);
      if (p->count == 0) fail(rate_field, "no value");
    }
    if (!(rate >= csv_detail::min_rate_hz && rate <= csv_detail::max_rate_hz)) {
      fail(rate_field, fmt::format("frame rate {} Hz is outside {} to {} Hz", rate, csv_detail::min_rate_hz,
                                   csv_detail::max_rate_hz));
    }
    out.points.rate_hz = rate;

    // Units.
    const Param* up = find("POINT:UNITS");
    if (up == nullptr) fail("parameter POINT:UNITS", "missing (expected mm, cm or m)");
    const std::vector<std::string> units = strings(*up);
    if (units.empty() || units[0].empty()) fail(field(*up), "empty (expected mm, cm or m)");
    for (const std::string& u : units) {
      if (u != units[0]) fail(field(*up), fmt::format("mixed units {} and {}", quote(units[0]), quote(u)));
    }
    out.units = units[0];
    if (out.units == "mm") {
      divisor_ = 1000;
    } else if (out.units == "cm") {
      divisor_ = 100;
    } else if (out.units == "m") {
      divisor_ = 1;
    } else {
      fail(field(*up), fmt::format("unsupported unit {} (expected mm, cm or m)", quote(out.units)));
    }

    // Labels and descriptions.
    if (find("POINT:LABELS") == nullptr) fail("parameter POINT:LABELS", "missing: the points have no names");
    const std::vector<std::string> labels = string_list("POINT:LABELS");
    if (labels.size() < n_points_) {
      fail("parameter POINT:LABELS", fmt::format("{} labels for {} points", labels.size(), n_points_));
    }
    MarkerData& m = out.points;
    m.names.reserve(n_points_);
    std::unordered_map<std::string_view, std::size_t> seen;
    seen.reserve(n_points_);
    for (std::size_t k = 0; k < n_points_; ++k) {
      const std::string& label = labels[k];
      const std::size_t colon = label.rfind(':');
      const std::string_view whole(label);
      const std::string_view prefix = colon == std::string::npos ? std::string_view() : trim_padding(whole.substr(0, colon));
      const std::string_view name = colon == std::string::npos ? whole : trim_padding(whole.substr(colon + 1));
      if (name.empty()) {
        fail("parameter POINT:LABELS", fmt::format("label {} ({}) has no marker name", k + 1, quote(label)));
      }
      if (k == 0) m.subject_prefix = std::string(prefix);
      m.names.emplace_back(name);
    }
    for (std::size_t k = 0; k < n_points_; ++k) {
      const auto [it, added] = seen.emplace(m.names[k], k);
      if (!added) {
        fail("parameter POINT:LABELS", fmt::format("duplicated marker name {} (labels {} and {})", quote(m.names[k]),
                                                   it->second + 1, k + 1));
      }
    }
    out.descriptions = string_list("POINT:DESCRIPTIONS");
    out.descriptions.resize(n_points_);
  }

  // ---- frames -----------------------------------------------------------------------------

  void frames(C3dFile& out) {
    long first = static_cast<long>(first_h_), last = static_cast<long>(last_h_);
    long count = last >= first ? last - first + 1 : 0;
    const Param* ts = find("TRIAL:ACTUAL_START_FIELD");
    const Param* te = find("TRIAL:ACTUAL_END_FIELD");
    bool from_trial = false;
    if (ts != nullptr && te != nullptr) {
      // Two 16-bit words each, low word first: frame numbers past 65535.
      const long start = count_at(*ts, 0) + 65536 * (ts->count > 1 ? count_at(*ts, 1) : 0);
      const long end = count_at(*te, 0) + 65536 * (te->count > 1 ? count_at(*te, 1) : 0);
      if (end >= start && end - start + 1 >= count) {
        first = start;
        last = end;
        count = end - start + 1;
        from_trial = true;
      }
    }
    if (count <= 0) {
      fail("header", fmt::format("no frames: first frame {} (word 4), last frame {} (word 5)", first_h_, last_h_));
    }
    if (const Param* pf = find("POINT:FRAMES")) {
      // An int16 POINT:FRAMES is read as unsigned; past 65535 frames writers store 65535 (or
      // -1), or a float. With the header's last frame capped at 65535 and no TRIAL fields,
      // a larger POINT:FRAMES gives the count.
      const long f = count_at(*pf, 0);
      if (f > count && !from_trial && last_h_ == 0xFFFF) {
        count = f;
        last = first + f - 1;
      } else if (f != count && !(count > 0xFFFF && f == 0xFFFF)) {
        fail(field(*pf), fmt::format("{} frames, but the {} gives {} (frames {} to {})", f,
                                     from_trial ? "TRIAL group" : "header (words 4-5)", count, first, last));
      }
    }
    first_ = first;
    n_frames_ = static_cast<std::size_t>(count);
    out.first_frame = first;
    (void)last;
  }

  // ---- analog layout ------------------------------------------------------------------------

  void analog_layout(C3dFile& out) {
    if (analog_per_frame_ > 0) {
      if (analog_spf_ == 0 || analog_per_frame_ % analog_spf_ != 0) {
        fail("header", fmt::format("{} analog measurements per frame (word 3) is not a multiple of {} analog samples "
                                   "per frame (word 10)", analog_per_frame_, analog_spf_));
      }
      channels_ = analog_per_frame_ / analog_spf_;
    }
    if (const Param* used = find("ANALOG:USED")) {
      const long u = count_at(*used, 0);
      if (u != static_cast<long>(channels_)) {
        fail(field(*used), fmt::format("{} analog channels, but the header gives {} ({} measurements per frame, word 3, "
                                       "/ {} samples per frame, word 10)", u, channels_, analog_per_frame_, analog_spf_));
      }
    }
    if (channels_ == 0) return;
    C3dAnalog& a = out.analog;
    a.rate_hz = out.points.rate_hz * analog_spf_;
    if (const Param* r = find("ANALOG:RATE")) {
      a.rate_hz = scalar(*r);
      if (!(a.rate_hz > 0)) fail(field(*r), fmt::format("analog rate {} Hz is not positive", a.rate_hz));
    }
    const std::vector<double> scales = number_list("ANALOG:SCALE", false);
    if (scales.size() < channels_) {
      fail("parameter ANALOG:SCALE", fmt::format("{} scales for {} analog channels", scales.size(), channels_));
    }
    const Param* fmt_param = find("ANALOG:FORMAT");
    analog_unsigned_ = fmt_param != nullptr && !strings(*fmt_param).empty() && upper(strings(*fmt_param)[0]) == "UNSIGNED";
    const std::vector<double> offsets = number_list("ANALOG:OFFSET", analog_unsigned_);
    if (offsets.size() < channels_) {
      fail("parameter ANALOG:OFFSET", fmt::format("{} offsets for {} analog channels", offsets.size(), channels_));
    }
    const Param* gen = find("ANALOG:GEN_SCALE");
    if (gen == nullptr) fail("parameter ANALOG:GEN_SCALE", fmt::format("missing ({} analog channels)", channels_));
    const double gen_scale = scalar(*gen);
    analog_scale_.resize(channels_);
    analog_offset_.assign(offsets.begin(), offsets.begin() + static_cast<std::ptrdiff_t>(channels_));
    for (std::size_t c = 0; c < channels_; ++c) analog_scale_[c] = scales[c] * gen_scale;
    a.names = string_list("ANALOG:LABELS");
    a.descriptions = string_list("ANALOG:DESCRIPTIONS");
    a.units = string_list("ANALOG:UNITS");
    a.names.resize(channels_);
    a.descriptions.resize(channels_);
    a.units.resize(channels_);
  }

  // ---- data -----------------------------------------------------------------------------------

  void data(C3dFile& out) {
    std::size_t data_start = data_start_h_;
    std::string ds_field = "header";
    if (const Param* p = find("POINT:DATA_START")) {
      data_start = static_cast<std::size_t>(count_at(*p, 0));
      ds_field = field(*p);
    }
    if (data_start <= param_block_) {
      fail(ds_field, fmt::format("the data start block {} is not after the parameter block {}", data_start,
                                 param_block_));
    }
    const std::size_t data_at = (data_start - 1) * block_bytes;
    if (data_at > n_) {
      fail(ds_field, fmt::format("the data start block {} begins at byte {}, past the end of the file ({} bytes)",
                                 data_start, data_at, n_));
    }
    const std::size_t word_bytes = out.float_storage ? 4 : 2;
    const std::size_t frame_bytes = word_bytes * (4 * n_points_ + analog_per_frame_);
    const std::size_t room = n_ - data_at;
    if (room / frame_bytes < n_frames_) {
      const std::size_t whole = room / frame_bytes;
      fail(fmt::format("data frame {}", first_ + static_cast<long>(whole)),
           fmt::format("truncated: {} frames of {} bytes from byte {} need {} bytes; the file has {} (the file ends in "
                       "frame {} of {})", n_frames_, frame_bytes, data_at, n_frames_ * frame_bytes, room, whole + 1,
                       n_frames_));
    }
    MarkerData& m = out.points;
    m.file = file_;
    m.frame.resize(n_frames_);
    for (std::size_t i = 0; i < n_frames_; ++i) m.frame[i] = first_ + static_cast<long>(i);
    m.line.assign(n_frames_, 0);
    // Reserved, then filled by push_back: the memory is written once (no zero fill first).
    m.xyz.resize(n_points_);
    out.residual_m.resize(n_points_);
    for (std::size_t k = 0; k < n_points_; ++k) {
      m.xyz[k].reserve(n_frames_);
      out.residual_m[k].reserve(n_frames_);
    }
    out.analog.samples.resize(channels_);
    for (auto& s : out.analog.samples) s.reserve(n_frames_ * analog_spf_);
    const double point_scale = std::fabs(out.point_scale);
    switch (proc_) {
      case Proc::intel: read_frames<Proc::intel>(out, data_at, frame_bytes, point_scale); break;
      case Proc::dec: read_frames<Proc::dec>(out, data_at, frame_bytes, point_scale); break;
      case Proc::mips: read_frames<Proc::mips>(out, data_at, frame_bytes, point_scale); break;
    }
  }

  template <Proc P>
  void read_frames(C3dFile& out, std::size_t data_at, std::size_t frame_bytes, double abs_scale) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // Divisions, not multiplications by 1 / divisor: each coordinate is then the correctly
    // rounded metre value of what the file holds (value / 1000 for mm).
    const double divisor = divisor_;
    const double scale = out.point_scale;
    const bool is_float = out.float_storage;
    const std::size_t spf = analog_spf_;
    for (std::size_t i = 0; i < n_frames_; ++i) {
      const unsigned char* f = b_ + data_at + i * frame_bytes;
      for (std::size_t k = 0; k < n_points_; ++k) {
        Point3 p{nan, nan, nan};
        double residual = nan;
        if (is_float) {
          const unsigned char* q = f + 16 * k;
          const double w = get_f32<P>(q + 12);
          if (w >= 0) {  // negative (or the DEC reserved operand): not seen
            for (std::size_t d = 0; d < 3; ++d) p[d] = get_f32<P>(q + 4 * d) / divisor;
            residual = static_cast<double>(static_cast<long>(std::min(w, 32767.0)) & 0xff) * abs_scale / divisor;
            // ezc3d's Python writer puts a NaN point down as NaN coordinates with residual 0.
            if (std::isnan(p[0]) && std::isnan(p[1]) && std::isnan(p[2])) residual = nan;
          }
        } else {
          const unsigned char* q = f + 8 * k;
          const auto w = static_cast<std::int16_t>(get_u16<P>(q + 6));
          if (w >= 0) {
            for (std::size_t d = 0; d < 3; ++d) {
              p[d] = static_cast<double>(static_cast<std::int16_t>(get_u16<P>(q + 2 * d))) * scale / divisor;
            }
            residual = static_cast<double>(w & 0xff) * abs_scale / divisor;
          }
        }
        if (!std::isnan(residual) && !(std::fabs(p[0]) <= max_coordinate_m && std::fabs(p[1]) <= max_coordinate_m &&
                                       std::fabs(p[2]) <= max_coordinate_m)) {
          bad_point(out.points.names[k], p, i, data_at + i * frame_bytes + (is_float ? 16 : 8) * k);
        }
        out.points.xyz[k].push_back(p);
        out.residual_m[k].push_back(residual);
      }
      if (channels_ == 0) continue;
      const unsigned char* a = f + (is_float ? 16 : 8) * n_points_;
      for (std::size_t s = 0; s < spf; ++s) {
        for (std::size_t c = 0; c < channels_; ++c) {
          double raw;
          if (is_float) {
            raw = get_f32<P>(a);
            a += 4;
          } else {
            const std::uint16_t u = get_u16<P>(a);
            raw = analog_unsigned_ ? static_cast<double>(u) : static_cast<double>(static_cast<std::int16_t>(u));
            a += 2;
          }
          const double v = (raw - analog_offset_[c]) * analog_scale_[c];
          if (!std::isfinite(v)) {
            fail(fmt::format("data frame {}", first_ + static_cast<long>(i)),
                 fmt::format("analog channel {} ({}), sample {}: {} is not a finite number", c + 1,
                             quote(out.analog.names[c]), s + 1, v));
          }
          out.analog.samples[c].push_back(v);
        }
      }
    }
  }

  [[noreturn]] void bad_point(const std::string& name, const Point3& p, std::size_t i, std::size_t at) const {
    std::size_t d = 0;
    while (d < 2 && std::fabs(p[d]) <= max_coordinate_m) ++d;
    fail(fmt::format("data frame {}", first_ + static_cast<long>(i)),
         fmt::format("marker {} {} (byte {}): {} m is {}", quote(name), axis_name[d], at, p[d],
                     std::isfinite(p[d]) ? fmt::format("beyond {} m from the origin (wrong unit or scale?)",
                                                       max_coordinate_m)
                                         : std::string("not a finite number")));
  }

  // ---- events -----------------------------------------------------------------------------

  void events(C3dFile& out) {
    const unsigned header_count = word(151);
    if (header_count > max_header_events) {
      fail("header", fmt::format("{} events (word 151); the header holds at most {}", header_count, max_header_events));
    }
    for (unsigned e = 0; e < header_count; ++e) {
      C3dEvent ev;
      ev.time_s = get_f32(proc_, b_ + 304 + 4 * e);
      if (!std::isfinite(ev.time_s)) fail("header", fmt::format("event {}: time {} is not a finite number", e + 1, ev.time_s));
      ev.label = std::string(trim_padding(std::string_view(reinterpret_cast<const char*>(b_ + 396 + 4 * e), 4)));
      out.header_events.push_back(std::move(ev));
    }
    const Param* used = find("EVENT:USED");
    if (used == nullptr) return;
    const long count = count_at(*used, 0);
    if (count == 0) return;
    const Param* times = find("EVENT:TIMES");
    if (times == nullptr) fail("parameter EVENT:TIMES", fmt::format("missing ({} events, EVENT:USED)", count));
    if (times->count < 2 * static_cast<std::size_t>(count)) {
      fail(field(*times), fmt::format("{} values for {} events (EVENT:USED; 2 a event: minutes, seconds)", times->count,
                                      count));
    }
    const std::vector<std::string> labels = string_list("EVENT:LABELS");
    const std::vector<std::string> contexts = string_list("EVENT:CONTEXTS");
    for (std::size_t e = 0; e < static_cast<std::size_t>(count); ++e) {
      C3dEvent ev;
      ev.time_s = number(*times, 2 * e) * 60 + number(*times, 2 * e + 1);
      if (!std::isfinite(ev.time_s)) fail(field(*times), fmt::format("event {}: time is not a finite number", e + 1));
      if (e < labels.size()) ev.label = labels[e];
      if (e < contexts.size()) ev.context = contexts[e];
      out.events.push_back(std::move(ev));
    }
  }

  const unsigned char* b_;
  std::size_t n_;
  const std::string& file_;
  Proc proc_ = Proc::intel;
  std::size_t param_block_ = 0, param_at_ = 0;
  unsigned points_h_ = 0, analog_per_frame_ = 0, first_h_ = 0, last_h_ = 0, data_start_h_ = 0, analog_spf_ = 0;
  int max_gap_ = 0;
  double scale_h_ = 0, rate_h_ = 0;
  std::map<std::string, Param> params_;
  std::size_t n_points_ = 0, n_frames_ = 0, channels_ = 0;
  long first_ = 1;
  double divisor_ = 1000;
  bool analog_unsigned_ = false;
  std::vector<double> analog_scale_, analog_offset_;
};

// ---- writing --------------------------------------------------------------------------------

/// Appends numbers in a processor's byte order.
class Out {
 public:
  explicit Out(Proc proc) : proc_(proc) {}
  std::string bytes;

  void u8(unsigned v) { bytes.push_back(static_cast<char>(v & 0xffu)); }
  void u16(unsigned v) {
    if (proc_ == Proc::mips) {
      u8(v >> 8);
      u8(v);
    } else {
      u8(v);
      u8(v >> 8);
    }
  }
  void i16(int v) { u16(static_cast<unsigned>(v) & 0xffffu); }
  void f32(double v) {
    const auto f = static_cast<float>(v);
    if (proc_ == Proc::dec) {
      std::uint32_t u = 0;
      if (!vax_bits(f, u)) throw std::invalid_argument(fmt::format("format_c3d: {} cannot be a DEC float", v));
      u16(u >> 16);  // the word with sign and exponent first, each little-endian
      u16(u & 0xffffu);
      return;
    }
    const std::uint32_t u = bits_of(f);
    if (proc_ == Proc::mips) {
      u16(u >> 16);
      u16(u & 0xffffu);
    } else {
      u16(u & 0xffffu);
      u16(u >> 16);
    }
  }
  void put_u16_at(std::size_t at, unsigned v) {
    Out o(proc_);
    o.u16(v);
    bytes[at] = o.bytes[0];
    bytes[at + 1] = o.bytes[1];
  }
  void pad_to_block() { bytes.resize((bytes.size() + block_bytes - 1) / block_bytes * block_bytes, '\0'); }

 private:
  Proc proc_;
};

/// The parameter section being written: items linked by their offsets.
class ParamWriter {
 public:
  explicit ParamWriter(Proc proc) : o(proc) {}
  Out o;

  void group(int id, const std::string& name) {
    begin(-id, name);
    o.u8(0);  // no description
  }
  /// Starts a parameter; the caller appends `count` elements of `type`, then calls end_param.
  void param(int id, const std::string& name, int type, const std::vector<std::size_t>& dims) {
    begin(id, name);
    o.u8(static_cast<unsigned>(type) & 0xffu);
    o.u8(static_cast<unsigned>(dims.size()));
    for (const std::size_t d : dims) o.u8(static_cast<unsigned>(d));
  }
  void end_param() { o.u8(0); }  // no description

 private:
  void begin(int id, const std::string& name) {
    if (link_at_ != 0) link(o.bytes.size());
    o.u8(static_cast<unsigned>(name.size()));
    o.u8(static_cast<unsigned>(id) & 0xffu);
    o.bytes += name;
    link_at_ = o.bytes.size();
    o.u16(0);  // offset to the next item; stays 0 for the last one
  }
  void link(std::size_t next) {
    const std::size_t offset = next - link_at_;
    if (offset > 32767) throw std::invalid_argument("format_c3d: a parameter of more than 32 kB");
    o.put_u16_at(link_at_, static_cast<unsigned>(offset));
  }
  std::size_t link_at_ = 0;
};

}  // namespace

bool looks_like_c3d(std::string_view bytes) {
  if (bytes.size() < block_bytes) return false;
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  if (b[1] != 0x50 || b[0] < 2) return false;
  const std::size_t at = (std::size_t{b[0]} - 1) * block_bytes;
  if (at + 4 > bytes.size()) return false;
  return b[at + 3] >= processor_byte_intel && b[at + 3] <= processor_byte_mips;
}

C3dFile parse_c3d(std::string_view bytes, const std::string& file) { return Reader(bytes, file).parse(); }

C3dFile read_c3d(const std::filesystem::path& file) {
  const std::string bytes = armfit::read_text_file(file, max_recording_file_bytes, "a recording");
  if (bytes.empty()) throw InputError(file.string(), 0, "", "file is empty");
  return parse_c3d(bytes, file.string());
}

std::string format_c3d(const MarkerData& m, const C3dWriteOptions& options) {
  const auto invalid = [](const std::string& what) { throw std::invalid_argument("format_c3d: " + what); };
  Proc proc = Proc::intel;
  int proc_byte = processor_byte_intel;
  if (options.processor == "DEC") {
    proc = Proc::dec;
    proc_byte = processor_byte_dec;
  } else if (options.processor == "MIPS") {
    proc = Proc::mips;
    proc_byte = processor_byte_mips;
  } else if (options.processor != "Intel") {
    invalid(fmt::format("unknown processor \"{}\" (expected Intel, DEC or MIPS)", options.processor));
  }
  double unit_per_m = 0;
  if (options.units == "mm") unit_per_m = 1000;
  else if (options.units == "cm") unit_per_m = 100;
  else if (options.units == "m") unit_per_m = 1;
  else invalid(fmt::format("unknown units \"{}\" (expected mm, cm or m)", options.units));
  const bool as_float = options.storage == C3dWriteOptions::Storage::float32;
  const float int_scale = static_cast<float>(options.int_scale);
  if (!(std::isfinite(int_scale) && int_scale > 0)) invalid(fmt::format("int_scale {} is not a positive number", options.int_scale));

  if (const std::string why = unwritable_reason(m, ":", 255); !why.empty()) invalid(why);
  const std::size_t n = m.names.size(), frames = m.frame.size();
  if (n > 0xFFFF) invalid(fmt::format("{} markers (at most 65535)", n));
  if (!(m.rate_hz >= csv_detail::min_rate_hz && m.rate_hz <= csv_detail::max_rate_hz)) {
    invalid(fmt::format("frame rate {} is outside {} to {} Hz", m.rate_hz, csv_detail::min_rate_hz, csv_detail::max_rate_hz));
  }
  const long first = m.frame[0];
  if (first < 1) invalid(fmt::format("first frame {} (C3D frames start at 1)", first));
  for (std::size_t f = 1; f < frames; ++f) {
    if (m.frame[f] != m.frame[f - 1] + 1) {
      invalid(fmt::format("frame {} after frame {} (C3D frames are consecutive)", m.frame[f], m.frame[f - 1]));
    }
  }
  const long last = m.frame.back();
  if (last > 0xFFFFFFFFL) invalid(fmt::format("last frame {} beyond 4294967295", last));

  // Labels, split into LABELS, LABELS2, ... of at most 255 entries and 32 kB each.
  std::vector<std::string> labels(n);
  std::size_t label_len = 1;
  for (std::size_t k = 0; k < n; ++k) {
    labels[k] = m.subject_prefix.empty() ? m.names[k] : m.subject_prefix + ":" + m.names[k];
    label_len = std::max(label_len, labels[k].size());
  }
  if (label_len > 255) invalid(fmt::format("a label of {} bytes (at most 255 with the prefix)", label_len));
  const std::size_t per_param = std::min<std::size_t>(255, 32000 / label_len);

  ParamWriter pw(proc);
  pw.o.u8(1);  // the first parameter block of the section (as most writers put it)
  pw.o.u8(0x50);
  pw.o.u8(0);  // number of parameter blocks, set below
  pw.o.u8(static_cast<unsigned>(proc_byte));
  pw.group(1, "POINT");
  pw.param(1, "USED", 2, {});
  pw.o.u16(static_cast<unsigned>(n));
  pw.end_param();
  pw.param(1, "SCALE", 4, {});
  pw.o.f32(as_float ? -static_cast<double>(int_scale) : static_cast<double>(int_scale));
  pw.end_param();
  pw.param(1, "RATE", 4, {});
  pw.o.f32(m.rate_hz);
  pw.end_param();
  pw.param(1, "DATA_START", 2, {});
  const std::size_t data_start_at = pw.o.bytes.size();
  pw.o.u16(0);
  pw.end_param();
  if (frames <= 0xFFFF) {
    pw.param(1, "FRAMES", 2, {});
    pw.o.u16(static_cast<unsigned>(frames));
  } else {
    pw.param(1, "FRAMES", 4, {});
    pw.o.f32(static_cast<double>(frames));
  }
  pw.end_param();
  pw.param(1, "UNITS", -1, {options.units.size()});
  pw.o.bytes += options.units;
  pw.end_param();
  for (std::size_t start = 0, part = 1; start < n; start += per_param, ++part) {
    const std::size_t count = std::min(per_param, n - start);
    pw.param(1, part == 1 ? "LABELS" : "LABELS" + std::to_string(part), -1, {label_len, count});
    for (std::size_t k = start; k < start + count; ++k) {
      pw.o.bytes += labels[k];
      pw.o.bytes.append(label_len - labels[k].size(), ' ');
    }
    pw.end_param();
  }
  pw.group(2, "ANALOG");
  pw.param(2, "USED", 2, {});
  pw.o.u16(0);
  pw.end_param();
  pw.param(2, "RATE", 4, {});
  pw.o.f32(m.rate_hz);
  pw.end_param();
  pw.param(2, "GEN_SCALE", 4, {});
  pw.o.f32(1.0);
  pw.end_param();
  pw.group(3, "TRIAL");
  pw.param(3, "ACTUAL_START_FIELD", 2, {2});
  pw.o.u16(static_cast<unsigned>(first & 0xFFFF));
  pw.o.u16(static_cast<unsigned>((first >> 16) & 0xFFFF));
  pw.end_param();
  pw.param(3, "ACTUAL_END_FIELD", 2, {2});
  pw.o.u16(static_cast<unsigned>(last & 0xFFFF));
  pw.o.u16(static_cast<unsigned>((last >> 16) & 0xFFFF));
  pw.end_param();
  pw.o.pad_to_block();
  const std::size_t param_blocks = pw.o.bytes.size() / block_bytes;
  if (param_blocks > 255) invalid(fmt::format("{} parameter blocks (at most 255)", param_blocks));
  pw.o.bytes[2] = static_cast<char>(param_blocks);
  const std::size_t data_start = 2 + param_blocks;
  pw.o.put_u16_at(data_start_at, static_cast<unsigned>(data_start));

  Out h(proc);
  h.u8(2);
  h.u8(0x50);
  h.u16(static_cast<unsigned>(n));
  h.u16(0);  // analog measurements per frame
  h.u16(static_cast<unsigned>(std::min<long>(first, 0xFFFF)));
  h.u16(static_cast<unsigned>(std::min<long>(last, 0xFFFF)));
  h.u16(0);  // maximum interpolation gap
  h.f32(as_float ? -static_cast<double>(int_scale) : static_cast<double>(int_scale));
  h.u16(static_cast<unsigned>(data_start));
  h.u16(0);  // analog samples per frame
  h.f32(m.rate_hz);
  h.bytes.resize(2 * 149, '\0');  // words 13-149 reserved / no label-range section
  h.u16(12345);  // word 150: 4-character event labels
  h.u16(0);      // word 151: no header events
  h.bytes.resize(block_bytes, '\0');

  Out d(proc);
  d.bytes = std::move(h.bytes);
  d.bytes += pw.o.bytes;
  d.bytes.reserve(d.bytes.size() + frames * n * (as_float ? 16 : 8) + block_bytes);
  const double scale = static_cast<double>(int_scale);
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t k = 0; k < n; ++k) {
      const Point3& p = m.xyz[k][f];
      const int nans = int(std::isnan(p[0])) + int(std::isnan(p[1])) + int(std::isnan(p[2]));
      if (nans == 3) {
        if (as_float) {
          for (int i = 0; i < 3; ++i) d.f32(0);
          d.f32(-1);
        } else {
          for (int i = 0; i < 3; ++i) d.i16(0);
          d.i16(-1);
        }
        continue;
      }
      for (const double v : p) {  // finite, within 100 m: unwritable_reason
        if (as_float) {
          d.f32(v * unit_per_m);
        } else {
          const double q = std::nearbyint(v * unit_per_m / scale);
          if (!(std::abs(q) <= 32767)) {
            invalid(fmt::format("marker {}, frame {}: {} {} is beyond 32767 counts of {} (int16 storage)", m.names[k],
                                m.frame[f], v * unit_per_m, options.units, scale));
          }
          d.i16(static_cast<int>(q));
        }
      }
      if (as_float) d.f32(0);
      else d.i16(0);
    }
  }
  d.pad_to_block();
  return std::move(d.bytes);
}

}  // namespace armfit
