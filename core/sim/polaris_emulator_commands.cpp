// The emulated Polaris: command parsing, the command table dispatch() reads, and the commands'
// replies (see the behaviour notes at the top of polaris_emulator.cpp); the port-handle commands
// are in polaris_emulator_ports.cpp, the legacy ones in polaris_emulator_legacy.cpp.
#include <algorithm>
#include <cstdio>
#include <functional>
#include <limits>

#include "core/ndi/codec.h"
#include "core/ndi/transport.h"
#include "core/sim/polaris_emulator_state.h"

namespace romscope::sim {

using detail::kMaxHandles;
using detail::modelOf;
using detail::Param;
using detail::parseHexExact;
using detail::parseInt;
using detail::Scene;
using detail::versionOf;

// ---- commands -------------------------------------------------------------------------------

void PolarisEmulator::State::processLine(std::string_view text, double now,
                                         std::vector<std::uint8_t>* out) {
  while (!text.empty() && (text.front() == '\n' || text.front() == ' ')) text.remove_prefix(1);
  if (text.empty()) return;
  ++counters.commands;
  const auto cmd = ndi::parseCommand(text);
  if (!cmd) {
    ++counters.unknown;
    emitError(0x01, now, out);
    return;
  }
  if (cmd->had_crc && !cmd->crc_ok) {
    ++counters.bad_crc;
    emitError(0x04, now, out);
    return;
  }
  std::string_view params_v = cmd->params;
  while (!params_v.empty() && (params_v.back() == ' ' || params_v.back() == '\n'))
    params_v.remove_suffix(1);
  dispatch(cmd->mnemonic, params_v, now, out);
}

// ---- the command table: every mnemonic once, with the modes it answers in, whether it needs INIT
// and the parameter check made before the mode's; dispatch(), the unknown-command reply and the
// INIT check all read it ------------------------------------------------------------------------

namespace {

// TSTART's one option: 80 (reset the frame counter)
bool noneOr80(std::string_view p) {
  return p.empty() || p == "80";
}

// TX, BX and the legacy commands: an optional 4-hex reply option
bool optionalHex4(std::string_view p) {
  std::uint32_t ignored = 0;
  return p.empty() || parseHexExact(p, 4, &ignored);
}

}  // namespace

const PolarisEmulator::State::Command* PolarisEmulator::State::findCommand(
    std::string_view mnemonic) {
  constexpr unsigned kAny = kSetup | kTracking | kDiagnostic;
  constexpr unsigned kNotTracking = kSetup | kDiagnostic;
  // ndicapi.h and the Combined API: PHSR, PHINF, PSTAT, SSTAT and the diagnostic commands are not
  // for tracking mode; TSTART not for diagnostic mode (DSTOP first); TX, BX, GX only in tracking
  // mode; IRCHK only in diagnostic mode (after IRINIT, which the handler checks)
  static const Command kCommands[] = {
      {"INIT", kAny, false, nullptr, &State::cmdInit},
      {"RESET", kAny, false, nullptr, &State::cmdReset},
      {"COMM", kAny, false, nullptr, &State::cmdComm},
      {"VER", kAny, false, nullptr, &State::cmdVer},
      {"APIREV", kAny, false, nullptr, &State::cmdApirev},
      {"BEEP", kAny, false, nullptr, &State::cmdBeep},
      {"GET", kAny, false, nullptr, &State::cmdGet},
      {"GETINFO", kAny, false, nullptr, &State::cmdGet},
      {"SET", kAny, false, nullptr, &State::cmdSet},
      {"IRATE", kAny, false, nullptr, &State::cmdIrate},
      {"VSEL", kAny, false, nullptr, &State::cmdVsel},
      {"SFLIST", kAny, false, nullptr, &State::cmdSflist},
      {"PHSR", kNotTracking, true, nullptr, &State::cmdPhsr},
      {"PHRQ", kAny, true, nullptr, &State::cmdPhrq},
      {"PVWR", kAny, true, nullptr, &State::cmdPvwr},
      {"PINIT", kAny, true, nullptr, &State::cmdPinit},
      {"PENA", kAny, true, nullptr, &State::cmdPena},
      {"PDIS", kAny, true, nullptr, &State::cmdPdisOrPhf},
      {"PHF", kAny, true, nullptr, &State::cmdPdisOrPhf},
      {"PHINF", kNotTracking, true, nullptr, &State::cmdPhinf},
      {"TSTART", kSetup | kTracking, true, noneOr80, &State::cmdTstart},
      {"TSTOP", kAny, true, nullptr, &State::cmdTstop},
      {"TX", kTracking, true, optionalHex4, &State::cmdTxOrBx},
      {"BX", kTracking, true, optionalHex4, &State::cmdTxOrBx},
      {"GX", kTracking, true, optionalHex4, &State::legacyCommand},
      {"PSTAT", kNotTracking, true, optionalHex4, &State::legacyCommand},
      {"SSTAT", kNotTracking, true, optionalHex4, &State::legacyCommand},
      {"IRINIT", kNotTracking, true, optionalHex4, &State::legacyCommand},
      {"IRCHK", kDiagnostic, true, optionalHex4, &State::legacyCommand},
      {"DSTART", kNotTracking, true, optionalHex4, &State::legacyCommand},
      {"DSTOP", kNotTracking, true, optionalHex4, &State::legacyCommand},
  };
  for (const Command& c : kCommands)
    if (c.mnemonic == mnemonic) return &c;
  return nullptr;
}

unsigned PolarisEmulator::State::mode() const {
  return diagnostic ? kDiagnostic : tracking ? kTracking : kSetup;
}

// Unknown → ERROR01; before INIT → ERROR10; a malformed option → ERROR07; the wrong mode →
// ERROR0C; then the command's own checks and reply.
void PolarisEmulator::State::dispatch(const std::string& m, std::string_view p, double now,
                                      std::vector<std::uint8_t>* out) {
  const Command* c = findCommand(m);
  if (!c) {
    ++counters.unknown;
    return emitError(0x01, now, out);
  }
  if (c->needs_init && !initialised) return emitError(0x10, now, out);
  if (c->syntax && !c->syntax(p)) return emitError(0x07, now, out);
  if (!(c->modes & mode())) return emitError(0x0C, now, out);
  (this->*c->handler)(m, p, now, out);
}

// ---- the commands ------------------------------------------------------------------------------

void PolarisEmulator::State::cmdInit(const std::string& /*m*/, std::string_view /*p*/, double now,
                                     std::vector<std::uint8_t>* out) {
  tracking = false;
  diagnostic = ir_initialised = false;
  initialised = true;
  freeHandles();
  return emitText("OKAY", now, out);
}

void PolarisEmulator::State::cmdReset(const std::string& /*m*/, std::string_view p, double now,
                                      std::vector<std::uint8_t>* out) {
  if (!(p.empty() || p == "0" || p == "1")) return emitError(0x07, now, out);
  reset();
  return emitText("RESET", now, out);
}

void PolarisEmulator::State::cmdComm(const std::string& /*m*/, std::string_view p, double now,
                                     std::vector<std::uint8_t>* out) {
  if (p.size() != 5) return emitError(0x07, now, out);
  const int new_baud = ndi::commBaudRate(p[0]);
  if (new_baud == 0 || (p[1] != '0' && p[1] != '1') || p[2] < '0' || p[2] > '2' ||
      (p[3] != '0' && p[3] != '1') || (p[4] != '0' && p[4] != '1'))
    return emitError(0x06, now, out);
  emitText("OKAY", now, out);  // at the old rate
  baud = new_baud;
  return;
}

void PolarisEmulator::State::cmdVer(const std::string& /*m*/, std::string_view p, double now,
                                    std::vector<std::uint8_t>* out) {
  const auto n = parseInt(p);
  if (!n || p.size() != 1) return emitError(0x07, now, out);
  if (*n > 5) return emitError(0x23, now, out);
  const std::string v = versionOf(config.firmware);
  if (*n == 5) return emitText(v.substr(0, std::min<std::size_t>(3, v.size())), now, out);
  std::string t = modelOf(config.firmware) + " Control Firmware\n";
  t += "NDI S/N: " + config.serial_number + "\n";
  if (*n == 0 || *n == 4) t += "Characterization Date: 2016-07-01\n";
  t += "Freeze Tag: " + config.firmware + "\n";
  t += "Freeze Date: 2016-07-01\n";
  t += "(C) romscope Polaris emulator, not NDI firmware\n";
  return emitText(t, now, out);
}

void PolarisEmulator::State::cmdApirev(const std::string& /*m*/, std::string_view /*p*/, double now,
                                       std::vector<std::uint8_t>* out) {
  return emitText("G.001.005", now, out);
}

void PolarisEmulator::State::cmdBeep(const std::string& /*m*/, std::string_view p, double now,
                                     std::vector<std::uint8_t>* out) {
  const auto n = parseInt(p);
  if (!n || p.size() != 1) return emitError(0x07, now, out);
  if (*n < 1 || *n > 9) return emitError(0x23, now, out);
  return emitText("1", now, out);
}

void PolarisEmulator::State::cmdGet(const std::string& m, std::string_view p, double now,
                                    std::vector<std::uint8_t>* out) {
  if (p.empty()) return emitError(0x07, now, out);
  const auto found = findParams(p);
  if (found.empty()) return emitError(0x34, now, out);
  std::string t;
  for (const Param* q : found) {
    if (!t.empty()) t += '\n';
    t += q->name + "=" + q->get();
    if (m == "GETINFO")
      t += ";" + q->type + ";" + (q->writable ? "ReadWrite" : "ReadOnly") + ";" + q->minimum + ";" +
           q->maximum + ";" + q->enumeration + ";" + q->description;
  }
  return emitText(t, now, out);
}

void PolarisEmulator::State::cmdSet(const std::string& /*m*/, std::string_view p, double now,
                                    std::vector<std::uint8_t>* out) {
  const auto eq = p.find('=');
  if (eq == std::string_view::npos) return emitError(0x07, now, out);
  const auto found = findParams(p.substr(0, eq));
  if (found.size() != 1) return emitError(0x34, now, out);
  if (!found[0]->writable) return emitError(0x39, now, out);
  const int code = found[0]->set(p.substr(eq + 1));
  return code ? emitError(code, now, out) : emitText("OKAY", now, out);
}

void PolarisEmulator::State::cmdIrate(const std::string& /*m*/, std::string_view p, double now,
                                      std::vector<std::uint8_t>* out) {
  const auto n = parseInt(p);
  if (!n || p.size() != 1) return emitError(0x07, now, out);
  if (*n > 2) return emitError(0x23, now, out);
  setRate(*n);
  return emitText("OKAY", now, out);
}

void PolarisEmulator::State::cmdVsel(const std::string& /*m*/, std::string_view p, double now,
                                     std::vector<std::uint8_t>* out) {
  const auto n = parseInt(p);
  if (!n || p.size() != 1) return emitError(0x07, now, out);
  if (*n > 1) return emitError(0x23, now, out);
  selected_volume = *n;
  return emitText("OKAY", now, out);
}

void PolarisEmulator::State::cmdSflist(const std::string& /*m*/, std::string_view p, double now,
                                       std::vector<std::uint8_t>* out) {
  std::uint32_t what = 0;
  if (!parseHexExact(p, 2, &what)) return emitError(0x07, now, out);
  switch (what) {
    case 0x00:
      return emitText("00000002", now, out);  // passive ports
    case 0x01:
      return emitText("0", now, out);
    case 0x02:
      return emitText(std::to_string(kMaxHandles), now, out);
    case 0x03: {
      // one volume: shape 5 (pyramid), ten values (mm × 100), then wavelength information
      // (3 characters, a guess: the sources do not describe them)
      std::string t = "15";
      for (double v : {-2400.00, -1532.00, -950.00, 572.00, 398.00, 569.46, 243.03, 297.73, 9999.99,
                       9999.99}) {
        char b[16];
        std::snprintf(b, sizeof b, "%+07ld", std::lround(v * 100));
        t += b;
      }
      return emitText(t + "011", now, out);
    }
    case 0x04:
      return emitText("00", now, out);
    default:
      return emitError(0x23, now, out);
  }
}

void PolarisEmulator::State::cmdTstart(const std::string& /*m*/, std::string_view p, double now,
                                       std::vector<std::uint8_t>* out) {
  if (!p.empty() && p != "80") return emitError(0x07, now, out);
  if (!tracking) armed_at = now;
  tracking = true;
  if (p == "80") zeroFrameCounter();
  return emitText("OKAY", now, out);
}

void PolarisEmulator::State::cmdTstop(const std::string& /*m*/, std::string_view p, double now,
                                      std::vector<std::uint8_t>* out) {
  if (!p.empty()) return emitError(0x07, now, out);
  tracking = false;
  return emitText("OKAY", now, out);
}

void PolarisEmulator::State::cmdTxOrBx(const std::string& m, std::string_view p, double now,
                                       std::vector<std::uint8_t>* out) {
  std::uint32_t options = ndi::kReplyTransforms;
  if (!p.empty() && !parseHexExact(p, 4, &options)) return emitError(0x07, now, out);
  const Scene& s = currentScene();
  last_frame = frameFor(s, static_cast<std::uint16_t>(options));
  writeTruth(s);
  ++counters.frames_reported;
  if (m == "TX") {
    const std::string r = ndi::formatTx(last_frame, static_cast<std::uint16_t>(options));
    return emit(std::vector<std::uint8_t>(r.begin(), r.end()), now, out);
  }
  const auto markers =
      (options & ndi::kReplyToolMarkers) ? toolMarkersFor(s) : std::vector<ndi::ToolMarkers>{};
  std::vector<std::uint8_t> bx =
      ndi::formatBx(last_frame, static_cast<std::uint16_t>(options), markers);
  if (config.faults.broken_bx) bx.back() ^= 0x5A;  // the body CRC's high byte: never valid
  return emit(std::move(bx), now, out);
}

}  // namespace romscope::sim
