// Private to the Polaris emulator (polaris_emulator*.cpp): PolarisEmulator::State, the emulated
// device, and what its pieces share. Not for other code: include polaris_emulator.h instead.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/rigid_fit.h"
#include "core/ndi/codec.h"
#include "core/sim/exam_model.h"
#include "core/sim/polaris_emulator.h"
#include "core/tracking/tracker_frame.h"

namespace romscope::sim {
namespace detail {

constexpr int kMaxHandles = kMaxTools;
constexpr std::uint8_t kFirstHandle = 0x02;
constexpr std::size_t kSromBytes = 1024;
constexpr std::size_t kMaxLine = 1024;
constexpr double kRatesHz[3] = {20.0, 30.0, 60.0};
constexpr int kTicksPerFrame[3] = {3, 2, 1};  // 60 Hz frame-counter ticks per frame
constexpr double kMatchToleranceMm = 0.5;
constexpr std::uint32_t kPortOccupied = 0x01, kPortInitialised = 0x10, kPortEnabled = 0x20;
constexpr std::uint32_t kPortOutOfVolume = 0x40, kPortPartlyOutOfVolume = 0x80;

inline std::string hex2(unsigned v) {
  char b[8];
  std::snprintf(b, sizeof b, "%02X", v & 0xFFu);
  return b;
}

inline bool parseHexExact(std::string_view s, std::size_t digits, std::uint32_t* v) {
  return s.size() == digits && ndi::parseHex(s, v);
}

inline std::optional<int> parseInt(std::string_view s) {
  if (s.empty() || s.size() > 9) return std::nullopt;
  int v = 0;
  std::size_t i = 0;
  const bool neg = s[0] == '-';
  if (neg || s[0] == '+') ++i;
  if (i == s.size()) return std::nullopt;
  for (; i < s.size(); ++i) {
    if (s[i] < '0' || s[i] > '9') return std::nullopt;
    v = v * 10 + (s[i] - '0');
  }
  return neg ? -v : v;
}

// The model name and version out of a freeze tag such as "Polaris Spectra Rev 007.000".
inline std::string modelOf(const std::string& firmware) {
  const auto at = firmware.find(" Rev");
  return at == std::string::npos ? firmware : firmware.substr(0, at);
}
inline std::string versionOf(const std::string& firmware) {
  const auto at = firmware.find("Rev ");
  return at == std::string::npos ? "000.000" : firmware.substr(at + 4);
}

struct Handle {
  bool allocated = false;
  std::vector<std::uint8_t> srom;
  std::size_t written_end = 0;  // one past the highest byte written by PVWR
  bool initialised = false;
  bool enabled = false;
  char priority = 'D';
  CarrierDefinition def;
  int carrier = -1;      // matched exam carrier (kProximalCarrier/kDistalCarrier/…), −1 none
  std::vector<int> map;  // rom marker j → carrier marker map[j]
};

// One marker of a tool's .rom in this frame: seen or not, where, inside the volume or not.
struct ToolMarkerScene {
  bool seen = false;
  bool out_of_volume = false;
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
};

struct ToolScene {
  std::uint8_t handle = 0;
  bool found = false;
  int visible_out = 0, visible = 0;  // out of volume / all visible markers used in the fit
  RigidFit fit;
  std::vector<ToolMarkerScene> markers;  // the .rom's markers A, B, … (empty: no carrier)
};

struct Scene {
  bool valid = false;
  std::uint32_t frame = 0;
  double time_s = 0;
  std::vector<ToolScene> tools;
  std::vector<StrayMarker> strays;  // all of them, out-of-volume flag set
};

struct Held {
  double release_s;
  std::vector<std::uint8_t> bytes;
};

// A user parameter (GET/SET/GETINFO).
struct Param {
  std::string name, type, description, minimum, maximum, enumeration;
  bool writable = false;
  std::function<std::string()> get;
  std::function<int(std::string_view)> set;  // → 0 OK or an error code
};

// GX, PSTAT, SSTAT, IRINIT, IRCHK, DSTART, DSTOP

}  // namespace detail

struct PolarisEmulator::State {
  EmulatorConfig config;
  ExamConfig exam_config;  // config.exam with the exam's own phantoms off
  std::unique_ptr<ExamSimulator> exam;
  int exam_round = 0;
  double exam_round_start = 0;  // exam clock at the start of this round
  SimFrame sim;
  double sim_time = 0;  // sim's time on the exam clock (exam_round_start + sim.time_s)
  bool sim_valid = false;
  std::mt19937 scene_rng, fault_rng;
  JointPreset preset;

  EmulatorCounters counters;
  std::string line;
  bool line_overflow = false;
  int baud = 9600;
  bool initialised = false, tracking = false;
  // diagnostic mode (DSTART … DSTOP) and whether IRINIT ran in it (IRCHK needs both)
  bool diagnostic = false, ir_initialised = false;
  int rate_index = 0;
  int selected_volume = 0;
  std::array<detail::Handle, detail::kMaxHandles> handles;
  bool have_now = false;
  double last_now = 0;
  double device_time = 0;  // emulated seconds since the first call (the frame counter's clock)
  double track_time = 0;   // emulated seconds spent tracking (the exam clock)
  std::uint32_t frame_base = 0;
  double frame_t0 = 0;
  double armed_at = 0;
  detail::Scene scene;
  TrackerFrame last_frame;
  Eigen::Vector3d last_truth = Eigen::Vector3d::Zero();
  SimFrame last_sim;
  bool truth_written_any = false;
  std::uint32_t truth_frame = 0;
  std::ofstream truth;
  std::deque<detail::Held> held;
  std::vector<detail::Param> params;

  explicit State(EmulatorConfig c);

  // ---- time, frame counter, subject (polaris_emulator_frames.cpp) -----------------------------

  double rate() const { return detail::kRatesHz[rate_index]; }
  int ticksPerFrame() const { return detail::kTicksPerFrame[rate_index]; }

  void tick(double now);
  std::uint64_t illumination() const;  // frames taken since frame_t0
  std::uint32_t frameNumber() const;
  void setRate(int index);
  void zeroFrameCounter();
  // The exam frame nearest to exam time t (monotonic in practice).
  void sampleExam(double t);
  bool anyToolEnabled() const;
  const detail::Scene& currentScene();
  TrackerFrame frameFor(const detail::Scene& s, std::uint16_t options) const;
  // BX option 0x0008: each tool's seen markers in .rom order, out-of-volume ones flagged.
  std::vector<ndi::ToolMarkers> toolMarkersFor(const detail::Scene& s) const;
  void writeTruth(const detail::Scene& s);

  // ---- replies and faults (polaris_emulator_faults.cpp) ---------------------------------------

  void releaseDue(double now, std::vector<std::uint8_t>* out);
  bool chance(double p);
  void corrupt(std::vector<std::uint8_t>* r);
  void emit(std::vector<std::uint8_t> reply, double now, std::vector<std::uint8_t>* out);
  void emitText(const std::string& text, double now, std::vector<std::uint8_t>* out);
  void emitError(int code, double now, std::vector<std::uint8_t>* out);

  // ---- device state (polaris_emulator.cpp) ----------------------------------------------------

  void freeHandles();
  void reset();
  detail::Handle* handleAt(std::string_view hh);
  std::uint32_t portStatus(const detail::Handle& h) const;
  void buildParams();
  std::vector<const detail::Param*> findParams(std::string_view pattern) const;

  // ---- commands (polaris_emulator_commands.cpp) -----------------------------------------------

  void processLine(std::string_view text, double now, std::vector<std::uint8_t>* out);
  // The modes a command may answer in (Command::modes); mode() is the one the device is in.
  enum Mode : unsigned { kSetup = 1, kTracking = 2, kDiagnostic = 4 };
  unsigned mode() const;
  using Handler = void (State::*)(const std::string& m, std::string_view p, double now,
                                  std::vector<std::uint8_t>* out);
  struct Command {
    std::string_view mnemonic;
    unsigned modes = 0;                            // Mode bits it answers in; ERROR0C in the others
    bool needs_init = false;                       // ERROR10 before INIT
    bool (*syntax)(std::string_view p) = nullptr;  // checked before the mode (ERROR07); may be null
    Handler handler = nullptr;
  };
  // the command table's entry for a mnemonic; null when the device does not know it
  static const Command* findCommand(std::string_view mnemonic);
  void dispatch(const std::string& m, std::string_view p, double now,
                std::vector<std::uint8_t>* out);
  // the handlers, one per command (or pair): called by dispatch() once the table's checks passed
  void cmdInit(const std::string& m, std::string_view p, double now,
               std::vector<std::uint8_t>* out);
  void cmdReset(const std::string& m, std::string_view p, double now,
                std::vector<std::uint8_t>* out);
  void cmdComm(const std::string& m, std::string_view p, double now,
               std::vector<std::uint8_t>* out);
  void cmdVer(const std::string& m, std::string_view p, double now, std::vector<std::uint8_t>* out);
  void cmdApirev(const std::string& m, std::string_view p, double now,
                 std::vector<std::uint8_t>* out);
  void cmdBeep(const std::string& m, std::string_view p, double now,
               std::vector<std::uint8_t>* out);
  void cmdGet(const std::string& m, std::string_view p, double now, std::vector<std::uint8_t>* out);
  void cmdSet(const std::string& m, std::string_view p, double now, std::vector<std::uint8_t>* out);
  void cmdIrate(const std::string& m, std::string_view p, double now,
                std::vector<std::uint8_t>* out);
  void cmdVsel(const std::string& m, std::string_view p, double now,
               std::vector<std::uint8_t>* out);
  void cmdSflist(const std::string& m, std::string_view p, double now,
                 std::vector<std::uint8_t>* out);
  void cmdPhsr(const std::string& m, std::string_view p, double now,
               std::vector<std::uint8_t>* out);
  void cmdPhrq(const std::string& m, std::string_view p, double now,
               std::vector<std::uint8_t>* out);
  void cmdPvwr(const std::string& m, std::string_view p, double now,
               std::vector<std::uint8_t>* out);
  void cmdPinit(const std::string& m, std::string_view p, double now,
                std::vector<std::uint8_t>* out);
  void cmdPena(const std::string& m, std::string_view p, double now,
               std::vector<std::uint8_t>* out);
  void cmdPdisOrPhf(const std::string& m, std::string_view p, double now,
                    std::vector<std::uint8_t>* out);
  void cmdPhinf(const std::string& m, std::string_view p, double now,
                std::vector<std::uint8_t>* out);
  void cmdTstart(const std::string& m, std::string_view p, double now,
                 std::vector<std::uint8_t>* out);
  void cmdTstop(const std::string& m, std::string_view p, double now,
                std::vector<std::uint8_t>* out);
  void cmdTxOrBx(const std::string& m, std::string_view p, double now,
                 std::vector<std::uint8_t>* out);
  // ---- legacy commands GX, PSTAT, SSTAT, IRCHK, DSTART, DSTOP (polaris_emulator_legacy.cpp) --

  void legacyCommand(const std::string& m, std::string_view p, double now,
                     std::vector<std::uint8_t>* out);
  std::vector<const detail::Handle*> passivePorts() const;  // allocated handles → ports A, B, …
  std::string gxReply(std::uint32_t mode);
  // the tool last reported for passive port i (ports from passivePorts()), null when none
  const TrackedTool* toolOfPort(const std::vector<const detail::Handle*>& ports, int i) const;
  std::string pstatReply(std::uint32_t mode) const;
};

}  // namespace romscope::sim
