// Tests core/ndi/rom_file.cpp: .rom tool definitions (docs/combined-api.md §3.4) written from a
// carrier, read back, checked, and split into PVWR chunks.
#include "core/ndi/rom_file.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <doctest/doctest.h>

#include "core/io/input_error_capture.h"

using namespace romscope;
using namespace romscope::ndi;

namespace {

// NDI 8700339 (docs/combined-api.md's worked example), mm
CarrierDefinition ndi8700339() {
  return {"8700339", {{0, 0, 0}, {0, 28.59, 41.02}, {0, 0, 88.0}, {0, -44.32, 40.45}}};
}

std::uint16_t sumFrom6(const std::vector<std::uint8_t>& rom) {
  std::uint16_t s = 0;
  for (std::size_t i = 6; i < rom.size(); ++i) s = static_cast<std::uint16_t>(s + rom[i]);
  return s;
}

float floatAt(const std::vector<std::uint8_t>& rom, std::size_t at) {
  float f;
  std::memcpy(&f, rom.data() + at, sizeof f);  // the test host is little-endian
  return f;
}

}  // namespace

TEST_CASE("makeRom writes the 752-byte layout") {
  const auto rom = makeRom(ndi8700339(), "8700339");
  REQUIRE(rom.size() == kRomSize);
  CHECK(rom[0] == 'N');
  CHECK(rom[1] == 'D');
  CHECK(rom[2] == 'I');
  CHECK(rom[3] == 0);
  CHECK((rom[4] | rom[5] << 8) == sumFrom6(rom));
  CHECK(rom[24] == 90);
  CHECK(rom[28] == 4);
  CHECK(rom[32] == 3);
  CHECK(floatAt(rom, 36) == doctest::Approx(0.75));
  CHECK(rom[655] == 41);
  CHECK(std::string(reinterpret_cast<const char*>(rom.data() + 580)) == "romscope");
  CHECK(std::string(reinterpret_cast<const char*>(rom.data() + 592)) == "8700339");
  // marker 2 at (0, 28.59, 41.02)
  CHECK(floatAt(rom, 72 + 12) == 0.0f);
  CHECK(floatAt(rom, 72 + 16) == 28.59f);
  CHECK(floatAt(rom, 72 + 20) == 41.02f);
  // normals along the carrier frame's Z: X = (0, .57, .82) → Z = X × (m3 − m1) ∝ +x
  for (int i = 0; i < 4; ++i) {
    const std::size_t at = 312 + 12 * static_cast<std::size_t>(i);
    CHECK(floatAt(rom, at) == doctest::Approx(1.0));
    CHECK(floatAt(rom, at + 4) == doctest::Approx(0.0));
    CHECK(floatAt(rom, at + 8) == doctest::Approx(0.0));
  }
  CHECK(rom[613] == 1);  // first marker on face 1
  CHECK(floatAt(rom, 656) == doctest::Approx(1.0));
}

TEST_CASE("parseRom reads back what makeRom wrote (8700339 geometry)") {
  const CarrierDefinition def = ndi8700339();
  const auto rom = makeRom(def, "8700339");
  const CarrierDefinition back = parseRom(rom, "test.rom");
  CHECK(back.name == "8700339");
  REQUIRE(back.markers_mm.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) CHECK((back.markers_mm[i] - def.markers_mm[i]).norm() < 1e-5);
  CHECK(back.markers_mm[3].y() == doctest::Approx(-44.32).epsilon(1e-6));
  CHECK(back.markers_mm[2].z() == doctest::Approx(88.0));

  SUBCASE("zero padding from a PVWR upload is ignored") {
    auto padded = rom;
    padded.resize(768, 0);
    CHECK(parseRom(padded, "upload").markers_mm.size() == 4);
    padded.resize(1024, 0);
    CHECK(parseRom(padded, "upload").markers_mm.size() == 4);
  }
  SUBCASE("an empty part number names the carrier after the source") {
    CHECK(parseRom(makeRom(def, ""), "tool.rom").name == "tool.rom");
  }
}

TEST_CASE("loadRom reads a file") {
  const auto path = std::filesystem::temp_directory_path() /
                    ("romscope_rom_test_" + std::to_string(::getpid()) + ".rom");
  const auto rom = makeRom(ndi8700339(), "8700339");
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(rom.data()), static_cast<std::streamsize>(rom.size()));
  }
  CHECK(loadRom(path).markers_mm.size() == 4);
  std::filesystem::remove(path);
  const std::string missing = test::errorOf([&] { loadRom(path); });
  CHECK(missing.find(path.string()) != std::string::npos);
}

TEST_CASE("bad tool definitions throw InputError naming the source") {
  const auto rom = makeRom(ndi8700339(), "8700339");
  SUBCASE("magic") {
    auto bad = rom;
    bad[1] = 'X';
    const std::string e = test::errorOf([&] { parseRom(bad, "probe.rom"); });
    CHECK(e.find("probe.rom") == 0);
    CHECK(e.find("NDI") != std::string::npos);
  }
  SUBCASE("checksum") {
    auto bad = rom;
    bad[100] ^= 0x01;
    const std::string e = test::errorOf([&] { parseRom(bad, "probe.rom"); });
    CHECK(e.find("probe.rom") == 0);
    CHECK(e.find("checksum") != std::string::npos);
  }
  SUBCASE("marker count, with a consistent checksum") {
    for (int count : {0, 2, 21, 255}) {
      auto bad = rom;
      bad[28] = static_cast<std::uint8_t>(count);
      const std::uint16_t s = sumFrom6(bad);
      bad[4] = static_cast<std::uint8_t>(s & 0xFF);
      bad[5] = static_cast<std::uint8_t>(s >> 8);
      const std::string e = test::errorOf([&] { parseRom(bad, "probe.rom"); });
      CHECK(e.find("probe.rom") == 0);
      CHECK(e.find("markers") != std::string::npos);
    }
  }
  SUBCASE("size") {
    auto bad = rom;
    bad.resize(700);
    CHECK(test::errorOf([&] { parseRom(bad, "short.rom"); }).find("short.rom") == 0);
    bad.resize(2000);
    CHECK(test::errorOf([&] { parseRom(bad, "long.rom"); }).find("long.rom") == 0);
  }
  SUBCASE("makeRom refuses what a .rom cannot hold") {
    CarrierDefinition two{"two", {{0, 0, 0}, {1, 0, 0}}};
    CHECK(test::errorOf([&] { makeRom(two, "x"); }).find("two") != std::string::npos);
    CHECK(test::errorOf([&] { makeRom(ndi8700339(), std::string(21, 'P')); }).find("8700339") !=
          std::string::npos);
  }
}

TEST_CASE("pvwrChunks: 64-byte chunks as hhAAAA + 128 hex") {
  const auto rom = makeRom(ndi8700339(), "8700339");
  const auto chunks = pvwrChunks(0x0A, rom);
  REQUIRE(chunks.size() == 12);  // ceil(752 / 64)
  CHECK(chunks[0].rfind("0A00004E444900", 0) == 0);
  char checksum[5];
  std::snprintf(checksum, sizeof checksum, "%02X%02X", rom[4], rom[5]);
  CHECK(chunks[0].substr(14, 4) == checksum);
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    CHECK(chunks[i].size() == 134);
    char head[7];
    std::snprintf(head, sizeof head, "0A%04X", static_cast<unsigned>(64 * i));
    CHECK(chunks[i].substr(0, 6) == head);
    CHECK(chunks[i].find_first_not_of("0123456789ABCDEF") == std::string::npos);
  }
  CHECK(chunks[11].substr(6 + 2 * 48) == std::string(32, '0'));  // 752 − 704 = 48 bytes, then zeros
  CHECK(pvwrChunks(0x02, std::vector<std::uint8_t>(65, 0xFF)).size() == 2);
}
