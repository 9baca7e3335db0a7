// C3D files built byte by byte from the specification (c3d.org, docs/c3d.md),
// independent of romscope's writer: each processor format, int16 and float data, residual −1,
// LABELS2, a zero-size CHAR dimension, more than 65535 frames, files that claim more than they
// hold (refused, or read with allow_truncated), and bad files that must give an InputError naming
// the file.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/io/c3d.h"
#include "input_error_capture.h"

using romscope::parseC3d;
using romscope::TrcData;
using romscope::test::errorOf;

namespace {

enum class Proc { Intel = 84, Dec = 85, Mips = 86 };

// Numbers in a processor's format, written as the spec describes them.
struct Encoder {
  Proc proc = Proc::Intel;

  std::string u16(unsigned v) const {
    const char lo = static_cast<char>(v & 0xFF), hi = static_cast<char>((v >> 8) & 0xFF);
    return proc == Proc::Mips ? std::string{hi, lo} : std::string{lo, hi};
  }
  std::string f32(float v) const {
    std::uint32_t bits;
    if (proc == Proc::Dec) {
      bits = decBits(v);
      // VAX F-float: the word with sign and exponent first, each word little-endian
      return u16(bits >> 16) + u16(bits & 0xFFFF);
    }
    std::memcpy(&bits, &v, 4);
    return proc == Proc::Mips ? u16(bits >> 16) + u16(bits & 0xFFFF)
                              : u16(bits & 0xFFFF) + u16(bits >> 16);
  }
  // DEC: v = 0.1mmm (binary, hidden leading 1) × 2^(exponent − 128)
  static std::uint32_t decBits(float v) {
    if (v == 0) return 0;
    int e = 0;
    const double m = std::frexp(std::fabs(static_cast<double>(v)), &e);  // m in [0.5, 1)
    const auto fraction = static_cast<std::uint32_t>(std::llround(m * 16777216.0)) - 8388608u;
    return (v < 0 ? 0x80000000u : 0u) | static_cast<std::uint32_t>(e + 128) << 23 | fraction;
  }
  std::string ints(const std::vector<int>& v) const {
    std::string s;
    for (int x : v) s += u16(static_cast<unsigned>(x) & 0xFFFF);
    return s;
  }
  std::string floats(const std::vector<float>& v) const {
    std::string s;
    for (float x : v) s += f32(x);
    return s;
  }
};

struct Record {
  std::string name;
  int id;  // < 0: a group
  int element_size = 0;
  std::vector<int> dims;
  std::string data;
};

Record group(int id, const std::string& name) {
  return {name, -id, 0, {}, ""};
}
Record param(int group_id, const std::string& name, int size, std::vector<int> dims,
             std::string data) {
  return {name, group_id, size, std::move(dims), std::move(data)};
}
Record chars(int group_id, const std::string& name, const std::vector<std::string>& strings,
             std::size_t length) {
  for (const auto& s : strings) length = std::max(length, s.size());
  std::string data;
  for (const auto& s : strings) data += s + std::string(length - s.size(), ' ');
  return param(group_id, name, -1, {static_cast<int>(length), static_cast<int>(strings.size())},
               data);
}

struct Header {
  int points = 0, analog_per_frame = 0, first = 1, last = 1;
  float scale = -1, rate = 100;
};

// Header block, the records in a parameter section at block 2, data from the next free block.
std::string c3dFile(const Encoder& enc, const Header& h, const std::vector<Record>& records,
                    const std::string& data) {
  std::string params;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const Record& r = records[i];
    std::string body;
    if (r.id > 0) {
      body += static_cast<char>(r.element_size);
      body += static_cast<char>(r.dims.size());
      for (int d : r.dims) body += static_cast<char>(d);
      body += r.data;
    }
    body += '\0';  // no description
    params += static_cast<char>(r.name.size());
    params += static_cast<char>(r.id);
    params += r.name;
    params += enc.u16(i + 1 == records.size() ? 0 : static_cast<unsigned>(2 + body.size()));
    params += body;
  }
  const std::size_t param_blocks = (4 + params.size() + 511) / 512;
  const std::size_t data_start = 2 + param_blocks;

  std::string file(512, '\0');
  auto put = [&](int word, const std::string& bytes) {
    file.replace(static_cast<std::size_t>(2 * (word - 1)), bytes.size(), bytes);
  };
  file[0] = 2;
  file[1] = 0x50;
  put(2, enc.u16(static_cast<unsigned>(h.points)));
  put(3, enc.u16(static_cast<unsigned>(h.analog_per_frame)));
  put(4, enc.u16(static_cast<unsigned>(h.first)));
  put(5, enc.u16(static_cast<unsigned>(h.last)));
  put(7, enc.f32(h.scale));
  put(9, enc.u16(static_cast<unsigned>(data_start)));
  put(11, enc.f32(h.rate));
  std::string section = {1, 0x50, static_cast<char>(param_blocks), static_cast<char>(enc.proc)};
  section += params;
  section.resize(param_blocks * 512, '\0');
  return file + section + data;
}

// POINT and its usual parameters for n points and frames.
std::vector<Record> pointGroup(const Encoder& enc, const Header& h, int frames,
                               const std::vector<std::string>& labels, const std::string& units) {
  return {group(1, "POINT"),
          param(1, "USED", 2, {}, enc.ints({h.points})),
          param(1, "SCALE", 4, {}, enc.f32(h.scale)),
          param(1, "RATE", 4, {}, enc.f32(h.rate)),
          param(1, "FRAMES", 2, {}, enc.ints({frames})),
          param(1, "UNITS", -1, {static_cast<int>(units.size())}, units),
          chars(1, "LABELS", labels, 8)};
}

// One frame of float points: x, y, z, residual each.
std::string floatPoints(const Encoder& enc, const std::vector<std::vector<float>>& points) {
  std::string s;
  for (const auto& p : points) s += enc.floats(p);
  return s;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("float data in each processor format: values, labels, rate, residual -1 is a gap") {
  for (Proc proc : {Proc::Intel, Proc::Dec, Proc::Mips}) {
    CAPTURE(static_cast<int>(proc));
    const Encoder enc{proc};
    Header h;
    h.points = 2;
    h.rate = 250;
    std::string data = floatPoints(enc, {{1.5f, -2.25f, 1000.125f, 0.5f}, {7, 8, 9, 0}});
    data += floatPoints(enc, {{-0.001f, 3e-3f, -1234.5f, 1}, {99, 99, 99, -1}});  // gap, stale xyz
    const std::string file =
        c3dFile(enc, h, pointGroup(enc, h, 2, {"R.Knee Lat", "LASI"}, "mm"), data);
    const TrcData d = parseC3d(file, "spec.c3d");
    REQUIRE(d.labels == std::vector<std::string>{"R.Knee Lat", "LASI"});
    REQUIRE(d.frameCount() == 2);
    CHECK(d.data_rate_hz == 250.0);
    CHECK(d.marker(0, 0)[0] == doctest::Approx(1.5));
    CHECK(d.marker(0, 0)[1] == doctest::Approx(-2.25));
    CHECK(d.marker(0, 0)[2] == doctest::Approx(1000.125));
    CHECK(d.marker(0, 1)[2] == doctest::Approx(9));
    CHECK(d.marker(1, 0)[0] == doctest::Approx(-0.001).epsilon(1e-6));
    CHECK(d.marker(1, 0)[2] == doctest::Approx(-1234.5));
    CHECK_FALSE(d.present(1, 1));
    CHECK(d.frame_numbers == std::vector<long>{1, 2});
    CHECK(d.times_s[1] == doctest::Approx(0.004));
  }
}

TEST_CASE("int16 data: values times a positive POINT:SCALE, units to mm, analog skipped") {
  for (Proc proc : {Proc::Intel, Proc::Dec, Proc::Mips}) {
    CAPTURE(static_cast<int>(proc));
    const Encoder enc{proc};
    Header h;
    h.points = 2;
    h.scale = 0.5f;
    h.analog_per_frame = 3;  // e.g. 3 channels × 1 sample, stepped over
    std::string data;
    data += enc.ints({100, -200, 3000, 4}) + enc.ints({1, 2, 3, -1}) + enc.ints({7, 7, 7});
    data += enc.ints({-100, 0, 2, 0}) + enc.ints({10, 20, 30, 0}) + enc.ints({7, 7, 7});
    const std::string file = c3dFile(enc, h, pointGroup(enc, h, 2, {"a", "b"}, "cm"), data);
    const TrcData d = parseC3d(file, "int.c3d");
    REQUIRE(d.frameCount() == 2);
    CHECK(d.marker(0, 0)[0] == 500.0);  // 100 × 0.5 cm
    CHECK(d.marker(0, 0)[1] == -1000.0);
    CHECK(d.marker(0, 0)[2] == 15000.0);
    CHECK_FALSE(d.present(0, 1));  // residual −1
    CHECK(d.marker(1, 0)[0] == -500.0);
    CHECK(d.marker(1, 1)[2] == 150.0);
    CHECK(d.units == "cm");
  }
}

TEST_CASE("POINT:UNITS m scales float data to mm; no units means mm") {
  const Encoder enc;
  Header h;
  h.points = 1;
  const std::string data = floatPoints(enc, {{0.25f, 1, -1.5f, 0}});
  CHECK(
      parseC3d(c3dFile(enc, h, pointGroup(enc, h, 1, {"a"}, "m"), data), "m.c3d").marker(0, 0)[2] ==
      -1500.0);
  auto no_units = pointGroup(enc, h, 1, {"a"}, "mm");
  no_units.erase(no_units.begin() + 5);
  CHECK(parseC3d(c3dFile(enc, h, no_units, data), "mm.c3d").marker(0, 0)[0] == 0.25);
}

TEST_CASE("more than 255 points: the labels continue in POINT:LABELS2") {
  const Encoder enc;
  Header h;
  h.points = 300;
  std::vector<std::string> first, second;
  for (int i = 0; i < 255; ++i) first.push_back("m" + std::to_string(i));
  for (int i = 255; i < 300; ++i) second.push_back("m" + std::to_string(i));
  auto records = pointGroup(enc, h, 1, first, "mm");
  records.push_back(chars(1, "LABELS2", second, 5));
  std::string data;
  for (int i = 0; i < 300; ++i) data += enc.floats({float(i), 1, 2, 0});
  const TrcData d = parseC3d(c3dFile(enc, h, records, data), "many.c3d");
  REQUIRE(d.markerCount() == 300);
  CHECK(d.labels[254] == "m254");
  CHECK(d.labels[255] == "m255");
  CHECK(d.labels[299] == "m299");
  CHECK(d.marker(0, 299)[0] == 299.0);
}

TEST_CASE("a CHAR array with a zero dimension holds nothing and the records after it still count") {
  const Encoder enc;
  Header h;
  h.points = 1;
  auto records = pointGroup(enc, h, 1, {"after"}, "mm");
  records.insert(records.begin() + 1, param(1, "DESCRIPTIONS", -1, {0, 1}, ""));
  records.insert(records.begin() + 1, param(1, "EMPTY", -1, {4, 0}, ""));
  const TrcData d = parseC3d(c3dFile(enc, h, records, enc.floats({1, 2, 3, 0})), "zero.c3d");
  CHECK(d.labels == std::vector<std::string>{"after"});
  CHECK(d.marker(0, 0)[1] == 2.0);
}

TEST_CASE("more than 65535 frames: POINT:LONG_FRAMES or TRIAL:ACTUAL_START/END_FIELD") {
  const Encoder enc;
  Header h;
  h.points = 1;
  h.last = 65535;
  const int n = 70000;
  std::string data;
  data.reserve(n * 16);
  for (int f = 0; f < n; ++f) data += enc.floats({float(f), 1, 2, 0});
  SUBCASE("LONG_FRAMES") {
    auto records = pointGroup(enc, h, 65535, {"a"}, "mm");
    records.push_back(param(1, "LONG_FRAMES", 4, {}, enc.f32(float(n))));
    const TrcData d = parseC3d(c3dFile(enc, h, records, data), "long.c3d");
    REQUIRE(d.frameCount() == n);
    CHECK(d.marker(n - 1, 0)[0] == n - 1.0);
  }
  SUBCASE("TRIAL fields, low word first") {
    auto records = pointGroup(enc, h, 65535, {"a"}, "mm");
    records.push_back(group(3, "TRIAL"));
    records.push_back(param(3, "ACTUAL_START_FIELD", 2, {2}, enc.ints({1, 0})));
    records.push_back(param(3, "ACTUAL_END_FIELD", 2, {2}, enc.ints({n & 0xFFFF, n >> 16})));
    const TrcData d = parseC3d(c3dFile(enc, h, records, data), "trial.c3d");
    REQUIRE(d.frameCount() == n);
    CHECK(d.frame_numbers.back() == n);
  }
  SUBCASE("without either, 65535 frames, capped by the data") {
    const TrcData d =
        parseC3d(c3dFile(enc, h, pointGroup(enc, h, 65535, {"a"}, "mm"), data), "plain.c3d");
    CHECK(d.frameCount() == 65535);
  }
}

TEST_CASE("a file that claims more frames than it holds: refused, or its complete ones") {
  const Encoder enc;
  Header h;
  h.points = 1;
  std::string data;
  for (int f = 0; f < 29; ++f) data += enc.floats({float(f + 1), 1, 2, 0});
  data += enc.floats({5, 5});  // half a frame
  const std::string file = c3dFile(enc, h, pointGroup(enc, h, 1149, {"a"}, "mm"), data);
  CHECK(errorOf([&] {
          parseC3d(file, "s.c3d");
        }).find("s.c3d: is truncated: the header says 1149 frames, the file holds 29") !=
        std::string::npos);
  const TrcData d = parseC3d(file, "s.c3d", {.allow_truncated = true});
  REQUIRE(d.frameCount() == 29);
  CHECK(d.header_frames == 1149);
  CHECK(d.marker(28, 0)[0] == 29.0);
}

TEST_CASE("bad files: an InputError that names the file and what is wrong") {
  const Encoder enc;
  Header h;
  h.points = 1;
  const auto records = pointGroup(enc, h, 1, {"a"}, "mm");
  const std::string data = enc.floats({1, 2, 3, 0});
  const std::string good = c3dFile(enc, h, records, data);
  REQUIRE(parseC3d(good, "good.c3d").frameCount() == 1);
  auto error = [](const std::string& bytes) {
    return errorOf([&] { parseC3d(bytes, "bad.c3d"); });
  };

  CHECK(contains(error(good.substr(0, 300)), "bad.c3d: is not a valid C3D file: it is 300 bytes"));
  CHECK(contains(error(""), "shorter than the 512-byte C3D header"));
  std::string s = good;
  s[1] = 0x42;
  CHECK(contains(error(s), "header byte 2"));
  s = good;
  s[0] = 90;
  CHECK(contains(error(s), "parameter section starts at block 90, past the end"));
  s = good;
  s[512 + 3] = 99;
  CHECK(contains(error(s), "unknown processor type"));
  CHECK(contains(error(good.substr(0, 512 + 20)), "runs past the end of the file"));

  // parameter offsets that loop back, or stay on their record
  std::string looped = good;
  looped.replace(512 + 4 + 2 + 5, 2, enc.u16(0xFFFA));  // POINT's offset: −6
  CHECK(contains(error(looped), "points back"));
  looped.replace(512 + 4 + 2 + 5, 2, enc.u16(1));
  CHECK(contains(error(looped), "points into itself"));

  auto with = [&](std::vector<Record> r) { return c3dFile(enc, h, r, data); };
  auto changed = records;
  changed[2] = param(1, "SCALE", 3, {}, "abc");
  CHECK(contains(error(with(changed)), "element size 3"));
  changed = records;
  changed[2] = param(1, "SCALE", 4, {1, 1, 1, 1, 1, 1, 1, 1}, enc.f32(-1));
  CHECK(contains(error(with(changed)), "8 dimensions"));
  changed = records;
  changed[3] = param(1, "RATE", 4, {}, enc.f32(-60));
  Header no_rate = h;
  no_rate.rate = 0;
  CHECK(contains(errorOf([&] { parseC3d(c3dFile(enc, no_rate, changed, data), "bad.c3d"); }),
                 "frame rate"));
  changed = records;
  changed[5] = param(1, "UNITS", -1, {2}, "in");
  CHECK(contains(error(with(changed)), "POINT:UNITS 'in'"));
  changed = records;
  changed.push_back(param(1, "LONG_FRAMES", 4, {}, enc.f32(-5)));
  CHECK(contains(error(with(changed)), "POINT:LONG_FRAMES gives -5 frames"));

  s = good;
  s.replace(16, 2, enc.u16(4000));  // header word 9: DATA_START
  CHECK(contains(error(s), "data section starts at block 4000, past the end"));
  CHECK(contains(error(c3dFile(enc, h, records, enc.floats({2e9f, 0, 0, 0}))),
                 "frame 1, point 'a' has a coordinate beyond 1e6 mm"));
}
