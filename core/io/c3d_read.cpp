// C3D reader: the header, the parameters (c3d_params.cpp), then one pass over the 3D data of
// every frame, decoded in the file's processor format; analog samples are stepped over.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <system_error>

#include "core/io/c3d.h"
#include "core/io/c3d_format.h"
#include "core/io/input_error.h"
#include "core/io/mapped_file.h"

namespace romscope {

namespace {

using c3d::ByteOrder;
using c3d::kBlockBytes;
using c3d::Parameters;
using c3d::Processor;

constexpr double kMaxAbsCoordMm = 1e6;
// Without 3D or analog values a frame takes no bytes, so the file size cannot cap the count.
constexpr double kMaxEmptyFrames = 1e7;

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

// Millimetres per POINT:UNITS unit; 0 when unknown. Files without units are in mm.
double unitScaleToMm(const std::string& units) {
  const std::string u = lower(units);
  if (u.empty() || u == "mm" || u == "millimeters" || u == "millimetres") return 1.0;
  if (u == "cm" || u == "centimeters" || u == "centimetres") return 10.0;
  if (u == "m" || u == "meters" || u == "metres") return 1000.0;
  return 0.0;
}

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

constexpr std::size_t kAllInRange = std::numeric_limits<std::size_t>::max();

// The 3D values of each frame: x, y, z, residual per point, int16 or float in the file's format.
// Returns frame × points + point of the first coordinate beyond 1e6 mm, or kAllInRange.
template <class Decode>
std::size_t decodePoints(const unsigned char* data, std::size_t frames, std::size_t frame_bytes,
                         std::size_t points, std::size_t value_bytes, double coord_scale,
                         Decode decode, TrcData& out) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double* dst = out.coords_mm.data();
  for (std::size_t f = 0; f < frames; ++f) {
    const unsigned char* p = data + f * frame_bytes;
    for (std::size_t m = 0; m < points; ++m, p += 4 * value_bytes, dst += 3) {
      const double x = decode(p) * coord_scale;
      const double y = decode(p + value_bytes) * coord_scale;
      const double z = decode(p + 2 * value_bytes) * coord_scale;
      const bool gap = decode(p + 3 * value_bytes) < 0 || !std::isfinite(x) || !std::isfinite(y) ||
                       !std::isfinite(z);
      if (gap || (x == 0 && y == 0 && z == 0)) {
        if (!gap) ++out.zero_gaps;
        dst[0] = dst[1] = dst[2] = kNaN;
        continue;
      }
      if (std::fabs(x) > kMaxAbsCoordMm || std::fabs(y) > kMaxAbsCoordMm ||
          std::fabs(z) > kMaxAbsCoordMm) {
        return f * points + m;
      }
      dst[0] = x;
      dst[1] = y;
      dst[2] = z;
    }
  }
  return kAllInRange;
}

class C3dReader {
 public:
  C3dReader(std::string_view file, const std::string& source, const MarkerReadOptions& options)
      : file_(file),
        bytes_(reinterpret_cast<const unsigned char*>(file.data())),
        source_(source),
        options_(options) {}

  TrcData read() {
    if (file_.size() < kBlockBytes) {
      fail("it is " + std::to_string(file_.size()) +
           " bytes, shorter than the 512-byte C3D header");
    }
    if (bytes_[1] != c3d::kHeaderKey) {
      fail("header byte 2 is " + std::to_string(bytes_[1]) + ", not 80 (0x50)");
    }
    params_ = c3d::parseParameters(file_, bytes_[0], source_);
    order_ = params_.order;
    readLayout();
    readLabels();
    readFrames();
    return std::move(data_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_, "is not a valid C3D file: " + what);
  }

  std::uint16_t word(int k) const { return order_.u16(bytes_ + 2 * (k - 1)); }  // 1-based
  float headerFloat(int k) const { return order_.f32(bytes_ + 2 * (k - 1)); }

  void readLayout() {
    points_ = word(2);
    analog_values_ = word(3);
    const double scale = params_.number("POINT", "SCALE").value_or(headerFloat(7));
    if (!std::isfinite(scale)) fail("POINT:SCALE is not a number");
    is_float_ = scale < 0;
    scale_ = scale;

    const double rate = params_.number("POINT", "RATE").value_or(0);
    data_.data_rate_hz = rate > 0 && std::isfinite(rate) ? rate : headerFloat(11);
    if (!(data_.data_rate_hz > 0) || !std::isfinite(data_.data_rate_hz)) {
      fail("the frame rate (POINT:RATE, header word 11) is " + number(data_.data_rate_hz) +
           ", not a positive number");
    }
    data_.camera_rate_hz = data_.data_rate_hz;

    const c3d::Parameter* units = params_.find("POINT", "UNITS");
    data_.units = units ? firstString(*units) : "";
    unit_scale_ = unitScaleToMm(data_.units);
    if (unit_scale_ == 0) fail("POINT:UNITS '" + data_.units + "' is not mm, cm or m");
    if (data_.units.empty()) data_.units = "mm";

    std::size_t start = word(9);
    if (start == 0)
      start = static_cast<std::size_t>(params_.number("POINT", "DATA_START", 0, true).value_or(0));
    if (start < 2) fail("the data section starts at block " + std::to_string(start));
    data_offset_ = (start - 1) * kBlockBytes;
    if (data_offset_ > file_.size()) {
      fail("the data section starts at block " + std::to_string(start) +
           ", past the end of the file (" + std::to_string(file_.size()) + " bytes)");
    }
  }

  std::string firstString(const c3d::Parameter& p) const {
    const std::vector<std::string> s = params_.strings(p);
    return s.empty() ? std::string() : s.front();
  }

  // POINT:LABELS continues in LABELS2, LABELS3, … past 255 points.
  void readLabels() {
    const c3d::Parameter* p = params_.find("POINT", "LABELS");
    for (int k = 2; p && data_.labels.size() < points_; ++k) {
      for (std::string& s : params_.strings(*p)) {
        if (data_.labels.size() < points_) data_.labels.push_back(std::move(s));
      }
      p = params_.find("POINT", "LABELS" + std::to_string(k));
    }
    for (std::size_t i = 0; i < points_; ++i) {
      if (i >= data_.labels.size()) data_.labels.emplace_back();
      if (data_.labels[i].empty()) data_.labels[i] = "point_" + std::to_string(i + 1);
    }
  }

  // TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD: two int16 words, low first.
  std::optional<double> trialField(const char* name) const {
    const auto low = params_.number("TRIAL", name, 0, true);
    const auto high = params_.number("TRIAL", name, 1, true);
    if (!low || !high) return std::nullopt;
    return *low + *high * 65536.0;
  }

  // POINT:FRAMES is u16 (or float); past 65535 POINT:LONG_FRAMES or the TRIAL fields tell.
  double declaredFrames() const {
    const c3d::Parameter* frames = params_.find("POINT", "FRAMES");
    std::string from = "POINT:FRAMES";
    double n = 0;
    if (!frames) {
      n = word(5) >= word(4) && word(4) > 0 ? word(5) - word(4) + 1.0 : 0.0;
    } else {
      n = params_.number("POINT", "FRAMES", 0, frames->element_size == 2).value_or(0);
    }
    if (const auto long_frames = params_.number("POINT", "LONG_FRAMES")) {
      n = *long_frames;
      from = "POINT:LONG_FRAMES";
    } else if (n == 65535 && frames && frames->element_size == 2) {
      const auto start = trialField("ACTUAL_START_FIELD");
      const auto end = trialField("ACTUAL_END_FIELD");
      if (start && end) {
        n = *end - *start + 1;
        from = "TRIAL:ACTUAL_START_FIELD/ACTUAL_END_FIELD";
      }
    }
    if (!std::isfinite(n) || n < 0) fail(from + " gives " + number(n) + " frames");
    return std::floor(n);
  }

  void readFrames() {
    const std::size_t value_bytes = is_float_ ? 4 : 2;
    const std::size_t frame_bytes = (4 * points_ + analog_values_) * value_bytes;
    // a file cut short (a copy or a recorder that stopped) holds fewer frames than declared
    const double held = frame_bytes == 0
                            ? kMaxEmptyFrames
                            : static_cast<double>((file_.size() - data_offset_) / frame_bytes);
    const double declared = declaredFrames();
    const std::size_t n = static_cast<std::size_t>(std::min(declared, held));
    if (declared > held && frame_bytes > 0) {
      const auto header_frames = static_cast<std::size_t>(std::min(declared, 1e15));
      if (!options_.allow_truncated) throw InputError(source_, truncationMessage(header_frames, n));
      data_.header_frames = header_frames;
    }

    const double first =
        trialField("ACTUAL_START_FIELD").value_or(word(4) == 0 ? 1.0 : double(word(4)));
    data_.frame_numbers.resize(n);
    data_.times_s.resize(n);
    for (std::size_t f = 0; f < n; ++f) {
      data_.frame_numbers[f] = static_cast<long>(first) + static_cast<long>(f);
      data_.times_s[f] = static_cast<double>(f) / data_.data_rate_hz;
    }
    reserveHugePages(data_.coords_mm, n * points_ * 3);  // see mapped_file.h
    data_.coords_mm.resize(n * points_ * 3);
    const std::size_t bad = decodeAll(n, frame_bytes, value_bytes);
    if (bad != kAllInRange) {
      fail("frame " + std::to_string(data_.frame_numbers[bad / points_]) + ", point '" +
           data_.labels[bad % points_] + "' has a coordinate beyond 1e6 mm");
    }
  }

  std::size_t decodeAll(std::size_t n, std::size_t frame_bytes, std::size_t value_bytes) {
    const unsigned char* data = bytes_ + data_offset_;
    const double coord_scale = (is_float_ ? 1.0 : scale_) * unit_scale_;
    const ByteOrder order = order_;
    if (is_float_) {
      auto run = [&](auto decode) {
        return decodePoints(data, n, frame_bytes, points_, value_bytes, coord_scale, decode, data_);
      };
      switch (order.processor) {
        case Processor::Intel:
          return run([](const unsigned char* p) { return double(ByteOrder::intelFloat(p)); });
        case Processor::Mips:
          return run([](const unsigned char* p) { return double(ByteOrder::mipsFloat(p)); });
        case Processor::Dec:
          return run([](const unsigned char* p) { return double(ByteOrder::decFloat(p)); });
      }
    }
    return decodePoints(
        data, n, frame_bytes, points_, value_bytes, coord_scale,
        [order](const unsigned char* p) { return double(order.i16(p)); }, data_);
  }

  std::string_view file_;
  const unsigned char* bytes_;
  const std::string& source_;
  MarkerReadOptions options_;
  Parameters params_;
  ByteOrder order_;
  std::size_t points_ = 0;
  std::size_t analog_values_ = 0;
  bool is_float_ = false;
  double scale_ = 1;
  double unit_scale_ = 1;
  std::size_t data_offset_ = 0;
  TrcData data_;
};

}  // namespace

TrcData parseC3d(std::string_view bytes, const std::string& source,
                 const MarkerReadOptions& options) {
  return C3dReader(bytes, source, options).read();
}

TrcData readC3d(const std::filesystem::path& path, const MarkerReadOptions& options) {
  const MappedFile file(path, "a C3D file");
  return parseC3d(file.bytes(), path.string(), options);
}

}  // namespace romscope
