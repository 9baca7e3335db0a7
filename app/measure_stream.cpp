#include "app/measure_stream.h"

#include <array>
#include <cstdio>

#include "app/angle_choice.h"

namespace romscope::app {
namespace {

IgtlServerOptions serverOptions(const MeasureOptions& o) {
  IgtlServerOptions s;
  try {
    s.endpoint = parseIgtlEndpoint(o.igtl);
  } catch (const IgtlError& e) {
    throw UsageError(std::string("--igtl ") + e.what());
  }
  if (o.igtl_rate < 0) throw UsageError("--igtl-rate must be ≥ 0 (0 = every tracker frame)");
  s.rate_hz = o.igtl_rate;
  return s;
}

}  // namespace

MeasureStream::MeasureStream(const MeasureOptions& options, const PipelineConfig& config)
    : server_(serverOptions(options)), builder_(config) {}

void MeasureStream::frame(const TrackerFrame& f, const MeasurementPipeline& pipeline,
                          const std::vector<CarrierObservation>& obs, const AngleFrame& angles) {
  if (f.host_time_ns <= last_host_ns_) return;
  last_host_ns_ = f.host_time_ns;
  if (!server_.hasClients() || obs.empty()) return;  // nobody listens: no second fit
  const std::int64_t made = steadyNowNs();
  std::array<CarrierPose, 2> poses;
  poses[0] = pipeline.solveDistal(obs[0]);
  const bool two = pipeline.twoCarrier() && obs.size() > 1;
  if (two) poses[1] = pipeline.solveProximal(obs[1]);
  IgtlFrame frame = builder_.build(
      f.device_frame, f.host_time_ns, std::span<const CarrierPose>(poses.data(), two ? 2 : 1),
      pipeline.jointRotation(poses[0], two ? &poses[1] : nullptr), angles);
  frame.made_ns = made;
  server_.publish(frame);
}

std::string MeasureStream::statusText() const {
  const IgtlServerStats s = server_.stats();
  char text[96];
  std::snprintf(text, sizeof text, " | igtl %zu client%s, %llu dropped", s.clients.size(),
                s.clients.size() == 1 ? "" : "s", static_cast<unsigned long long>(s.dropped));
  return text;
}

std::string MeasureStream::summary() const {
  const IgtlServerStats s = server_.stats();
  char text[256];
  std::snprintf(text, sizeof text,
                "OpenIGTLink on %s: %llu clients served, %llu messages sent, %llu frames "
                "dropped for slow clients, %llu thinned by --igtl-rate",
                server_.address().c_str(), static_cast<unsigned long long>(s.clients_served),
                static_cast<unsigned long long>(s.messages_sent),
                static_cast<unsigned long long>(s.dropped),
                static_cast<unsigned long long>(s.frames_thinned));
  return text;
}

std::unique_ptr<MeasureStream> openMeasureStream(const MeasureOptions& options,
                                                 const PipelineConfig& config) {
  if (options.igtl.empty()) {
    if (options.igtl_rate != 0) throw UsageError("--igtl-rate needs --igtl");
    return nullptr;
  }
  return std::make_unique<MeasureStream>(options, config);
}

}  // namespace romscope::app
