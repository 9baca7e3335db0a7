// C3D writer: Intel float data, one parameter block list (POINT, ANALOG, TRIAL, MANUFACTURER),
// the header that mirrors it, then x, y, z, residual per point and frame.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "core/io/c3d.h"
#include "core/io/c3d_format.h"
#include "core/io/input_error.h"
#include "core/io/mapped_file.h"
#include "core/io/output_file.h"
#include "core/io/parallel.h"

namespace romscope {

namespace {

using c3d::kBlockBytes;

constexpr float kPointScale = -0.1f;    // negative: float data (its size is the residual unit)
constexpr std::size_t kMaxArray = 255;  // a dimension is one byte
constexpr std::size_t kMaxRecordData = 32000;  // a record's offset is at most 32767
constexpr std::size_t kMaxU16 = 65535;
constexpr std::size_t kMinChunkSamples = 1 << 16;  // below it a thread costs more than it saves
enum Group : int { kPoint = 1, kAnalog = 2, kTrial = 3, kManufacturer = 4 };

void putU16(std::string& out, std::size_t at, std::uint16_t v) {
  out[at] = static_cast<char>(v & 0xFF);
  out[at + 1] = static_cast<char>(v >> 8);
}

void appendU16(std::string& out, std::uint16_t v) {
  out.push_back(static_cast<char>(v & 0xFF));
  out.push_back(static_cast<char>(v >> 8));
}

void appendFloat(std::string& out, float v) {
  char b[4];
  std::memcpy(b, &v, 4);
  out.append(b, 4);
}

// The parameter records in file order; the last one's offset is 0 (the end of the list).
class ParameterSection {
 public:
  void group(int id, std::string_view name, std::string_view description) {
    std::string body;
    appendText(body, description);
    record(-id, name, body);
  }
  void int16s(int group, std::string_view name, const std::vector<std::uint16_t>& values) {
    std::string body = header(2, values.size() == 1 ? std::vector<std::size_t>{}
                                                    : std::vector<std::size_t>{values.size()});
    for (std::uint16_t v : values) appendU16(body, v);
    finish(group, name, body);
  }
  void float1(int group, std::string_view name, float value) {
    std::string body = header(4, {});
    appendFloat(body, value);
    finish(group, name, body);
  }
  // A CHAR array [length, n]; length is the longest string (at least 1).
  void strings(int group, std::string_view name, const std::vector<std::string>& values) {
    std::size_t length = 1;
    for (const std::string& s : values) length = std::max(length, s.size());
    std::string body = header(-1, {length, values.size()});
    for (const std::string& s : values) body += s + std::string(length - s.size(), ' ');
    finish(group, name, body);
  }
  void string1(int group, std::string_view name, std::string_view value) {
    std::string body = header(-1, {value.size()});
    body += value;
    finish(group, name, body);
  }

  // The whole section: the 4-byte section header, the records, zeros up to a block boundary.
  std::string bytes() {
    if (last_offset_at_ != std::string::npos) putU16(records_, last_offset_at_, 0);
    std::string out;
    const std::size_t blocks = (4 + records_.size() + kBlockBytes - 1) / kBlockBytes;
    out.push_back(1);
    out.push_back(static_cast<char>(c3d::kHeaderKey));
    out.push_back(static_cast<char>(blocks));  // the caller checks blocks ≤ 255
    out.push_back(static_cast<char>(Processor::Intel));
    out += records_;
    out.resize(blocks * kBlockBytes, '\0');
    return out;
  }

 private:
  using Processor = c3d::Processor;

  static std::string header(int element_size, const std::vector<std::size_t>& dims) {
    std::string body;
    body.push_back(static_cast<char>(element_size));
    body.push_back(static_cast<char>(dims.size()));
    for (std::size_t d : dims) body.push_back(static_cast<char>(d));
    return body;
  }
  static void appendText(std::string& body, std::string_view text) {
    body.push_back(static_cast<char>(text.size()));
    body += text;
  }
  void finish(int group, std::string_view name, std::string& body) {
    appendText(body, "");
    record(group, name, body);
  }
  void record(int id, std::string_view name, const std::string& body) {
    records_.push_back(static_cast<char>(name.size()));
    records_.push_back(static_cast<char>(id));
    records_ += name;
    last_offset_at_ = records_.size();
    appendU16(records_, static_cast<std::uint16_t>(2 + body.size()));
    records_ += body;
  }

  std::string records_;
  std::size_t last_offset_at_ = std::string::npos;
};

// POINT:LABELS holds 255 names; the rest go to LABELS2, LABELS3, … (and so for DESCRIPTIONS).
// A record's offset is a signed 16-bit count, so long names make the arrays shorter.
void chunkedStrings(ParameterSection& section, const std::string& name,
                    const std::vector<std::string>& values) {
  std::size_t length = 1;
  for (const std::string& v : values) length = std::max(length, v.size());
  const std::size_t per_record = std::min(kMaxArray, kMaxRecordData / length);
  for (std::size_t start = 0, k = 1; start < values.size() || k == 1; start += per_record, ++k) {
    const std::size_t end = std::min(values.size(), start + per_record);
    section.strings(kPoint, k == 1 ? name : name + std::to_string(k),
                    std::vector<std::string>(values.begin() + static_cast<long>(start),
                                             values.begin() + static_cast<long>(end)));
  }
}

std::string parameters(const TrcData& data, std::uint32_t first, std::size_t data_start) {
  const std::size_t frames = data.frameCount();
  const std::uint32_t last = first + static_cast<std::uint32_t>(frames == 0 ? 0 : frames - 1);
  const auto split = [](std::uint32_t v) {
    return std::vector<std::uint16_t>{static_cast<std::uint16_t>(v & 0xFFFF),
                                      static_cast<std::uint16_t>(v >> 16)};
  };
  ParameterSection s;
  s.group(kPoint, "POINT", "3-D point parameters");
  s.int16s(kPoint, "USED", {static_cast<std::uint16_t>(data.markerCount())});
  s.float1(kPoint, "SCALE", kPointScale);
  s.float1(kPoint, "RATE", static_cast<float>(data.data_rate_hz));
  s.int16s(kPoint, "DATA_START", {static_cast<std::uint16_t>(data_start)});
  s.int16s(kPoint, "FRAMES", {static_cast<std::uint16_t>(std::min(frames, kMaxU16))});
  if (frames > kMaxU16) s.float1(kPoint, "LONG_FRAMES", static_cast<float>(frames));
  s.string1(kPoint, "UNITS", "mm");
  chunkedStrings(s, "LABELS", data.labels);
  chunkedStrings(s, "DESCRIPTIONS", std::vector<std::string>(data.markerCount()));
  s.group(kAnalog, "ANALOG", "Analog data parameters");
  s.int16s(kAnalog, "USED", {0});
  s.float1(kAnalog, "RATE", static_cast<float>(data.data_rate_hz));
  s.strings(kAnalog, "LABELS", {});  // none, but readers such as py-c3d look for them
  s.strings(kAnalog, "DESCRIPTIONS", {});
  s.group(kTrial, "TRIAL", "Trial frame range");
  s.int16s(kTrial, "ACTUAL_START_FIELD", split(first));
  s.int16s(kTrial, "ACTUAL_END_FIELD", split(last));
  s.group(kManufacturer, "MANUFACTURER", "The software that wrote this file");
  s.string1(kManufacturer, "SOFTWARE", "romscope");
  return s.bytes();
}

std::string header(const TrcData& data, std::uint32_t first, std::size_t data_start) {
  const std::size_t frames = data.frameCount();
  std::string h(kBlockBytes, '\0');
  h[0] = 2;  // the parameter section's block
  h[1] = static_cast<char>(c3d::kHeaderKey);
  putU16(h, 2, static_cast<std::uint16_t>(data.markerCount()));
  putU16(h, 6, static_cast<std::uint16_t>(std::min<std::size_t>(first, kMaxU16)));
  const std::size_t last = frames == 0 ? 0 : first + frames - 1;
  putU16(h, 8, static_cast<std::uint16_t>(std::min(last, kMaxU16)));
  std::memcpy(h.data() + 12, &kPointScale, 4);
  putU16(h, 16, static_cast<std::uint16_t>(data_start));
  const float rate = static_cast<float>(data.data_rate_hz);
  std::memcpy(h.data() + 20, &rate, 4);
  putU16(h, 298, 12345);  // word 150: event labels are 4 characters
  return h;
}

// Every sample as X, Y, Z, residual floats, in chunks on every core.
void appendFrames(std::string& out, const TrcData& data) {
  const std::size_t samples = data.frameCount() * data.markerCount();
  const std::size_t at = out.size();
  out.resize(at + samples * 16);
  char* const base = out.data() + at;
  const std::size_t chunks =
      std::clamp<std::size_t>(samples / kMinChunkSamples, 1, workerThreads());
  runInParallel(chunks, [&](std::size_t k) {
    const std::size_t end = samples * (k + 1) / chunks;
    for (std::size_t i = samples * k / chunks; i < end; ++i) {
      const double* p = data.coords_mm.data() + i * 3;
      float v[4] = {0, 0, 0, -1};  // a gap: residual -1
      if (!std::isnan(p[0]) && !std::isnan(p[1]) && !std::isnan(p[2])) {
        v[0] = static_cast<float>(p[0]);
        v[1] = static_cast<float>(p[1]);
        v[2] = static_cast<float>(p[2]);
        v[3] = 0;
      }
      std::memcpy(base + i * 16, v, 16);
    }
  });
}

}  // namespace

std::string formatC3d(const TrcData& data, const std::string& file_name) {
  if (data.markerCount() > kMaxU16) {
    throw InputError(file_name, "cannot be written: C3D holds at most 65535 points, not " +
                                    std::to_string(data.markerCount()));
  }
  for (const std::string& label : data.labels) {
    if (label.size() > kMaxArray) {
      throw InputError(file_name, "cannot be written: the label '" + label.substr(0, 40) +
                                      "…' is longer than C3D's 255 characters");
    }
  }
  if (!(data.data_rate_hz > 0) || !std::isfinite(data.data_rate_hz)) {
    throw InputError(file_name, "cannot be written: the frame rate is not a positive number");
  }
  const long front = data.frame_numbers.empty() ? 1 : data.frame_numbers.front();
  const std::uint32_t first =
      front < 1 || front > 0x7FFFFFFF ? 1u : static_cast<std::uint32_t>(front);
  // DATA_START is a value inside the section: its block count does not depend on it
  const std::string params = parameters(data, first, 0);
  const std::size_t param_blocks = params.size() / kBlockBytes;
  if (param_blocks > kMaxArray) {
    throw InputError(file_name,
                     "cannot be written: its labels need more than 255 parameter blocks");
  }
  const std::size_t data_start = 2 + param_blocks;
  std::string out;  // on huge pages: an hour's 20 MB is faulted in 2 MiB at a time
  reserveHugePages(out,
                   (data_start + 1) * kBlockBytes + data.frameCount() * data.markerCount() * 16);
  out += header(data, first, data_start);
  out += parameters(data, first, data_start);
  appendFrames(out, data);
  out.resize((out.size() + kBlockBytes - 1) / kBlockBytes * kBlockBytes, '\0');  // whole blocks
  return out;
}

void writeC3d(const std::filesystem::path& path, const TrcData& data) {
  writeFileAtomically(path, formatC3d(data, path.string()));
}

}  // namespace romscope
