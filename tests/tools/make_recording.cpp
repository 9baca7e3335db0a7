// romscope_make_recording: writes a synthetic recording for timing `romscope export`: the
// emulator's subject (core/sim, ExamSimulator, repeated to fill the time) as raw tracker frames,
// and the two carriers it wears as OUT.carriers.json.
// Usage: romscope_make_recording SECONDS OUT.rsrec
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "app/session/scripted_exam.h"
#include "core/io/carrier_json.h"
#include "core/io/recording.h"
#include "core/sim/exam_model.h"

int main(int argc, char** argv) {
  using namespace romscope;
  if (argc != 3) {
    std::fprintf(stderr, "usage: romscope_make_recording SECONDS OUT.rsrec\n");
    return 2;
  }
  const double seconds = std::strtod(argv[1], nullptr);
  if (!(seconds > 0)) {
    std::fprintf(stderr, "romscope_make_recording: SECONDS must be > 0\n");
    return 2;
  }
  const std::string out = argv[2];
  ExamConfig config;
  config.seed = 7;
  {
    std::ofstream carriers(out + ".carriers.json");
    carriers << formatCarriersJson({config.proximal, config.distal});
  }
  RecordingWriter writer(out, {"romscope_make_recording", "", config.rate_hz, ""}, true);
  double offset_s = 0;
  std::uint32_t frame_offset = 0;
  ExamSimulator sim(config);
  SimFrame f;
  while (true) {
    if (!sim.next(&f)) {  // the exam ended: the subject starts it over
      offset_s += sim.duration_s();
      frame_offset += static_cast<std::uint32_t>(sim.frameCount());
      sim = ExamSimulator(config);
      if (!sim.next(&f)) break;
    }
    const double t = offset_s + f.time_s;
    if (t >= seconds) break;
    TrackerFrame frame = app::trackerFrameFromSim(f, static_cast<std::int64_t>(t * 1e9));
    frame.device_frame += frame_offset;
    writer.append(frame);
  }
  writer.close();
  std::fprintf(stderr, "romscope_make_recording: %llu frames → %s\n",
               static_cast<unsigned long long>(writer.frames()), out.c_str());
  return 0;
}
