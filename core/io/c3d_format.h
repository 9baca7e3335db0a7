#pragma once
// The C3D reader's and writer's shared pieces (c3d.h is the interface): the processor formats and
// the parameter section (docs/c3d.md).
//   file       = header block, parameter blocks, data blocks; blocks of 512 bytes, 1-based
//   parameters = 4 bytes (byte 3: block count, byte 4: 83 + processor), then records:
//     group    = i8 name length, i8 -id, name, i16 offset to next, u8 description length, text
//     param    = i8 name length, i8 +id, name, i16 offset to next, i8 element size (-1 char,
//                1 byte, 2 int16, 4 float), u8 dimension count, u8 dims[], data, u8 length, text
// The offset counts from its own first byte; 0 ends the list. Arrays are column-major.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace romscope::c3d {

inline constexpr std::size_t kBlockBytes = 512;
inline constexpr unsigned char kHeaderKey = 0x50;  // header byte 2

// Parameter byte 4 minus 83: the byte order and float format of the whole file.
enum class Processor : unsigned char { Intel = 84, Dec = 85, Mips = 86 };

// Integers and floats in a file's processor format. Intel: little-endian IEEE; MIPS:
// big-endian IEEE; DEC: little-endian integers and VAX F-floats (16-bit words swapped, exponent
// bias 129 instead of IEEE's 127).
struct ByteOrder {
  Processor processor = Processor::Intel;

  std::uint16_t u16(const unsigned char* p) const {
    return processor == Processor::Mips ? static_cast<std::uint16_t>(p[0] << 8 | p[1])
                                        : static_cast<std::uint16_t>(p[1] << 8 | p[0]);
  }
  std::int16_t i16(const unsigned char* p) const { return static_cast<std::int16_t>(u16(p)); }
  float f32(const unsigned char* p) const {
    switch (processor) {
      case Processor::Intel:
        return intelFloat(p);
      case Processor::Mips:
        return mipsFloat(p);
      case Processor::Dec:
        return decFloat(p);
    }
    return 0.0f;
  }

  static float intelFloat(const unsigned char* p) {
    float f;
    std::memcpy(&f, p, 4);  // the build targets are little-endian
    return f;
  }
  static float mipsFloat(const unsigned char* p) {
    const std::uint32_t bits = std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 |
                               std::uint32_t(p[2]) << 8 | std::uint32_t(p[3]);
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
  }
  static float decFloat(const unsigned char* p);
};

struct Parameter {
  std::string group;  // upper case
  std::string name;   // upper case
  int element_size = 0;
  std::vector<int> dims;
  std::string_view data;  // into the file's bytes

  std::size_t count() const;  // elements: the product of dims (1 when there are none)
};

struct Parameters {
  ByteOrder order;
  std::vector<Parameter> list;

  const Parameter* find(std::string_view group, std::string_view name) const;
  // Element i of a numeric parameter (byte, int16 as signed, or float); nullopt when the
  // parameter is absent, not numeric or shorter. unsigned16 reads int16 as 0–65535.
  std::optional<double> number(std::string_view group, std::string_view name, std::size_t i = 0,
                               bool unsigned16 = false) const;
  // A CHAR array [length, n, …] as n strings without their trailing spaces (one for [length]).
  std::vector<std::string> strings(const Parameter& p) const;
};

// Parses the parameter section at the 1-based block; source names the file in errors. Throws
// InputError for an unknown processor, records past the end of the file, offsets that go
// backwards or loop, an unknown element size or more than 7 dimensions.
Parameters parseParameters(std::string_view file, std::size_t block, const std::string& source);

}  // namespace romscope::c3d
