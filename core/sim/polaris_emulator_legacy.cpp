// The emulated Polaris: the legacy commands GX, PSTAT, SSTAT and IRCHK (with DSTART/DSTOP), in
// the layouts PlusToolkit/ndicapi's helpers parse (ndicapi.cxx ndiGXHelper, ndiPSTATHelper,
// ndiSSTATHelper, ndiIRCHKHelper and their getters; IGSTK's HelperForSSTAT/HelperForIRCHK read
// SSTAT and IRCHK the same way). docs/combined-api.md has no layout of its own for them.
//
// Ports. The legacy commands address ports, not handles: active ports 1–3 (none here: always
// DISABLED / UNOCCUPIED) and passive ports A–C, or A–I with reply mode 0x2000. The emulator's
// allocated port handles fill the passive ports in handle order (02 → A, 03 → B, …); a port
// without a handle is DISABLED in GX and UNOCCUPIED in PSTAT.
// GX (tracking mode only, else ERROR0C; default mode 0x0001), section by section, each ending
// in LF: 0x0001 three active transforms + 8 hex status (2 system status, then ports 3, 2, 1);
// 0x0002 three × 12 characters of tool/marker information (zeros: no active tools); 0x0004 three
// active single strays; 0x0008 three 8-hex frame numbers; then, with 0x8000, per group of three
// passive ports three transforms (51 characters, MISSING or DISABLED) + 8 hex status (system, then
// the third, second, first port of the group, 2 hex each: the TX port status' low byte), 0x0002
// (see Modes below) and 0x0008 per passive port, and 0x1000 the passive strays as
// ndiGetGXPassiveStray reads them: a signed 3-character count (at most 20), then 21 characters per
// marker; only markers inside the volume (GX has no option 0x0800), so no out-of-volume bits. PSTAT
// (any mode, default 0x0001): one LF-terminated record per port, active 1–3 then, with 0x8000,
// passive A–C (A–I with 0x2000): 0x0001 30 characters of tool information (ndicapi's getters give
// only the total: here 8 tool type, 12 manufacturer, 3 revision, 7 serial) + 2 hex port status,
// 0x0002 8 hex current test, 0x0004 20-character part number, 0x0008 2 hex accessories, 0x0010 2
// hex marker type; `UNOCCUPIED` alone for a port without a tool. SSTAT:mmmm: 2 hex per requested
// bit (0x0001 control processor, 0x0002 sensors, 0x0004 TIU), all 00: the bits are fault flags
// (ndicapi.h), and nothing is faulty here. IRCHK (default 0x0001): 0x0001 '0' (no infrared
// detected: the emulator has no infrared fault), 0x0002 the source lists "+00+00" (left, then right
// sensor: a signed 3-character count, then 6 characters per source). Modes (ndicapi.h, the only
// source; docs/polaris-emulator.md): DSTART (not in tracking: ERROR0C) enters diagnostic mode,
// DSTOP leaves it, INIT and RESET too; in diagnostic mode TSTART answers ERROR0C. IRINIT answers
// OKAY in diagnostic mode, else ERROR0C. IRCHK answers only in diagnostic mode after IRINIT, else
// ERROR0C. PSTAT and SSTAT answer ERROR0C in tracking mode. GX: 0x0002 gives per passive port 2 hex
// tool information and 10 hex marker codes, marker J first and A last (ndiGetGXMarkerInfo reads
// marker A at character 11).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/ndi/codec.h"
#include "core/sim/polaris_emulator_state.h"

namespace romscope::sim {

using detail::Handle;
using detail::hex2;
using detail::parseHexExact;
using detail::Scene;

namespace {

constexpr std::uint32_t kModeXforms = 0x0001, kModeInfo = 0x0002, kModeSingleStray = 0x0004;
constexpr std::uint32_t kModeFrame = 0x0008, kModePassive = 0x8000, kModePassiveExtra = 0x2000;
constexpr std::uint32_t kModeStrays = 0x1000;
constexpr int kMaxGxStrays = 20;  // ndiGetGXNumberOfPassiveStrays caps at 20

std::string hex8(std::uint32_t v) {
  char b[12];
  std::snprintf(b, sizeof b, "%08X", v);
  return b;
}

// sign + (width − 1) digits of value × scale, clamped to what fits
std::string signedField(double value, double scale, int width) {
  const double limit = std::pow(10.0, width - 1) - 1;
  double v = std::isfinite(value) ? std::round(value * scale) : 0;
  v = std::clamp(v, -limit, limit);
  char b[24];
  std::snprintf(b, sizeof b, "%+0*lld", width, static_cast<long long>(v));
  return b;
}

// the TX transform layout (docs/combined-api.md §4): 51 characters
std::string transformText(const TrackedTool& t) {
  std::string s;
  for (const double q : t.q) s += signedField(q, 10000, 6);
  for (const double x : t.t_mm) s += signedField(x, 100, 7);
  return s + signedField(t.error_mm, 10000, 6);
}

// printable SROM text for PSTAT (blanks before PINIT)
std::string romText(const Handle& h, std::size_t at, std::size_t len) {
  std::string s;
  for (std::size_t i = at; i < at + len; ++i) {
    const std::uint8_t b = h.initialised ? h.srom[i] : 0;
    s += b >= 0x20 && b < 0x7F ? static_cast<char>(b) : ' ';
  }
  return s;
}

// GX 0x0002 for one passive port: 2 hex tool information, then markers J … A (A last)
std::string gxToolInfo(const TrackedTool* tool) {
  if (!tool) return std::string(12, '0');
  std::string s = hex2(tool->tool_info);
  for (int i = 9; i >= 0; --i) s += "0123456789ABCDEF"[tool->markerInfo(i)];
  return s;
}

}  // namespace

const TrackedTool* PolarisEmulator::State::toolOfPort(const std::vector<const Handle*>& ports,
                                                      int i) const {
  const auto k = static_cast<std::size_t>(i);
  if (k >= ports.size()) return nullptr;
  const auto handle = static_cast<std::uint8_t>(detail::kFirstHandle + (ports[k] - handles.data()));
  for (int j = 0; j < last_frame.tool_count; ++j)
    if (last_frame.tools[static_cast<std::size_t>(j)].handle == handle)
      return &last_frame.tools[static_cast<std::size_t>(j)];
  return nullptr;
}

std::vector<const Handle*> PolarisEmulator::State::passivePorts() const {
  std::vector<const Handle*> ports;
  for (const Handle& h : handles)
    if (h.allocated) ports.push_back(&h);
  return ports;
}

std::string PolarisEmulator::State::gxReply(std::uint32_t mode) {
  const Scene& s = currentScene();
  last_frame = frameFor(s, ndi::kReplyTransforms | ndi::kReplyStrays);
  writeTruth(s);
  ++counters.frames_reported;
  const std::string frame = hex8(s.frame);
  const std::string system = hex2(last_frame.system_status);
  std::string t;
  if (mode & kModeXforms) t += "DISABLED\nDISABLED\nDISABLED\n" + system + "000000\n";
  if (mode & kModeInfo) t += std::string(36, '0') + "\n";
  if (mode & kModeSingleStray) t += "DISABLED\nDISABLED\nDISABLED\n";
  if (mode & kModeFrame) t += frame + frame + frame + "\n";
  if (!(mode & kModePassive)) return t;

  const int passive = (mode & kModePassiveExtra) ? 9 : 3;
  const auto ports = passivePorts();
  if ((mode & kModeXforms) || mode == kModePassive) {
    for (int g = 0; g < passive; g += 3) {
      std::string status;
      for (int i = g; i < g + 3; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const Handle* h = k < ports.size() ? ports[k] : nullptr;
        const auto handle =
            h ? static_cast<std::uint8_t>(detail::kFirstHandle + (h - handles.data())) : 0;
        const TrackedTool* tool = nullptr;
        for (int j = 0; j < last_frame.tool_count; ++j)
          if (h && last_frame.tools[static_cast<std::size_t>(j)].handle == handle)
            tool = &last_frame.tools[static_cast<std::size_t>(j)];
        t += tool ? (tool->valid() ? transformText(*tool) : "MISSING") : "DISABLED";
        t += '\n';
        const std::uint32_t port = tool ? tool->port_status : h ? portStatus(*h) : 0;
        status = hex2(port) + status;  // the group's last port first, its first port last
      }
      t += system + status + "\n";
    }
  }
  if (mode & kModeInfo) {
    for (int i = 0; i < passive; ++i) t += gxToolInfo(toolOfPort(ports, i));
    t += "\n";
  }
  if (mode & kModeFrame) {
    for (int i = 0; i < passive; ++i) t += frame;
    t += "\n";
  }
  if (mode & kModeStrays) {
    const int n = std::min<int>(last_frame.stray_count, kMaxGxStrays);
    char count[8];
    std::snprintf(count, sizeof count, "%+03d", n);
    t += count;
    for (int i = 0; i < n; ++i) {
      const StrayMarker& m = last_frame.strays[static_cast<std::size_t>(i)];
      t += signedField(m.x_mm, 100, 7) + signedField(m.y_mm, 100, 7) + signedField(m.z_mm, 100, 7);
    }
  }
  return t;
}

std::string PolarisEmulator::State::pstatReply(std::uint32_t mode) const {
  auto record = [&](const Handle* h) {
    if (!h) return std::string("UNOCCUPIED\n");
    std::string r;
    if (mode & 0x0001) {
      const std::string type = (h->initialised ? hex2(h->srom[15]) : std::string("00")) + "000000";
      r += type + romText(*h, 580, 12) + "000" + "0000000" + hex2(portStatus(*h));
    }
    if (mode & 0x0002) r += "00000000";
    if (mode & 0x0004) r += romText(*h, 592, 20);
    if (mode & 0x0008) r += "00";
    if (mode & 0x0010) r += h->initialised ? hex2(h->srom[655]) : std::string("00");
    return r + "\n";
  };
  std::string t = record(nullptr) + record(nullptr) + record(nullptr);  // active ports 1–3
  if (!(mode & kModePassive)) return t;
  const int passive = (mode & kModePassiveExtra) ? 9 : 3;
  const auto ports = passivePorts();
  for (int i = 0; i < passive; ++i) {
    const auto k = static_cast<std::size_t>(i);
    t += record(k < ports.size() ? ports[k] : nullptr);
  }
  return t;
}

void PolarisEmulator::State::legacyCommand(const std::string& m, std::string_view p, double now,
                                           std::vector<std::uint8_t>* out) {
  auto err = [&](int code) { emitError(code, now, out); };
  std::uint32_t mode = 0x0001;
  if (!p.empty() && !parseHexExact(p, 4, &mode)) return err(0x07);
  // the modes each answers in are the command table's (polaris_emulator_commands.cpp)
  if (m == "GX") return emitText(gxReply(mode), now, out);
  if (m == "PSTAT") return emitText(pstatReply(mode), now, out);
  if (m == "SSTAT") {
    if (p.empty()) return err(0x07);  // SSTAT has no default mode
    if (!(mode & 0x0007)) return err(0x23);
    std::string t;
    for (const std::uint32_t bit : {0x0001u, 0x0002u, 0x0004u})
      if (mode & bit) t += "00";  // control processor, sensors, TIU: no fault bit set
    return emitText(t, now, out);
  }
  if (m == "IRCHK") {
    // ndicapi.h: "only valid in diagnostic mode after an IRINIT command"
    if (!diagnostic || !ir_initialised) return err(0x0C);
    if (!(mode & 0x0003)) return err(0x23);
    std::string t;
    if (mode & 0x0001) t += "0";       // no infrared detected
    if (mode & 0x0002) t += "+00+00";  // no sources seen by the left and the right sensor
    return emitText(t, now, out);
  }
  if (!p.empty()) return err(0x07);  // IRINIT, DSTART, DSTOP take no parameters
  if (m == "IRINIT") {
    if (!diagnostic) return err(0x0C);  // ndicapi.h: IRINIT comes before IRCHK, in diagnostic mode
    ir_initialised = true;
  } else if (m == "DSTART") {
    diagnostic = true;
  } else {  // DSTOP: back to setup mode; a new DSTART needs a new IRINIT
    diagnostic = ir_initialised = false;
  }
  emitText("OKAY", now, out);
}

}  // namespace romscope::sim
