// .rom tool definition files (docs/combined-api.md §3.4; field meanings from the reverse-engineered
// layouts docs/combined-api.md cites). All multi-byte fields are little-endian.
//
// What makeRom writes, byte by byte (everything else is zero):
//   0–2 "NDI", 3 0; 4–5 checksum (16-bit sum of bytes 6…751); 8 1 (constant in NDI's files);
//   12 tool sub type 2 ("undefined"); 15 tool main type 1 ("reference": a carrier is a dynamic
//   reference frame strapped to a segment); 20 sequence number 1; 24 max marker angle 90°;
//   28 marker count; 32 minimum markers 3; 36–39 max marker error 0.75 mm (as 8700339.rom);
//   72–311 marker positions (definition order, the carrier's own coordinates, mm);
//   312–551 marker normals (all along the carrier frame's Z, docs/architecture.md §5.2);
//   552–571 firing sequence 0…n−1; 572–575 LEDs 31 (none); 576 tool-in-port diode 9;
//   580–591 manufacturer "romscope"; 592–611 part number; 612 9; 613–632 marker faces (1);
//   633–652 marker groups (1); 653 0x80 ("unique geometry"); 655 marker type 41 (passive
//   sphere); 656–667 face 1 normal (carrier Z).
#include "core/ndi/rom_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core/io/input_error.h"

namespace romscope::ndi {
namespace {

constexpr std::size_t kMaxRomBytes = 1024;  // the virtual SROM (PVWR addresses 0000–03FF)
constexpr std::size_t kMarkerCountAt = 28;
constexpr std::size_t kMarkersAt = 72;
constexpr std::size_t kNormalsAt = 312;
constexpr std::size_t kManufacturerAt = 580;
constexpr std::size_t kPartNumberAt = 592;
constexpr std::size_t kPartNumberLength = 20;
constexpr int kMaxRomMarkers = 20;

std::uint16_t checksumOf(const std::vector<std::uint8_t>& bytes) {
  std::uint16_t sum = 0;
  for (std::size_t i = 6; i < kRomSize; ++i) sum = static_cast<std::uint16_t>(sum + bytes[i]);
  return sum;
}

float readFloat(const std::vector<std::uint8_t>& bytes, std::size_t at) {
  const std::uint32_t u = static_cast<std::uint32_t>(bytes[at]) |
                          static_cast<std::uint32_t>(bytes[at + 1]) << 8 |
                          static_cast<std::uint32_t>(bytes[at + 2]) << 16 |
                          static_cast<std::uint32_t>(bytes[at + 3]) << 24;
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

void writeFloat(std::vector<std::uint8_t>* bytes, std::size_t at, double value) {
  const float f = static_cast<float>(value);
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  for (int k = 0; k < 4; ++k)
    (*bytes)[at + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(u >> (8 * k));
}

void writeVector(std::vector<std::uint8_t>* bytes, std::size_t at, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) writeFloat(bytes, at + 4 * static_cast<std::size_t>(k), v[k]);
}

void writeText(std::vector<std::uint8_t>* bytes, std::size_t at, const std::string& text) {
  std::copy(text.begin(), text.end(), bytes->begin() + static_cast<std::ptrdiff_t>(at));
}

}  // namespace

CarrierDefinition parseRom(const std::vector<std::uint8_t>& bytes, const std::string& source) {
  // A definition uploaded with PVWR arrives padded with zeros to a 64-byte (or 1024-byte) boundary;
  // the padding is not part of the file and is ignored.
  if (bytes.size() < kRomSize)
    throw InputError(source, "not an NDI tool definition: " + std::to_string(bytes.size()) +
                                 " bytes, a .rom file has " + std::to_string(kRomSize));
  if (bytes.size() > kMaxRomBytes)
    throw InputError(source, "not an NDI tool definition: " + std::to_string(bytes.size()) +
                                 " bytes, more than the " + std::to_string(kMaxRomBytes) +
                                 "-byte virtual SROM");
  if (bytes[0] != 'N' || bytes[1] != 'D' || bytes[2] != 'I' || bytes[3] != 0)
    throw InputError(source, "not an NDI tool definition: it does not start with \"NDI\"");
  const std::uint16_t stored = static_cast<std::uint16_t>(bytes[4] | bytes[5] << 8);
  const std::uint16_t computed = checksumOf(bytes);
  if (stored != computed) {
    char text[96];
    std::snprintf(text, sizeof text,
                  "tool definition checksum mismatch (stored %04X, computed %04X)", stored,
                  computed);
    throw InputError(source, text);
  }
  const int count = bytes[kMarkerCountAt];
  if (count < 3 || count > kMaxRomMarkers)
    throw InputError(source, "tool definition has " + std::to_string(count) +
                                 " markers; a tool has 3 to " + std::to_string(kMaxRomMarkers));
  CarrierDefinition def;
  const auto part = bytes.begin() + static_cast<std::ptrdiff_t>(kPartNumberAt);
  def.name.assign(part, std::find(part, part + static_cast<std::ptrdiff_t>(kPartNumberLength), 0));
  while (!def.name.empty() && def.name.back() == ' ') def.name.pop_back();
  if (def.name.empty()) def.name = source;
  for (int i = 0; i < count; ++i) {
    const std::size_t at = kMarkersAt + 12 * static_cast<std::size_t>(i);
    const Eigen::Vector3d m(readFloat(bytes, at), readFloat(bytes, at + 4),
                            readFloat(bytes, at + 8));
    if (!m.allFinite())
      throw InputError(source, "tool definition marker " + std::to_string(i + 1) +
                                   " has a non-finite coordinate");
    def.markers_mm.push_back(m);
  }
  return def;
}

CarrierDefinition loadRom(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open the tool definition file");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  return parseRom(bytes, path.string());
}

std::vector<std::uint8_t> makeRom(const CarrierDefinition& carrier,
                                  const std::string& part_number) {
  const std::string source = carrier.name.empty() ? "carrier" : "carrier \"" + carrier.name + "\"";
  const int count = static_cast<int>(carrier.markers_mm.size());
  if (count < 3 || count > kMaxRomMarkers)
    throw InputError(source, "a tool definition needs 3 to " + std::to_string(kMaxRomMarkers) +
                                 " markers, the carrier has " + std::to_string(count));
  if (part_number.size() > kPartNumberLength)
    throw InputError(source, "part number \"" + part_number + "\" is longer than " +
                                 std::to_string(kPartNumberLength) + " characters");
  for (const auto& m : carrier.markers_mm)
    if (!m.allFinite()) throw InputError(source, "a marker has a non-finite coordinate");
  const auto frame = carrierFrame(carrier.markers_mm);
  if (!frame) throw InputError(source, "the first three markers are collinear");
  const Eigen::Vector3d normal = frame->col(2);

  std::vector<std::uint8_t> rom(kRomSize, 0);
  writeText(&rom, 0, "NDI");
  rom[8] = 1;
  rom[12] = 2;  // tool sub type: undefined
  rom[15] = 1;  // tool main type: reference
  rom[20] = 1;  // sequence number
  rom[24] = 90;
  rom[kMarkerCountAt] = static_cast<std::uint8_t>(count);
  rom[32] = 3;
  writeFloat(&rom, 36, 0.75);
  for (int i = 0; i < count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    writeVector(&rom, kMarkersAt + 12 * k, carrier.markers_mm[k]);
    writeVector(&rom, kNormalsAt + 12 * k, normal);
    rom[552 + k] = static_cast<std::uint8_t>(i);  // firing sequence
    rom[613 + k] = 1;                             // face
    rom[633 + k] = 1;                             // group
  }
  std::fill(rom.begin() + 572, rom.begin() + 576, std::uint8_t{31});  // no LEDs
  rom[576] = 9;
  writeText(&rom, kManufacturerAt, "romscope");
  writeText(&rom, kPartNumberAt, part_number);
  rom[612] = 9;
  rom[653] = 0x80;  // unique geometry
  rom[655] = 41;    // passive sphere
  writeVector(&rom, 656, normal);
  const std::uint16_t sum = checksumOf(rom);
  rom[4] = static_cast<std::uint8_t>(sum & 0xFF);
  rom[5] = static_cast<std::uint8_t>(sum >> 8);
  return rom;
}

std::vector<std::string> pvwrChunks(std::uint8_t handle, const std::vector<std::uint8_t>& rom) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::vector<std::string> chunks;
  for (std::size_t address = 0; address < rom.size(); address += 64) {
    std::string chunk;
    chunk.reserve(6 + 128);
    char head[8];
    std::snprintf(head, sizeof head, "%02X%04X", handle, static_cast<unsigned>(address));
    chunk += head;
    for (std::size_t i = address; i < address + 64; ++i) {
      const std::uint8_t b = i < rom.size() ? rom[i] : 0;
      chunk += kHex[b >> 4];
      chunk += kHex[b & 0x0F];
    }
    chunks.push_back(std::move(chunk));
  }
  return chunks;
}

}  // namespace romscope::ndi
