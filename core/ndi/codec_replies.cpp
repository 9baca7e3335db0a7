// Short ASCII replies (docs/combined-api.md §3.2, §3.6): OKAY, RESET, ERRORxx, WARNING[xx], VER,
// GET, PHSR, PHRQ; and the ASCII reply formatter.
#include <cstdio>

#include "core/ndi/codec.h"
#include "core/ndi/crc.h"

namespace romscope::ndi {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

// Calls f(line) for each LF-separated line that is not empty.
template <class F>
void forEachLine(std::string_view text, F&& f) {
  while (!text.empty()) {
    const std::size_t lf = text.find('\n');
    const std::string_view line = text.substr(0, lf);
    if (!trim(line).empty()) f(line);
    if (lf == std::string_view::npos) break;
    text.remove_prefix(lf + 1);
  }
}

bool startsWith(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.substr(0, prefix.size()) == prefix;
}

struct ErrorText {
  std::uint8_t code;
  const char* text;
};

// docs/combined-api.md §3.6 (ndicapi.h), paraphrased
constexpr ErrorText kErrors[] = {
    {0x01, "invalid command"},
    {0x02, "command too long"},
    {0x03, "command too short"},
    {0x04, "invalid CRC in the command"},
    {0x05, "command timed out inside the device"},
    {0x06, "new communication parameters failed"},
    {0x07, "wrong number of command parameters"},
    {0x08, "invalid port handle"},
    {0x09, "invalid mode or priority"},
    {0x0A, "invalid LED"},
    {0x0B, "invalid LED state"},
    {0x0C, "command invalid in the current mode"},
    {0x0D, "no tool is assigned to that port handle"},
    {0x0E, "port handle not initialised"},
    {0x0F, "port handle not enabled"},
    {0x10, "system not initialised"},
    {0x11, "cannot stop tracking"},
    {0x12, "cannot start tracking"},
    {0x13, "cannot initialise the tool"},
    {0x14, "invalid sensor characterisation parameters"},
    {0x15, "cannot initialise the system"},
    {0x16, "cannot start diagnostic mode"},
    {0x17, "cannot stop diagnostic mode"},
    {0x19, "cannot read the firmware version"},
    {0x1A, "internal system error"},
    {0x1C, "cannot set marker firing"},
    {0x1E, "SROM read failed"},
    {0x1F, "SROM write failed"},
    {0x21, "tool current test failed"},
    {0x22, "enabled tools are not supported by the selected volume"},
    {0x23, "command parameter out of range"},
    {0x24, "no parameters for this volume"},
    {0x25, "cannot determine the system features"},
    {0x28, "too many tools or tool type not supported"},
    {0x2A, "memory (heap) full"},
    {0x2B, "port handle not allocated"},
    {0x2C, "port handle became unoccupied"},
    {0x2D, "all port handles are allocated"},
    {0x2E, "incompatible firmware versions"},
    {0x2F, "invalid port description"},
    {0x30, "port already has a handle"},
    {0x32, "operation invalid for this device"},
    {0x33, "feature not available"},
    {0x34, "user parameter does not exist"},
    {0x35, "wrong value type for the user parameter"},
    {0x36, "user parameter value out of range"},
    {0x37, "user parameter index out of range"},
    {0x38, "user parameter has the wrong size"},
    {0x39, "permission denied"},
    {0x3B, "file not found"},
    {0x3C, "file write error"},
    {0x3D, "file read error"},
    {0x40, "tool definition file error (CRC or format)"},
    {0x41, "tool characteristics not supported"},
    {0x42, "device not present"},
    {0xF1, "too much environmental infrared"},
    {0xF4, "flash erase failed"},
    {0xF5, "flash write failed"},
    {0xF6, "flash read failed"},
};

}  // namespace

bool parseHex(std::string_view digits, std::uint32_t* value) {
  if (digits.empty() || digits.size() > 8) return false;
  std::uint32_t v = 0;
  for (const char c : digits) {
    std::uint32_t d;
    if (c >= '0' && c <= '9') {
      d = static_cast<std::uint32_t>(c - '0');
    } else if (c >= 'A' && c <= 'F') {
      d = static_cast<std::uint32_t>(c - 'A' + 10);
    } else if (c >= 'a' && c <= 'f') {
      d = static_cast<std::uint32_t>(c - 'a' + 10);
    } else {
      return false;
    }
    v = (v << 4) | d;
  }
  if (value) *value = v;
  return true;
}

bool isOkay(std::string_view text) {
  return text == "OKAY";
}
bool isReset(std::string_view text) {
  return text == "RESET";
}

std::optional<std::uint8_t> parseError(std::string_view text) {
  std::uint32_t code = 0;
  if (text.size() != 7 || !startsWith(text, "ERROR") || !parseHex(text.substr(5), &code)) {
    return std::nullopt;
  }
  return static_cast<std::uint8_t>(code);
}

std::optional<int> parseWarning(std::string_view text) {
  if (text == "WARNING") return -1;
  std::uint32_t code = 0;
  if (text.size() == 9 && startsWith(text, "WARNING") && parseHex(text.substr(7), &code)) {
    return static_cast<int>(code);
  }
  return std::nullopt;
}

std::string errorDescription(std::uint8_t code) {
  for (const ErrorText& e : kErrors) {
    if (e.code == code) return e.text;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "unknown error code 0x%02X", static_cast<unsigned>(code));
  return buf;
}

VersionInfo parseVersion(std::string_view text) {
  VersionInfo info;
  forEachLine(text, [&](std::string_view line) {
    line = trim(line);
    info.lines.emplace_back(line);
    if (info.firmware.empty()) info.firmware.assign(line);
    if (startsWith(line, "NDI S/N:")) info.serial.assign(trim(line.substr(8)));
    if (startsWith(line, "Freeze Tag:")) info.freeze_tag.assign(trim(line.substr(11)));
  });
  return info;
}

std::vector<std::pair<std::string, std::string>> parseGet(std::string_view text) {
  std::vector<std::pair<std::string, std::string>> out;
  forEachLine(text, [&](std::string_view line) {
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) {
      out.emplace_back(std::string(trim(line)), std::string());
    } else {
      out.emplace_back(std::string(trim(line.substr(0, eq))), std::string(line.substr(eq + 1)));
    }
  });
  return out;
}

std::optional<std::vector<HandleStatus>> parsePhsr(std::string_view text) {
  while (!text.empty() && text.back() == '\n') text.remove_suffix(1);
  std::uint32_t count = 0;
  if (text.size() < 2 || !parseHex(text.substr(0, 2), &count)) return std::nullopt;
  if (text.size() != 2 + 5 * static_cast<std::size_t>(count)) return std::nullopt;
  std::vector<HandleStatus> out;
  out.reserve(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::string_view rec = text.substr(2 + 5 * static_cast<std::size_t>(i), 5);
    std::uint32_t handle = 0, status = 0;
    if (!parseHex(rec.substr(0, 2), &handle) || !parseHex(rec.substr(2, 3), &status)) {
      return std::nullopt;
    }
    out.push_back({static_cast<std::uint8_t>(handle), static_cast<std::uint16_t>(status)});
  }
  return out;
}

std::optional<std::uint8_t> parsePhrq(std::string_view text) {
  std::uint32_t handle = 0;
  if (text.size() != 2 || !parseHex(text, &handle)) return std::nullopt;
  return static_cast<std::uint8_t>(handle);
}

std::string formatAsciiReply(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 5);
  out.append(text);
  out.append(crcHex(crc16(text)));
  out.push_back('\r');
  return out;
}

}  // namespace romscope::ndi
