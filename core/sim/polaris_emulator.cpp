// The emulated Polaris Spectra: the Combined API (docs/combined-api.md §2–§5) on top of the exam
// model. Behaviour a driver can rely on (and what is a choice where docs/combined-api.md is
// silent):
//
// Commands. Both forms ("CMD:args"+CRC, "CMD args", and "CMD" alone); mnemonics in any case.
// A ':' command with a bad CRC → ERROR04; an unknown mnemonic or a line that is not a command →
// ERROR01; a line over 1024 bytes → ERROR02; wrong or malformed parameters → ERROR07 (numbers out
// of range → ERROR23, user parameters: unknown ERROR34, wrong type ERROR35, out of range ERROR36,
// read-only ERROR39); TX/BX outside tracking and PHSR/PHINF in tracking → ERROR0C; tool and
// tracking commands before INIT → ERROR10. Empty lines and NUL bytes are ignored.
//   INIT: OKAY; leaves tracking and frees every port handle (tools are reloaded after INIT).
//   RESET / RESET 0 / RESET 1 and a break: reply RESET, back to 9600 baud, 20 Hz, no handles,
//   frame counter 0, INIT needed again. COMM:BDPSH: OKAY at the old rate, then baudRate() is the
//   new one (unknown codes → ERROR06).
//   VER:n (0–5), APIREV, BEEP:n, GET/SET/GETINFO (a small parameter table, '*' at the end of a
//   name matches a prefix), IRATE:n, VSEL:n, SFLIST:00–04 (03: the Spectra pyramid record).
//   PHRQ: handles are handed out from 02 upward (01 is never used, as on the system in
//   docs/combined-api.md §3.1 where 01 was taken, so a client that assumes 01 fails here too); at
//   most kMaxTools (8) at once, then ERROR2D. PVWR writes into a 1024-byte virtual SROM per handle;
//   PINIT parses it with parseRom (ERROR13 when nothing was uploaded, ERROR40 when it is not a
//   valid .rom) and matches its geometry to the exam's carriers; PENA (D/S/B), PDIS, PHF, PHSR,
//   PHINF (modes 0001–0040).
//   TSTART / TSTART:80 (zeroes the frame counter), TSTOP, TX:oooo / BX:oooo (any option bits are
//   accepted; the codec's formatters decide what each produces; 0x0004 reports "no active
//   stray" per handle, as for a passive tool; 0x0002 the markers of each tool's .rom it used,
//   BX 0x0008 the markers it saw: docs/polaris-emulator.md). GX, PSTAT, SSTAT, IRINIT, IRCHK,
//   DSTART, DSTOP: the legacy layouts ndicapi parses and the mode rules of ndicapi.h
//   (polaris_emulator_legacy.cpp); GX outside tracking → ERROR0C.
// Frame counter. Counts 60 Hz ticks of emulated time whatever the illuminator rate
// (docs/combined-api.md §4/§6, the API guide as quoted by sks: "incremented by 1 at a constant rate
// of 60 Hz"); a frame is taken every 60/rate ticks (20/30/60 Hz; 20 Hz after reset), so at 20 Hz
// consecutive frames differ by 3. It runs in every mode from a reset on, tracking or not (a
// free-running camera clock: no source ties it to tracking mode, and TSTART:80 would be pointless
// if TSTART zeroed it anyway); only TSTART:80 and a reset zero it. TX/BX/GX report the latest
// frame, so polling twice within one frame repeats the frame number and the data. A rate change
// keeps the count and continues at the new rate.
// Subject. The exam clock runs only while tracking (it does not restart with TSTART:80); each
// frame samples the exam frame nearest to its start time; at the end the exam starts over (seed +
// 1,
// + 2, …) when repeat_exam, else the last pose holds. The exam's own phantoms are switched off;
// the emulator adds Poisson phantoms at phantom_rate_hz near the distal carrier instead.
// Tools. A .rom whose inter-marker distances (and chirality) match a carrier of the exam within
// 0.5 mm is reported with the rigid transform from its marker coordinates to that carrier's
// current noisy (and distorted) markers, fit RMS as the error, port status 0x31; MISSING when
// fewer than 3 of its markers are visible or when it matches no carrier. Partially out of volume
// → port status bit 0x80; all visible markers out of volume → 0x40 and, unless the request has
// option 0x0800, MISSING.
// Strays. Markers of carriers not reported as a valid tool, plus phantoms, shuffled per frame.
// Without 0x0800 strays outside the volume are left out altogether (count included), with it
// they come with their out-of-volume flag. With no enabled tool the illuminators do not fire:
// no strays at all (docs/combined-api.md §6).
// Volume. A simple stand-in for the Spectra pyramid (docs/combined-api.md §6 gives its SFLIST
// numbers but not their meaning): −2400 ≤ z ≤ −950 mm and |x| ≤ 0.32·|z|, |y| ≤ 0.28·|z|, a pyramid
// with its apex at the sensor, about 1.54 × 1.34 m at the far face and 0.61 × 0.53 m at the near
// face (the real near face is likely wider: this errs on the small side there). The default subject
// stands inside it for every joint but the ankle, whose lowest markers reach |y| ≈ 0.30·|z|.
// Distortion. systematic_distortion_mm = A adds the smooth field A·v((p − c)/700 mm),
// c = (0, 0, −1500), v a fixed second-order polynomial with |v| ≲ 1 inside the volume: the same
// displacement for a marker every frame, varying over a carrier by a few per cent of A.
// Faults. corrupt_reply_probability: one byte of the reply is changed after its CRC was
// computed (ASCII: a printable byte that is neither CR nor a case change of a hex digit; binary:
// a byte after the 6-byte header), so every corruption is exactly one CRC error at the host's
// framer and the framing survives. line_noise_probability: 1–8 random bytes (any value, CR
// included now and then) before the reply. stall_probability: the reply is held back for
// stall_ms and released by advance()/receive() (later replies queue behind it).
// disconnect_after_s: see wantsDisconnect()/linkDropped().
// Ground truth. truth_csv: one row per newly reported frame number: frame, time_s (exam clock),
// the preset's three clinical angles (deg) and the joint rotation row-major (r11…r33).
//
// The implementation is split by feature, around the private State in polaris_emulator_state.h:
// here the public methods, State's lifecycle (construction, reset) and its device state (port
// handles, the user parameter table); polaris_emulator_commands.cpp: command parsing and the
// replies; polaris_emulator_legacy.cpp: GX, PSTAT, SSTAT and IRCHK; polaris_emulator_frames.cpp:
// the frame counter, the subject, the volume, distortion, phantoms and the TX/BX data;
// polaris_emulator_faults.cpp: replies on their way out and the faults put into them.
#include "core/sim/polaris_emulator.h"

#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/error/error.h"
#include "core/sim/polaris_emulator_state.h"

namespace romscope::sim {

bool inMeasurementVolume(const Eigen::Vector3d& p_mm) {
  const double d = -p_mm.z();
  return d >= 950.0 && d <= 2400.0 && std::abs(p_mm.x()) <= 0.32 * d &&
         std::abs(p_mm.y()) <= 0.28 * d;
}

using detail::Handle;
using detail::kFirstHandle;
using detail::kMaxHandles;
using detail::kMaxLine;
using detail::kPortEnabled;
using detail::kPortInitialised;
using detail::kPortOccupied;
using detail::modelOf;
using detail::Param;
using detail::parseHexExact;
using detail::parseInt;
using detail::versionOf;

PolarisEmulator::State::State(EmulatorConfig c)
    : config(std::move(c)),
      exam_config(config.exam),
      scene_rng(config.seed * 2654435761u + 17u),
      fault_rng(config.seed * 2246822519u + 101u),
      preset(jointPreset(config.exam.joint, config.exam.side)) {
  exam_config.phantom_probability = 0;
  exam = std::make_unique<ExamSimulator>(exam_config);
  // a calibration session brings the default pointer when none was given: PINIT can find it
  exam_config.pointer = exam->config().pointer;
  exam_config.pointer_tip_mm = exam->config().pointer_tip_mm;
  if (!config.truth_csv.empty()) {
    truth.open(config.truth_csv, std::ios::out | std::ios::trunc);
    if (!truth)
      throw Error(ErrorKind::Input, config.truth_csv, "cannot be written (the ground truth file)");
    truth << "frame,time_s";
    for (const auto& a : preset.angles) truth << ',' << a.column;
    truth << ",r11,r12,r13,r21,r22,r23,r31,r32,r33\n";
    truth.flush();
  }
  buildParams();
}

// ---- device state ---------------------------------------------------------------------------

void PolarisEmulator::State::freeHandles() {
  for (auto& h : handles) h = Handle{};
  scene.valid = false;
}

void PolarisEmulator::State::reset() {
  tracking = false;
  initialised = false;
  diagnostic = ir_initialised = false;
  baud = 9600;
  rate_index = 0;
  selected_volume = 0;
  freeHandles();
  zeroFrameCounter();
  line.clear();
  line_overflow = false;
  held.clear();
}

Handle* PolarisEmulator::State::handleAt(std::string_view hh) {
  std::uint32_t v = 0;
  if (!parseHexExact(hh, 2, &v) || v < kFirstHandle || v >= kFirstHandle + kMaxHandles)
    return nullptr;
  Handle* h = &handles[v - kFirstHandle];
  return h->allocated ? h : nullptr;
}

std::uint32_t PolarisEmulator::State::portStatus(const Handle& h) const {
  return (h.allocated ? kPortOccupied : 0) | (h.initialised ? kPortInitialised : 0) |
         (h.enabled ? kPortEnabled : 0);
}

void PolarisEmulator::State::buildParams() {
  auto ro = [](std::string name, std::string type, std::function<std::string()> get,
               std::string description) {
    Param p;
    p.name = std::move(name);
    p.type = std::move(type);
    p.get = std::move(get);
    p.description = std::move(description);
    return p;
  };
  auto constant = [&](std::string name, std::string value, std::string description) {
    return ro(
        std::move(name), "String", [value] { return value; }, std::move(description));
  };
  Param rate_p;
  rate_p.name = "Param.Tracking.Illuminator Rate";
  rate_p.type = "Int";
  rate_p.writable = true;
  rate_p.minimum = "0";
  rate_p.maximum = "2";
  rate_p.enumeration = "20Hz,30Hz,60Hz";
  rate_p.description = "Illuminator rate";
  rate_p.get = [this] { return std::to_string(rate_index); };
  rate_p.set = [this](std::string_view v) {
    const auto n = parseInt(v);
    if (!n) return 0x35;
    if (*n < 0 || *n > 2) return 0x36;
    setRate(*n);
    return 0;
  };
  params.push_back(rate_p);
  Param vol = rate_p;
  vol.name = "Param.Tracking.Selected Volume";
  vol.maximum = "1";
  vol.enumeration = "Pyramid";
  vol.description = "Characterised measurement volume";
  vol.get = [this] { return std::to_string(selected_volume); };
  vol.set = [this](std::string_view v) {
    const auto n = parseInt(v);
    if (!n) return 0x35;
    if (*n < 0 || *n > 1) return 0x36;
    selected_volume = *n;
    return 0;
  };
  params.push_back(vol);
  params.push_back(
      constant("Features.Firmware.Version", versionOf(config.firmware), "Firmware version"));
  params.push_back(constant("Features.Tools.Active Ports", "0", "Wired active tool ports"));
  params.push_back(
      constant("Features.Tools.Passive Ports", std::to_string(kMaxHandles), "Passive tool ports"));
  params.push_back(constant("Features.Tools.Wireless Ports", "0", "Wireless active tool ports"));
  params.push_back(constant("Device.Type", modelOf(config.firmware), "Device type"));
  params.push_back(constant("Device.Serial Number", config.serial_number, "Serial number"));
  params.push_back(ro(
      "Info.Status.System Mode", "String",
      [this] {
        return std::string(tracking ? "Tracking" : initialised ? "Setup" : "Initial");
      },
      "Operating mode"));
  for (const auto& [cmd, s] :
       std::initializer_list<std::pair<const char*, const char*>>{{"INIT", "4"},
                                                                  {"PINIT", "6"},
                                                                  {"RESET", "15"},
                                                                  {"TSTART", "6"},
                                                                  {"TX", "4"},
                                                                  {"BX", "4"}})
    params.push_back(constant(std::string("Info.Timeout.") + cmd, s, "Command timeout (s)"));
}

std::vector<const Param*> PolarisEmulator::State::findParams(std::string_view pattern) const {
  std::vector<const Param*> found;
  const bool prefix = !pattern.empty() && pattern.back() == '*';
  if (prefix) pattern.remove_suffix(1);
  for (const auto& p : params) {
    if (prefix ? p.name.compare(0, pattern.size(), pattern) == 0 : p.name == pattern)
      found.push_back(&p);
  }
  return found;
}

PolarisEmulator::PolarisEmulator(EmulatorConfig config)
    : state_(std::make_unique<State>(std::move(config))) {}

PolarisEmulator::~PolarisEmulator() = default;

void PolarisEmulator::receive(std::span<const std::uint8_t> bytes, double now_s,
                              std::vector<std::uint8_t>* out) {
  State& s = *state_;
  s.tick(now_s);
  s.releaseDue(now_s, out);
  for (const std::uint8_t b : bytes) {
    if (b == '\r') {
      if (s.line_overflow) {
        ++s.counters.commands;
        s.emitError(0x02, now_s, out);
      } else {
        const std::string line = std::move(s.line);
        s.processLine(line, now_s, out);
      }
      s.line.clear();
      s.line_overflow = false;
    } else if (b == 0) {
      continue;
    } else if (s.line.size() < kMaxLine) {
      s.line.push_back(static_cast<char>(b));
    } else {
      s.line_overflow = true;
    }
  }
}

void PolarisEmulator::receiveBreak(double now_s, std::vector<std::uint8_t>* out) {
  State& s = *state_;
  s.tick(now_s);
  s.reset();
  s.emitText("RESET", now_s, out);
}

void PolarisEmulator::advance(double now_s, std::vector<std::uint8_t>* out) {
  state_->tick(now_s);
  state_->releaseDue(now_s, out);
}

double PolarisEmulator::nextReleaseTime() const {
  return state_->held.empty() ? std::numeric_limits<double>::infinity()
                              : state_->held.front().release_s;
}

void PolarisEmulator::linkDropped(double now_s, double down_s) {
  State& s = *state_;
  s.tick(now_s);
  ++s.counters.disconnects;
  linkReset(now_s + down_s);
}

void PolarisEmulator::linkReset(double now_s) {
  state_->armed_at = now_s;
  state_->line.clear();
  state_->line_overflow = false;
  state_->held.clear();
}

int PolarisEmulator::baudRate() const {
  return state_->baud;
}

bool PolarisEmulator::tracking() const {
  return state_->tracking;
}

bool PolarisEmulator::wantsDisconnect(double now_s) const {
  const State& s = *state_;
  return s.config.faults.disconnect_after_s > 0 && s.tracking &&
         now_s - s.armed_at >= s.config.faults.disconnect_after_s;
}

const EmulatorCounters& PolarisEmulator::counters() const {
  return state_->counters;
}

const TrackerFrame& PolarisEmulator::lastFrame() const {
  return state_->last_frame;
}

Eigen::Vector3d PolarisEmulator::lastTruthClinicalDeg() const {
  return state_->last_truth;
}

const SimFrame& PolarisEmulator::lastSimFrame() const {
  return state_->last_sim;
}

}  // namespace romscope::sim
