// The emulated Polaris Spectra: the Combined API (ndi-combined-api.md §2–§5) on top of the exam
// model. Behaviour a driver can rely on (and what is a choice where the fact sheet is silent):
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
//   PHRQ: handles are handed out from 02 upward (01 is never used, as on the system in the fact
//   sheet's §3.1 where 01 was taken, so a client that assumes 01 fails here too); at most
//   kMaxTools (8) at once, then ERROR2D. PVWR writes into a 1024-byte virtual SROM per handle;
//   PINIT parses it with parseRom (ERROR13 when nothing was uploaded, ERROR40 when it is not a
//   valid .rom) and matches its geometry to the exam's carriers; PENA (D/S/B), PDIS, PHF, PHSR,
//   PHINF (modes 0001–0040).
//   TSTART / TSTART:80 (zeroes the frame counter), TSTOP, TX:oooo / BX:oooo (any option bits are
//   accepted; the codec's formatters decide what each produces).
// Frame counter. Advances at the illuminator rate (20/30/60 Hz; 20 Hz after reset) in emulated
// time, only while tracking; TX/BX report the latest frame, so polling twice within one frame
// repeats the frame number and the data. A rate change keeps the count and continues at the new
// rate.
// Subject. The exam clock runs while tracking (it does not restart with TSTART:80); each frame
// samples the exam frame nearest to its start time; at the end the exam starts over (seed + 1,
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
// no strays at all (fact sheet §6).
// Volume. A simple stand-in for the Spectra pyramid (the fact sheet's §6 gives its SFLIST numbers
// but not their meaning): −2400 ≤ z ≤ −950 mm and |x| ≤ 0.32·|z|, |y| ≤ 0.28·|z|, a pyramid with
// its apex at the sensor, about 1.54 × 1.34 m at the far face and 0.61 × 0.53 m at the near face
// (the real near face is likely wider: this errs on the small side there). The default subject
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
#include "core/sim/polaris_emulator.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <functional>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

#include "core/geometry/rigid_fit.h"
#include "core/io/input_error.h"
#include "core/ndi/codec.h"
#include "core/ndi/rom_file.h"
#include "core/ndi/transport.h"

namespace romscope::sim {
namespace {

constexpr int kMaxHandles = kMaxTools;
constexpr std::uint8_t kFirstHandle = 0x02;
constexpr std::size_t kSromBytes = 1024;
constexpr std::size_t kMaxLine = 1024;
constexpr double kRatesHz[3] = {20.0, 30.0, 60.0};
constexpr double kMatchToleranceMm = 0.5;
constexpr std::uint32_t kPortOccupied = 0x01, kPortInitialised = 0x10, kPortEnabled = 0x20;
constexpr std::uint32_t kPortOutOfVolume = 0x40, kPortPartlyOutOfVolume = 0x80;

// Spectra pyramid stand-in (see the file comment).
bool inVolume(const Eigen::Vector3d& p) {
  const double d = -p.z();
  return d >= 950.0 && d <= 2400.0 && std::abs(p.x()) <= 0.32 * d && std::abs(p.y()) <= 0.28 * d;
}

Eigen::Vector3d distortion(const Eigen::Vector3d& p, double amplitude_mm) {
  if (amplitude_mm == 0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d u = (p - Eigen::Vector3d(0, 0, -1500)) / 700.0;
  const Eigen::Vector3d v(0.5 * u.x() * u.z() + 0.3 * u.y() * u.y() - 0.2 + 0.2 * u.x(),
                          0.4 * u.x() * u.y() + 0.3 * u.z() + 0.1,
                          0.3 * u.x() * u.x() - 0.3 * u.y() * u.z() + 0.2 * u.z() * u.z() - 0.1);
  return amplitude_mm * v;
}

StrayMarker strayAt(const Eigen::Vector3d& p) {
  using T = decltype(StrayMarker::x_mm);
  StrayMarker m;
  m.x_mm = static_cast<T>(p.x());
  m.y_mm = static_cast<T>(p.y());
  m.z_mm = static_cast<T>(p.z());
  m.out_of_volume = !inVolume(p);
  return m;
}

std::string hex2(unsigned v) {
  char b[8];
  std::snprintf(b, sizeof b, "%02X", v & 0xFFu);
  return b;
}

bool parseHexExact(std::string_view s, std::size_t digits, std::uint32_t* v) {
  return s.size() == digits && ndi::parseHex(s, v);
}

std::optional<int> parseInt(std::string_view s) {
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
std::string modelOf(const std::string& firmware) {
  const auto at = firmware.find(" Rev");
  return at == std::string::npos ? firmware : firmware.substr(0, at);
}
std::string versionOf(const std::string& firmware) {
  const auto at = firmware.find("Rev ");
  return at == std::string::npos ? "000.000" : firmware.substr(at + 4);
}

// Finds the correspondence rom marker j → carrier marker map[j] under which the two geometries
// agree (pairwise distances, then a rigid fit, so a mirror image does not match). Returns the
// fit RMS of the best correspondence, or +inf.
double matchGeometry(const std::vector<Eigen::Vector3d>& rom,
                     const std::vector<Eigen::Vector3d>& carrier, std::vector<int>* best_map) {
  const std::size_t n = rom.size();
  double best = std::numeric_limits<double>::infinity();
  if (n != carrier.size() || n < 3 || n > static_cast<std::size_t>(kMaxCarrierMarkers)) return best;
  std::vector<int> map(n, -1);
  std::vector<bool> used(n, false);
  std::function<void(std::size_t)> assign = [&](std::size_t j) {
    if (j == n) {
      std::vector<Eigen::Vector3d> target;
      for (std::size_t k = 0; k < n; ++k)
        target.push_back(carrier[static_cast<std::size_t>(map[k])]);
      const RigidFit fit = fitRigidClosedForm(rom, target, {}, false);
      if (fit.ok && fit.rms_mm < best && fit.rms_mm < kMatchToleranceMm) {
        best = fit.rms_mm;
        *best_map = map;
      }
      return;
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (used[k]) continue;
      bool fits = true;
      for (std::size_t i = 0; i < j && fits; ++i) {
        const double dr = (rom[j] - rom[i]).norm();
        const double dc = (carrier[k] - carrier[static_cast<std::size_t>(map[i])]).norm();
        fits = std::abs(dr - dc) <= kMatchToleranceMm;
      }
      if (!fits) continue;
      used[k] = true;
      map[j] = static_cast<int>(k);
      assign(j + 1);
      used[k] = false;
    }
  };
  assign(0);
  return best;
}

struct Handle {
  bool allocated = false;
  std::vector<std::uint8_t> srom;
  std::size_t written_end = 0;  // one past the highest byte written by PVWR
  bool initialised = false;
  bool enabled = false;
  char priority = 'D';
  CarrierDefinition def;
  int carrier = -1;      // matched exam carrier (kProximalCarrier/kDistalCarrier), −1 none
  std::vector<int> map;  // rom marker j → carrier marker map[j]
};

struct ToolScene {
  std::uint8_t handle = 0;
  bool found = false;
  int visible_out = 0, visible = 0;  // out of volume / all visible markers used in the fit
  RigidFit fit;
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

}  // namespace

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
  int rate_index = 0;
  int selected_volume = 0;
  std::array<Handle, kMaxHandles> handles;
  bool have_now = false;
  double last_now = 0;
  double track_time = 0;  // emulated seconds spent tracking
  std::uint32_t frame_base = 0;
  double frame_t0 = 0;
  double armed_at = 0;
  Scene scene;
  TrackerFrame last_frame;
  Eigen::Vector3d last_truth = Eigen::Vector3d::Zero();
  SimFrame last_sim;
  bool truth_written_any = false;
  std::uint32_t truth_frame = 0;
  std::ofstream truth;
  std::deque<Held> held;
  std::vector<Param> params;

  explicit State(EmulatorConfig c)
      : config(std::move(c)),
        exam_config(config.exam),
        scene_rng(config.seed * 2654435761u + 17u),
        fault_rng(config.seed * 2246822519u + 101u),
        preset(jointPreset(config.exam.joint, config.exam.side)) {
    exam_config.phantom_probability = 0;
    exam = std::make_unique<ExamSimulator>(exam_config);
    if (!config.truth_csv.empty()) {
      truth.open(config.truth_csv, std::ios::out | std::ios::trunc);
      if (!truth)
        throw std::runtime_error("cannot write the ground truth file " + config.truth_csv);
      truth << "frame,time_s";
      for (const auto& a : preset.angles) truth << ',' << a.column;
      truth << ",r11,r12,r13,r21,r22,r23,r31,r32,r33\n";
      truth.flush();
    }
    buildParams();
  }

  // ---- time, frame counter, subject -----------------------------------------------------------

  double rate() const { return kRatesHz[rate_index]; }

  void tick(double now) {
    if (!have_now) {
      have_now = true;
      last_now = now;
    }
    const double dt = std::max(0.0, now - last_now);
    if (tracking) track_time += dt;
    last_now = std::max(last_now, now);
  }

  std::uint32_t frameNumber() const {
    // a millionth of a frame of slack for the rounding of summed time steps
    const double n = std::floor((track_time - frame_t0) * rate() + 1e-6);
    return frame_base + static_cast<std::uint32_t>(std::max(0.0, n));
  }

  void setRate(int index) {
    frame_base = frameNumber();
    frame_t0 = track_time;
    rate_index = index;
  }

  void zeroFrameCounter() {
    frame_base = 0;
    frame_t0 = track_time;
    scene.valid = false;
  }

  // The exam frame nearest to exam time t (monotonic in practice).
  void sampleExam(double t) {
    const double half = 0.5 / exam_config.rate_hz;
    SimFrame next;
    while (!sim_valid || sim_time + half < t) {
      if (exam->next(&next)) {
        sim = next;
        sim_time = exam_round_start + next.time_s;
        sim_valid = true;
        continue;
      }
      if (!config.repeat_exam) break;
      exam_round_start += exam->duration_s() + 1.0 / exam_config.rate_hz;
      ExamConfig c = exam_config;
      c.seed = exam_config.seed + static_cast<std::uint32_t>(++exam_round);
      exam = std::make_unique<ExamSimulator>(c);
    }
  }

  bool anyToolEnabled() const {
    for (const auto& h : handles)
      if (h.allocated && h.initialised && h.enabled) return true;
    return false;
  }

  const Scene& currentScene() {
    const std::uint32_t f = frameNumber();
    if (scene.valid && scene.frame == f) return scene;
    scene = Scene{};
    scene.valid = true;
    scene.frame = f;
    scene.time_s = frame_t0 + static_cast<double>(f - frame_base) / rate();
    sampleExam(scene.time_s);

    std::array<std::array<Eigen::Vector3d, kMaxCarrierMarkers>, 2> pos{};
    for (std::size_t c = 0; c < 2; ++c)
      for (int i = 0; i < sim.carrier_count[c]; ++i) {
        const auto k = static_cast<std::size_t>(i);
        pos[c][k] = sim.carrier_markers[c][k] +
                    distortion(sim.carrier_markers[c][k], config.systematic_distortion_mm);
      }
    if (!anyToolEnabled()) return scene;  // illuminators off

    std::array<bool, 2> claimed{false, false};
    for (std::size_t h = 0; h < handles.size(); ++h) {
      const Handle& hd = handles[h];
      if (!(hd.allocated && hd.initialised && hd.enabled)) continue;
      ToolScene ts;
      ts.handle = static_cast<std::uint8_t>(kFirstHandle + h);
      if (hd.carrier >= 0) {
        const auto c = static_cast<std::size_t>(hd.carrier);
        std::vector<Eigen::Vector3d> model, measured;
        for (std::size_t j = 0; j < hd.map.size(); ++j) {
          const auto k = static_cast<std::size_t>(hd.map[j]);
          if (static_cast<int>(k) >= sim.carrier_count[c] || !sim.carrier_visible[c][k]) continue;
          model.push_back(hd.def.markers_mm[j]);
          measured.push_back(pos[c][k]);
          ts.visible_out += inVolume(pos[c][k]) ? 0 : 1;
        }
        ts.visible = static_cast<int>(model.size());
        if (ts.visible >= 3) {
          ts.fit = fitRigidClosedForm(model, measured, {}, false);
          ts.found = ts.fit.ok;
        }
        if (ts.found) claimed[c] = true;
      }
      scene.tools.push_back(ts);
    }
    for (std::size_t c = 0; c < 2; ++c) {
      if (claimed[c]) continue;
      for (int i = 0; i < sim.carrier_count[c]; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (!sim.carrier_visible[c][k]) continue;
        scene.strays.push_back(strayAt(pos[c][k]));
      }
    }
    if (config.phantom_rate_hz > 0) {
      std::poisson_distribution<int> phantoms(config.phantom_rate_hz / rate());
      std::uniform_real_distribution<double> around(-150, 150);
      const int n = phantoms(scene_rng);
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d p =
            sim.carrier_markers[kDistalCarrier][0] +
            Eigen::Vector3d(around(scene_rng), around(scene_rng), around(scene_rng));
        scene.strays.push_back(strayAt(p));
      }
    }
    std::shuffle(scene.strays.begin(), scene.strays.end(), scene_rng);
    return scene;
  }

  TrackerFrame frameFor(const Scene& s, std::uint16_t options) const {
    TrackerFrame f;
    f.device_frame = s.frame;
    for (const ToolScene& ts : s.tools) {
      if (f.tool_count >= kMaxTools) break;
      TrackedTool& t = f.tools[f.tool_count++];
      t.handle = ts.handle;
      t.frame = s.frame;
      t.port_status = kPortOccupied | kPortInitialised | kPortEnabled;
      bool valid = ts.found;
      if (ts.found && ts.visible_out > 0) {
        if (ts.visible_out == ts.visible) {
          t.port_status |= kPortOutOfVolume;
          valid = (options & ndi::kReplyOutOfVolume) != 0;
        } else {
          t.port_status |= kPortPartlyOutOfVolume;
        }
      }
      t.status = valid ? 0x01 : 0x02;
      if (valid) {
        Eigen::Quaterniond q(ts.fit.R);
        q.normalize();
        if (q.w() < 0) q.coeffs() = -q.coeffs();
        t.q[0] = q.w();
        t.q[1] = q.x();
        t.q[2] = q.y();
        t.q[3] = q.z();
        for (int a = 0; a < 3; ++a) t.t_mm[a] = ts.fit.t[a];
        t.error_mm = ts.fit.rms_mm;
      }
    }
    if (options & ndi::kReplyStrays) {
      for (const StrayMarker& m : s.strays) {
        if (m.out_of_volume && !(options & ndi::kReplyOutOfVolume)) continue;
        if (f.stray_count >= kMaxStrays) break;
        f.strays[f.stray_count++] = m;
      }
    }
    return f;
  }

  void writeTruth(const Scene& s) {
    last_truth = sim.truth_clinical_deg;
    last_sim = sim;
    if (!truth.is_open() || (truth_written_any && truth_frame == s.frame)) return;
    truth_written_any = true;
    truth_frame = s.frame;
    char row[512];
    const Eigen::Matrix3d& R = sim.truth_rotation;
    std::snprintf(row, sizeof row,
                  "%u,%.6f,%.6f,%.6f,%.6f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f\n", s.frame,
                  s.time_s, last_truth[0], last_truth[1], last_truth[2], R(0, 0), R(0, 1), R(0, 2),
                  R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
    truth << row;
    truth.flush();
  }

  // ---- replies and faults ---------------------------------------------------------------------

  void releaseDue(double now, std::vector<std::uint8_t>* out) {
    while (!held.empty() && held.front().release_s <= now) {
      out->insert(out->end(), held.front().bytes.begin(), held.front().bytes.end());
      held.pop_front();
    }
  }

  bool chance(double p) {
    if (p <= 0) return false;
    return std::uniform_real_distribution<double>(0, 1)(fault_rng) < p;
  }

  void corrupt(std::vector<std::uint8_t>* r) {
    if (r->size() < 2) return;
    const bool binary = (*r)[0] == 0xC4 && r->size() > 8;
    if (binary) {
      std::uniform_int_distribution<std::size_t> at(6, r->size() - 1);
      std::uniform_int_distribution<int> x(1, 255);
      (*r)[at(fault_rng)] ^= static_cast<std::uint8_t>(x(fault_rng));
      return;
    }
    std::uniform_int_distribution<std::size_t> at(0, r->size() - 2);  // never the final CR
    std::uniform_int_distribution<int> printable(0x20, 0x7E);
    const std::size_t i = at(fault_rng);
    const auto old = static_cast<char>((*r)[i]);
    for (;;) {
      const auto b = static_cast<char>(printable(fault_rng));
      const bool case_change = std::isxdigit(static_cast<unsigned char>(old)) &&
                               std::toupper(static_cast<unsigned char>(b)) ==
                                   std::toupper(static_cast<unsigned char>(old));
      if (b == old || case_change) continue;
      (*r)[i] = static_cast<std::uint8_t>(b);
      return;
    }
  }

  void emit(std::vector<std::uint8_t> reply, double now, std::vector<std::uint8_t>* out) {
    const FaultConfig& f = config.faults;
    if (chance(f.corrupt_reply_probability)) {
      corrupt(&reply);
      ++counters.corrupted;
    }
    if (chance(f.line_noise_probability)) {
      std::uniform_int_distribution<int> len(1, 8), byte(0, 255);
      std::vector<std::uint8_t> noise(static_cast<std::size_t>(len(fault_rng)));
      for (auto& b : noise) b = static_cast<std::uint8_t>(byte(fault_rng));
      if (chance(0.5)) {
        std::uniform_int_distribution<std::size_t> at(0, noise.size() - 1);
        noise[at(fault_rng)] = '\r';
      }
      reply.insert(reply.begin(), noise.begin(), noise.end());
      ++counters.noise_bursts;
    }
    if (f.stall_ms > 0 && chance(f.stall_probability)) {
      ++counters.stalls;
      held.push_back({now + f.stall_ms / 1000.0, std::move(reply)});
      return;
    }
    if (!held.empty()) {
      held.push_back({now, std::move(reply)});  // behind the stalled one
      return;
    }
    out->insert(out->end(), reply.begin(), reply.end());
  }

  void emitText(const std::string& text, double now, std::vector<std::uint8_t>* out) {
    const std::string r = ndi::formatAsciiReply(text);
    emit(std::vector<std::uint8_t>(r.begin(), r.end()), now, out);
  }

  void emitError(int code, double now, std::vector<std::uint8_t>* out) {
    emitText("ERROR" + hex2(static_cast<unsigned>(code)), now, out);
  }

  // ---- device state ---------------------------------------------------------------------------

  void freeHandles() {
    for (auto& h : handles) h = Handle{};
    scene.valid = false;
  }

  void reset() {
    tracking = false;
    initialised = false;
    baud = 9600;
    rate_index = 0;
    selected_volume = 0;
    freeHandles();
    zeroFrameCounter();
    line.clear();
    line_overflow = false;
    held.clear();
  }

  Handle* handleAt(std::string_view hh) {
    std::uint32_t v = 0;
    if (!parseHexExact(hh, 2, &v) || v < kFirstHandle || v >= kFirstHandle + kMaxHandles)
      return nullptr;
    Handle* h = &handles[v - kFirstHandle];
    return h->allocated ? h : nullptr;
  }

  std::uint32_t portStatus(const Handle& h) const {
    return (h.allocated ? kPortOccupied : 0) | (h.initialised ? kPortInitialised : 0) |
           (h.enabled ? kPortEnabled : 0);
  }

  void buildParams() {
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
    params.push_back(constant("Features.Tools.Passive Ports", std::to_string(kMaxHandles),
                              "Passive tool ports"));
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

  std::vector<const Param*> findParams(std::string_view pattern) const {
    std::vector<const Param*> found;
    const bool prefix = !pattern.empty() && pattern.back() == '*';
    if (prefix) pattern.remove_suffix(1);
    for (const auto& p : params) {
      if (prefix ? p.name.compare(0, pattern.size(), pattern) == 0 : p.name == pattern)
        found.push_back(&p);
    }
    return found;
  }

  // ---- commands -------------------------------------------------------------------------------

  void processLine(std::string_view text, double now, std::vector<std::uint8_t>* out) {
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

  void dispatch(const std::string& m, std::string_view p, double now,
                std::vector<std::uint8_t>* out) {
    auto ok = [&] { emitText("OKAY", now, out); };
    auto err = [&](int code) { emitError(code, now, out); };
    static const std::vector<std::string> needs_init = {"PHSR",   "PHRQ",  "PVWR", "PINIT",
                                                        "PENA",   "PDIS",  "PHF",  "PHINF",
                                                        "TSTART", "TSTOP", "TX",   "BX"};
    const bool known = m == "INIT" || m == "RESET" || m == "COMM" || m == "VER" || m == "APIREV" ||
                       m == "BEEP" || m == "GET" || m == "SET" || m == "GETINFO" || m == "IRATE" ||
                       m == "VSEL" || m == "SFLIST" ||
                       std::find(needs_init.begin(), needs_init.end(), m) != needs_init.end();
    if (!known) {
      ++counters.unknown;
      return err(0x01);
    }
    if (!initialised && std::find(needs_init.begin(), needs_init.end(), m) != needs_init.end())
      return err(0x10);

    if (m == "INIT") {
      tracking = false;
      initialised = true;
      freeHandles();
      return ok();
    }
    if (m == "RESET") {
      if (!(p.empty() || p == "0" || p == "1")) return err(0x07);
      reset();
      return emitText("RESET", now, out);
    }
    if (m == "COMM") {
      if (p.size() != 5) return err(0x07);
      const int new_baud = ndi::commBaudRate(p[0]);
      if (new_baud == 0 || (p[1] != '0' && p[1] != '1') || p[2] < '0' || p[2] > '2' ||
          (p[3] != '0' && p[3] != '1') || (p[4] != '0' && p[4] != '1'))
        return err(0x06);
      ok();  // at the old rate
      baud = new_baud;
      return;
    }
    if (m == "VER") {
      const auto n = parseInt(p);
      if (!n || p.size() != 1) return err(0x07);
      if (*n > 5) return err(0x23);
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
    if (m == "APIREV") return emitText("G.001.005", now, out);
    if (m == "BEEP") {
      const auto n = parseInt(p);
      if (!n || p.size() != 1) return err(0x07);
      if (*n < 1 || *n > 9) return err(0x23);
      return emitText("1", now, out);
    }
    if (m == "GET" || m == "GETINFO") {
      if (p.empty()) return err(0x07);
      const auto found = findParams(p);
      if (found.empty()) return err(0x34);
      std::string t;
      for (const Param* q : found) {
        if (!t.empty()) t += '\n';
        t += q->name + "=" + q->get();
        if (m == "GETINFO")
          t += ";" + q->type + ";" + (q->writable ? "ReadWrite" : "ReadOnly") + ";" + q->minimum +
               ";" + q->maximum + ";" + q->enumeration + ";" + q->description;
      }
      return emitText(t, now, out);
    }
    if (m == "SET") {
      const auto eq = p.find('=');
      if (eq == std::string_view::npos) return err(0x07);
      const auto found = findParams(p.substr(0, eq));
      if (found.size() != 1) return err(0x34);
      if (!found[0]->writable) return err(0x39);
      const int code = found[0]->set(p.substr(eq + 1));
      return code ? err(code) : ok();
    }
    if (m == "IRATE") {
      const auto n = parseInt(p);
      if (!n || p.size() != 1) return err(0x07);
      if (*n > 2) return err(0x23);
      setRate(*n);
      return ok();
    }
    if (m == "VSEL") {
      const auto n = parseInt(p);
      if (!n || p.size() != 1) return err(0x07);
      if (*n > 1) return err(0x23);
      selected_volume = *n;
      return ok();
    }
    if (m == "SFLIST") {
      std::uint32_t what = 0;
      if (!parseHexExact(p, 2, &what)) return err(0x07);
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
          for (double v : {-2400.00, -1532.00, -950.00, 572.00, 398.00, 569.46, 243.03, 297.73,
                           9999.99, 9999.99}) {
            char b[16];
            std::snprintf(b, sizeof b, "%+07ld", std::lround(v * 100));
            t += b;
          }
          return emitText(t + "011", now, out);
        }
        case 0x04:
          return emitText("00", now, out);
        default:
          return err(0x23);
      }
    }
    if (m == "PHSR") {
      if (tracking) return err(0x0C);
      std::uint32_t what = 0;
      if (!p.empty() && !parseHexExact(p, 2, &what)) return err(0x07);
      if (what > 4) return err(0x23);
      std::string t;
      int n = 0;
      for (std::size_t i = 0; i < handles.size(); ++i) {
        const Handle& h = handles[i];
        const bool pick =
            h.allocated && (what == 0 || (what == 2 && !h.initialised) ||
                            (what == 3 && h.initialised && !h.enabled) || (what == 4 && h.enabled));
        if (!pick) continue;
        char b[8];
        std::snprintf(b, sizeof b, "%02X%03X", static_cast<unsigned>(kFirstHandle + i),
                      portStatus(h));
        t += b;
        ++n;
      }
      return emitText(hex2(static_cast<unsigned>(n)) + t, now, out);
    }
    if (m == "PHRQ") {
      for (std::size_t i = 0; i < handles.size(); ++i) {
        if (handles[i].allocated) continue;
        handles[i] = Handle{};
        handles[i].allocated = true;
        handles[i].srom.assign(kSromBytes, 0);
        return emitText(hex2(static_cast<unsigned>(kFirstHandle + i)), now, out);
      }
      return err(0x2D);
    }
    if (m == "PVWR") {
      if (p.size() != 6 + 128) return err(0x07);
      std::uint32_t address = 0;
      if (!parseHexExact(p.substr(2, 4), 4, &address)) return err(0x07);
      std::vector<std::uint8_t> data(64);
      for (std::size_t i = 0; i < 64; ++i) {
        std::uint32_t b = 0;
        if (!parseHexExact(p.substr(6 + 2 * i, 2), 2, &b)) return err(0x07);
        data[i] = static_cast<std::uint8_t>(b);
      }
      Handle* h = handleAt(p.substr(0, 2));
      if (!h) return err(0x08);
      if (address + 64 > kSromBytes) return err(0x23);
      std::copy(data.begin(), data.end(), h->srom.begin() + address);
      h->written_end = std::max<std::size_t>(h->written_end, address + 64);
      h->initialised = h->enabled = false;  // a new definition needs PINIT again
      scene.valid = false;
      return ok();
    }
    if (m == "PINIT") {
      if (p.size() != 2) return err(0x07);
      Handle* h = handleAt(p);
      if (!h) return err(0x08);
      if (h->written_end == 0) return err(0x13);
      const std::size_t size = std::max(h->written_end, ndi::kRomSize);
      try {
        h->def = ndi::parseRom(std::vector<std::uint8_t>(h->srom.begin(), h->srom.begin() + size),
                               "port handle " + std::string(p));
      } catch (const InputError&) {
        return err(0x40);
      }
      h->carrier = -1;
      double best = std::numeric_limits<double>::infinity();
      const CarrierDefinition* carriers[2] = {&exam_config.proximal, &exam_config.distal};
      for (int c = 0; c < 2; ++c) {
        std::vector<int> map;
        const double rms = matchGeometry(h->def.markers_mm, carriers[c]->markers_mm, &map);
        if (rms < best) {
          best = rms;
          h->carrier = c;
          h->map = map;
        }
      }
      h->initialised = true;
      scene.valid = false;
      return ok();
    }
    if (m == "PENA") {
      if (p.size() != 3) return err(0x07);
      Handle* h = handleAt(p.substr(0, 2));
      if (!h) return err(0x08);
      if (p[2] != 'D' && p[2] != 'S' && p[2] != 'B') return err(0x09);
      if (!h->initialised) return err(0x0E);
      h->enabled = true;
      h->priority = p[2];
      scene.valid = false;
      return ok();
    }
    if (m == "PDIS" || m == "PHF") {
      if (p.size() != 2) return err(0x07);
      Handle* h = handleAt(p);
      if (!h) return err(0x08);
      if (m == "PDIS") {
        if (!h->initialised) return err(0x0E);
        h->enabled = false;
      } else {
        *h = Handle{};
      }
      scene.valid = false;
      return ok();
    }
    if (m == "PHINF") {
      if (tracking) return err(0x0C);
      std::uint32_t mode = 0x0001;
      if (p.size() != 2 && !(p.size() == 6 && parseHexExact(p.substr(2), 4, &mode)))
        return err(0x07);
      Handle* h = handleAt(p.substr(0, 2));
      if (!h) return err(0x08);
      const std::size_t index = static_cast<std::size_t>(h - handles.data());
      auto text = [&](std::size_t at, std::size_t len) {
        std::string s;
        for (std::size_t i = at; i < at + len; ++i) {
          const std::uint8_t b = h->initialised ? h->srom[i] : 0;
          s += b >= 0x20 && b < 0x7F ? static_cast<char>(b) : ' ';
        }
        return s;
      };
      std::string t;
      if (mode & 0x0001) {
        t += (h->initialised ? hex2(h->srom[15]) : std::string("00")) + "000000";
        t += text(580, 12) + "000" + "00000000" + hex2(portStatus(*h));
      }
      if (mode & 0x0002) t += "00000000";
      if (mode & 0x0004) t += text(592, 20);
      if (mode & 0x0008) t += "00";
      if (mode & 0x0010) t += h->initialised ? hex2(h->srom[655]) : std::string("00");
      if (mode & 0x0020)
        t += "00000000"
             "0"
             "1" +
             hex2(static_cast<unsigned>(index + 1)) + "00";
      if (mode & 0x0040) t += "00";
      return emitText(t, now, out);
    }
    if (m == "TSTART") {
      if (!p.empty() && p != "80") return err(0x07);
      if (!tracking) armed_at = now;
      tracking = true;
      if (p == "80") zeroFrameCounter();
      return ok();
    }
    if (m == "TSTOP") {
      if (!p.empty()) return err(0x07);
      tracking = false;
      return ok();
    }
    if (m == "TX" || m == "BX") {
      std::uint32_t options = ndi::kReplyTransforms;
      if (!p.empty() && !parseHexExact(p, 4, &options)) return err(0x07);
      if (!tracking) return err(0x0C);
      const Scene& s = currentScene();
      last_frame = frameFor(s, static_cast<std::uint16_t>(options));
      writeTruth(s);
      ++counters.frames_reported;
      if (m == "TX") {
        const std::string r = ndi::formatTx(last_frame, static_cast<std::uint16_t>(options));
        return emit(std::vector<std::uint8_t>(r.begin(), r.end()), now, out);
      }
      return emit(ndi::formatBx(last_frame, static_cast<std::uint16_t>(options)), now, out);
    }
  }
};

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
