// CRC-16/ARC against every value in docs/combined-api.md (§1.2, §1.3, §2.3, §5).
#include "core/ndi/crc.h"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>

using romscope::ndi::crc16;
using romscope::ndi::crcHex;

TEST_CASE("CRC-16/ARC check value and rendering") {
  CHECK(crc16(std::string_view("123456789")) == 0xBB3D);
  CHECK(crc16(std::string_view("")) == 0x0000);
  CHECK(crcHex(0xA896) == "A896");
  CHECK(crcHex(0x0048) == "0048");
  CHECK(crcHex(0x0000) == "0000");
  CHECK(crcHex(0xFFFF) == "FFFF");
}

// the CRC table: docs/combined-api.md §2.3; the COMM examples: docs/combined-api.md §1.3
TEST_CASE("CRC of every text in the CRC table and the COMM examples") {
  struct Row {
    const char* text;
    std::uint16_t crc;
  };
  const Row rows[] = {
      {"OKAY", 0xA896},
      {"RESET", 0xBE6F},
      {"WARNING", 0x7423},
      {"ERROR01", 0x6BC2},
      {"ERROR04", 0x6802},
      {"ERROR0C", 0x4E42},
      {"ERROR34", 0x9802},
      {"0", 0x1400},
      {"1", 0xD4C1},
      {"0A", 0x30D4},
      {"INIT:", 0xE3A5},
      {"VER:0", 0x65EE},
      {"GETINFO:Features.Firmware.Version", 0x0492},
      {"TSTART:", 0x5423},
      {"TSTOP:", 0x2C14},
      {"TSTART:80", 0x1B0B},
      {"TX:0801", 0xC19B},
      {"TX:1801", 0x3D9A},
      {"TX:1001", 0xFF1B},
      {"BX:0801", 0x00EC},
      {"BX:1801", 0xFCED},
      {"BX:1803", 0x3D6C},
      {"PHRQ:*********1****", 0xA4C1},
      {"PHSR:00", 0x20FF},
      {"PHSR:01", 0xE03E},
      {"PHSR:02", 0xE17E},
      {"PHSR:03", 0x21BF},
      {"PHSR:04", 0xE3FE},
      {"PINIT:0A", 0xD5EB},
      {"PENA:0AD", 0xAD1E},
      {"PHF:0A", 0x2B0D},
      {"SET:Param.Tracking.Illuminator Rate=2", 0x237A},
      {"BEEP:1", 0x8404},
      {"COMM:50000", 0x0048},
      {"COMM:00000", 0x0084},
      {"COMM:60000", 0x000C},
      {"COMM:70001", 0x00F0},
  };
  for (const Row& r : rows) {
    CAPTURE(r.text);
    CHECK(crc16(std::string_view(r.text)) == r.crc);
  }
}

TEST_CASE("span and string overloads agree; a running CRC continues") {
  const std::string text = "GETINFO:Features.Firmware.Version";
  const std::vector<std::uint8_t> bytes(text.begin(), text.end());
  CHECK(crc16(bytes) == crc16(text));
  const std::uint16_t head = crc16(std::string_view(text).substr(0, 10));
  CHECK(crc16(std::string_view(text).substr(10), head) == 0x0492);
}

TEST_CASE("BX header and body CRCs of the worked examples (docs/combined-api.md §5)") {
  const std::vector<std::uint8_t> header = {0xC4, 0xA5, 0x2D, 0x00};
  CHECK(crc16(header) == 0x4330);
  const std::vector<std::uint8_t> missing_header = {0xC4, 0xA5, 0x0D, 0x00};
  CHECK(crc16(missing_header) == 0x8329);
  const std::vector<std::uint8_t> missing_body = {0x01, 0x0A, 0x02, 0x11, 0x00, 0x00, 0x00,
                                                  0x65, 0x00, 0x00, 0x00, 0x00, 0x00};
  CHECK(crc16(missing_body) == 0x8448);
}

TEST_CASE("a block followed by its own CRC (little endian) has CRC 0 (docs/combined-api.md §2.3)") {
  std::vector<std::uint8_t> block = {0x01, 0x0A, 0x02, 0x11, 0x00, 0x00, 0x00,
                                     0x65, 0x00, 0x00, 0x00, 0x00, 0x00};
  const std::uint16_t c = crc16(block);
  block.push_back(static_cast<std::uint8_t>(c & 0xFF));
  block.push_back(static_cast<std::uint8_t>(c >> 8));
  CHECK(crc16(block) == 0);
  // so a CRC over header + header CRC + body equals the CRC over the body alone
  std::vector<std::uint8_t> whole = {0xC4, 0xA5, 0x0D, 0x00, 0x29, 0x83};
  whole.insert(whole.end(), block.begin(), block.end() - 2);
  CHECK(crc16(whole) == 0x8448);
}

TEST_CASE("the table-driven CRC equals a plain bitwise loop at every length and offset") {
  auto bitwise = [](const std::uint8_t* p, std::size_t n) {
    std::uint16_t crc = 0;
    for (std::size_t i = 0; i < n; ++i) {
      crc ^= p[i];
      for (int b = 0; b < 8; ++b) crc = (crc & 1) ? (crc >> 1) ^ 0xA001 : crc >> 1;
    }
    return crc;
  };
  std::mt19937 rng(1);
  std::vector<std::uint8_t> data(300);
  for (auto& b : data) b = static_cast<std::uint8_t>(rng());
  for (std::size_t off = 0; off < 9; ++off) {
    for (std::size_t n = 0; off + n <= data.size(); ++n) {
      CAPTURE(off);
      CAPTURE(n);
      const std::span<const std::uint8_t> s(data.data() + off, n);
      REQUIRE(crc16(s) == bitwise(data.data() + off, n));
    }
  }
  // a running CRC split at any point equals the CRC of the whole
  const std::span<const std::uint8_t> all(data);
  for (std::size_t cut = 0; cut <= data.size(); cut += 7) {
    REQUIRE(crc16(all.subspan(cut), crc16(all.first(cut))) == crc16(all));
  }
}
