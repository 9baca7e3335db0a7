// The emulated Polaris: emulated time and the frame counter, the subject (the exam model), the
// measurement volume, distortion and phantoms, the TX/BX tracking data and the ground truth (see
// the behaviour notes at the top of polaris_emulator.cpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/rigid_fit.h"
#include "core/ndi/codec.h"
#include "core/sim/polaris_emulator_state.h"

namespace romscope::sim {

using detail::Handle;
using detail::kFirstHandle;
using detail::kPortEnabled;
using detail::kPortInitialised;
using detail::kPortOccupied;
using detail::kPortOutOfVolume;
using detail::kPortPartlyOutOfVolume;
using detail::Scene;
using detail::ToolScene;

namespace {

Eigen::Vector3d distortion(const Eigen::Vector3d& p, double amplitude_mm) {
  if (amplitude_mm == 0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d u = (p - Eigen::Vector3d(0, 0, -1500)) / 700.0;
  const Eigen::Vector3d v(0.5 * u.x() * u.z() + 0.3 * u.y() * u.y() - 0.2 + 0.2 * u.x(),
                          0.4 * u.x() * u.y() + 0.3 * u.z() + 0.1,
                          0.3 * u.x() * u.x() - 0.3 * u.y() * u.z() + 0.2 * u.z() * u.z() - 0.1);
  return amplitude_mm * v;
}

constexpr std::uint8_t kToolTooFewMarkers = 0x02;  // tool information: too few markers

StrayMarker strayAt(const Eigen::Vector3d& p) {
  using T = decltype(StrayMarker::x_mm);
  StrayMarker m;
  m.x_mm = static_cast<T>(p.x());
  m.y_mm = static_cast<T>(p.y());
  m.z_mm = static_cast<T>(p.z());
  m.out_of_volume = !inMeasurementVolume(p);
  return m;
}

}  // namespace

// ---- time, frame counter, subject -----------------------------------------------------------

void PolarisEmulator::State::tick(double now) {
  if (!have_now) {
    have_now = true;
    last_now = now;
  }
  const double dt = std::max(0.0, now - last_now);
  device_time += dt;
  if (tracking) track_time += dt;
  last_now = std::max(last_now, now);
}

// The frame counter counts 60 Hz ticks in every mode (docs/combined-api.md §4, §6: "incremented by
// 1 at a constant rate of 60 Hz"); a frame is taken every 60 / rate ticks, so at 20 Hz the reported
// numbers step by 3. It runs outside tracking too, like a free-running camera clock: only
// TSTART:80 and a reset zero it.
std::uint64_t PolarisEmulator::State::illumination() const {
  // a millionth of a frame of slack for the rounding of summed time steps
  const double n = std::floor((device_time - frame_t0) * rate() + 1e-6);
  return static_cast<std::uint64_t>(std::max(0.0, n));
}

std::uint32_t PolarisEmulator::State::frameNumber() const {
  const std::uint64_t ticks = illumination() * static_cast<std::uint64_t>(ticksPerFrame());
  return frame_base + static_cast<std::uint32_t>(ticks & 0xFFFFFFFFu);
}

void PolarisEmulator::State::setRate(int index) {
  frame_base = frameNumber();
  frame_t0 = device_time;
  rate_index = index;
}

void PolarisEmulator::State::zeroFrameCounter() {
  frame_base = 0;
  frame_t0 = device_time;
  scene.valid = false;
}

// The exam frame nearest to exam time t (monotonic in practice).
void PolarisEmulator::State::sampleExam(double t) {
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
    c.calibration_session = false;  // the examiner calibrated once, before the first exam
    exam = std::make_unique<ExamSimulator>(c);
  }
}

bool PolarisEmulator::State::anyToolEnabled() const {
  for (const auto& h : handles)
    if (h.allocated && h.initialised && h.enabled) return true;
  return false;
}

const Scene& PolarisEmulator::State::currentScene() {
  const std::uint32_t f = frameNumber();
  if (scene.valid && scene.frame == f) return scene;
  scene = Scene{};
  scene.valid = true;
  scene.frame = f;
  // the exam clock (tracking time) at the start of this frame
  const double frame_start = frame_t0 + static_cast<double>(illumination()) / rate();
  scene.time_s = std::max(0.0, track_time - (device_time - frame_start));
  sampleExam(scene.time_s);

  std::array<std::array<Eigen::Vector3d, kMaxCarrierMarkers>, kSimCarriers> pos{};
  for (std::size_t c = 0; c < static_cast<std::size_t>(kSimCarriers); ++c)
    for (int i = 0; i < sim.carrier_count[c]; ++i) {
      const auto k = static_cast<std::size_t>(i);
      pos[c][k] = sim.carrier_markers[c][k] +
                  distortion(sim.carrier_markers[c][k], config.systematic_distortion_mm);
    }
  if (!anyToolEnabled()) return scene;  // illuminators off

  std::array<bool, kSimCarriers> claimed{};
  for (std::size_t h = 0; h < handles.size(); ++h) {
    const Handle& hd = handles[h];
    if (!(hd.allocated && hd.initialised && hd.enabled)) continue;
    ToolScene ts;
    ts.handle = static_cast<std::uint8_t>(kFirstHandle + h);
    if (hd.carrier >= 0) {
      const auto c = static_cast<std::size_t>(hd.carrier);
      std::vector<Eigen::Vector3d> model, measured;
      ts.markers.resize(hd.map.size());
      for (std::size_t j = 0; j < hd.map.size(); ++j) {
        const auto k = static_cast<std::size_t>(hd.map[j]);
        if (static_cast<int>(k) >= sim.carrier_count[c] || !sim.carrier_visible[c][k]) continue;
        model.push_back(hd.def.markers_mm[j]);
        measured.push_back(pos[c][k]);
        const bool out = !inMeasurementVolume(pos[c][k]);
        ts.visible_out += out ? 1 : 0;
        ts.markers[j] = {true, out, pos[c][k]};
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
  for (std::size_t c = 0; c < static_cast<std::size_t>(kSimCarriers); ++c) {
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

TrackerFrame PolarisEmulator::State::frameFor(const Scene& s, std::uint16_t options) const {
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
    // tool and marker information (0x0002): every seen marker goes into the fit, so it is used;
    // below three seen markers nothing is used and the tool has too few acceptable markers
    t.has_marker_info = true;
    t.tool_info = ts.found ? 0x00 : kToolTooFewMarkers;
    for (std::size_t j = 0; j < ts.markers.size(); ++j)
      if (ts.found && ts.markers[j].seen) t.setMarkerInfo(static_cast<int>(j), kMarkerUsed);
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

std::vector<ndi::ToolMarkers> PolarisEmulator::State::toolMarkersFor(const Scene& s) const {
  std::vector<ndi::ToolMarkers> all;
  for (const ToolScene& ts : s.tools) {
    ndi::ToolMarkers t;
    t.handle = ts.handle;
    for (const detail::ToolMarkerScene& m : ts.markers) {
      if (!m.seen) continue;
      ndi::ToolMarkerPosition p;
      p.x_mm = static_cast<float>(m.position_mm.x());
      p.y_mm = static_cast<float>(m.position_mm.y());
      p.z_mm = static_cast<float>(m.position_mm.z());
      p.out_of_volume = m.out_of_volume;
      t.markers.push_back(p);
    }
    all.push_back(std::move(t));
  }
  return all;
}

void PolarisEmulator::State::writeTruth(const Scene& s) {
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

}  // namespace romscope::sim
