#pragma once
// An ndicapi-style host for the emulator tests, written independently of romscope's codec:
// ndiCommand's framing and reply checks (CRC appended when ':' follows the mnemonic, CRC-16/ARC
// computed here), ndicapi's hex and signed-number readers, little-endian BX fields, and a host
// loading .rom tools the way ndiPVWRFromFile, PINIT and PENA do.
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/ndi/rom_file.h"
#include "core/sim/exam_model.h"
#include "core/sim/polaris_emulator.h"

namespace romscope::sim::test {

// CRC-16/ARC, bitwise (ndicapi's CalcCRC16 computes the same with a parity table)
inline std::uint16_t crc16(const std::uint8_t* p, std::size_t n) {
  std::uint16_t c = 0;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int b = 0; b < 8; ++b)
      c = (c & 1) ? static_cast<std::uint16_t>((c >> 1) ^ 0xA001) : c >> 1;
  }
  return c;
}

inline unsigned long hexToULong(const char* s, int n) {  // ndiHexToUnsignedLong: stops at a non-hex
  unsigned long r = 0;
  for (int i = 0; i < n; ++i) {
    const char c = s[i];
    int d = -1;
    if (c >= '0' && c <= '9') d = c - '0';
    if (c >= 'A' && c <= 'F') d = c - 'A' + 10;
    if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
    if (d < 0) break;
    r = (r << 4) | static_cast<unsigned long>(d);
  }
  return r;
}

inline long signedToLong(const char* s, int n) {  // ndiSignedToLong: 0 unless a sign comes first
  if (s[0] != '+' && s[0] != '-') return 0;
  long r = 0;
  for (int i = 1; i < n && s[i] >= '0' && s[i] <= '9'; ++i) r = r * 10 + (s[i] - '0');
  return s[0] == '-' ? -r : r;
}

// little-endian fields of a BX body, never read past its end
inline float f32(const std::vector<std::uint8_t>& b, std::size_t i) {
  REQUIRE(i + 4 <= b.size());
  float f;
  std::memcpy(&f, &b[i], 4);
  return f;
}
inline std::uint32_t u32(const std::vector<std::uint8_t>& b, std::size_t i) {
  REQUIRE(i + 4 <= b.size());
  return static_cast<std::uint32_t>(b[i] | (b[i + 1] << 8) | (b[i + 2] << 16)) |
         (static_cast<std::uint32_t>(b[i + 3]) << 24);
}

// An ndicapi-style host: ndiCommand's framing and reply checks, at an explicit emulated time.
struct NdiHost {
  PolarisEmulator emu;
  double t = 0;
  int error = 0;                    // like ndiGetError: 0, a device ERRORxx code, or 0x100 (CRC)
  std::vector<std::uint8_t> reply;  // without CRC (and, for text, without CR)

  NdiHost() : emu(config()) {}
  static EmulatorConfig config() {
    EmulatorConfig c;
    c.phantom_rate_hz = 0;
    return c;
  }

  std::string command(const char* fmt, ...) {
    char cmd[2048];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(cmd, sizeof cmd, fmt, args);
    va_end(args);
    std::size_t len = 0;
    while (cmd[len] >= 'A' && cmd[len] <= 'Z') ++len;
    const std::string mnemonic(cmd, len);
    std::string line = cmd;
    if (cmd[len] == ':') {
      char crc[8];
      std::snprintf(crc, sizeof crc, "%04X",
                    crc16(reinterpret_cast<const std::uint8_t*>(line.data()), line.size()));
      line += crc;
    }
    line += '\r';
    std::vector<std::uint8_t> out;
    emu.receive(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(line.data()),
                                              line.size()),
                t, &out);
    error = 0;
    reply.clear();
    if (mnemonic == "BX" && out.size() >= 8 && out[0] == 0xC4 && out[1] == 0xA5) {
      const std::size_t body = out[2] | (out[3] << 8);
      REQUIRE(out.size() == body + 8);
      CHECK(crc16(out.data(), 4) == (out[4] | (out[5] << 8)));
      if (crc16(out.data() + 6, body) != (out[6 + body] | (out[7 + body] << 8))) error = 0x100;
      reply.assign(out.begin() + 6, out.begin() + 6 + static_cast<long>(body));
      return {};
    }
    REQUIRE(out.size() >= 5);
    REQUIRE(out.back() == '\r');
    const std::size_t n = out.size() - 5;
    if (crc16(out.data(), n) != hexToULong(reinterpret_cast<const char*>(out.data() + n), 4))
      error = 0x100;
    reply.assign(out.begin(), out.begin() + static_cast<long>(n));
    std::string text(reply.begin(), reply.end());
    if (text.rfind("ERROR", 0) == 0) error = static_cast<int>(hexToULong(text.c_str() + 5, 2));
    return text;
  }

  int loadTool(const CarrierDefinition& def) {  // ndiPHRQ, ndiPVWRFromFile, PINIT, PENA
    const int ph = static_cast<int>(hexToULong(command("PHRQ:*********1****").c_str(), 2));
    REQUIRE(error == 0);
    std::vector<std::uint8_t> srom = ndi::makeRom(def, def.name);
    srom.resize(1024, 0);  // ndicapi reads at most 1 KiB and zero-fills the rest
    for (int addr = 0; addr < 1024; addr += 64) {
      char hex[129];
      for (int i = 0; i < 64; ++i)
        std::snprintf(hex + 2 * i, 3, "%02X", srom[static_cast<std::size_t>(addr + i)]);
      REQUIRE(command("PVWR:%02X%04X%.128s", ph, addr, hex) == "OKAY");
    }
    REQUIRE(command("PINIT:%02X", ph) == "OKAY");
    REQUIRE(command("PENA:%02X%c", ph, 'D') == "OKAY");
    return ph;
  }
};

inline NdiHost& trackingHost(NdiHost& h, int* ph0, int* ph1) {
  REQUIRE(h.command("INIT:") == "OKAY");
  const std::string ver = h.command("VER:%d", 4);
  CHECK(ver.find("Freeze Tag: ") != std::string::npos);
  REQUIRE(h.command("COMM:%d%03d%d", 5, 0, 0) == "OKAY");  // ndiCOMM(p, NDI_115200, NDI_8N1, 0)
  CHECK(h.emu.baudRate() == 115200);
  *ph0 = h.loadTool(ExamConfig::defaultDistalCarrier());
  *ph1 = h.loadTool(ExamConfig::defaultProximalCarrier());
  REQUIRE(h.command("TSTART:") == "OKAY");
  return h;
}

}  // namespace romscope::sim::test
