#include "app/session/scripted_exam.h"

#include <chrono>
#include <cmath>

#include "core/sim/polaris_emulator.h"

namespace romscope::app {

TrackerFrame trackerFrameFromSim(const SimFrame& sim, std::int64_t host_time_ns) {
  TrackerFrame f;
  f.device_frame = static_cast<std::uint32_t>(sim.frame);
  f.host_time_ns = host_time_ns;
  f.queued_ns = steadyNowNs();
  f.stray_count = static_cast<std::uint8_t>(sim.stray_count);
  for (int i = 0; i < sim.stray_count; ++i) {
    const auto& p = sim.strays[static_cast<std::size_t>(i)];
    auto& m = f.strays[static_cast<std::size_t>(i)];
    m.x_mm = static_cast<float>(p.x());
    m.y_mm = static_cast<float>(p.y());
    m.z_mm = static_cast<float>(p.z());
    const double d = -p.z();  // the emulator's Spectra pyramid (polaris_emulator.cpp)
    m.out_of_volume =
        !(d >= 950.0 && d <= 2400.0 && std::abs(p.x()) <= 0.32 * d && std::abs(p.y()) <= 0.28 * d);
  }
  return f;
}

ScriptedExam::ScriptedExam(ExamConfig config) : config_(config), sim_(config_) {}

int ScriptedExam::feedUntil(double until_s, ExamSession* session) {
  int n = 0;
  for (;;) {
    if (!has_pending_) {
      if (!sim_.next(&pending_)) {  // the exam ended: the subject starts it over
        offset_s_ += sim_.duration_s();
        frame_offset_ += static_cast<std::uint32_t>(sim_.frameCount());
        sim_ = ExamSimulator(config_);
        if (!sim_.next(&pending_)) return n;
      }
      has_pending_ = true;
    }
    const double t = offset_s_ + pending_.time_s;
    if (t > until_s) break;
    TrackerFrame frame = trackerFrameFromSim(pending_, static_cast<std::int64_t>(t * 1e9));
    frame.device_frame += frame_offset_;
    session->process(frame);
    has_pending_ = false;
    time_s_ = t;
    ++n;
  }
  return n;
}

}  // namespace romscope::app
