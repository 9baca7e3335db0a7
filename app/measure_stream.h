#pragma once
// romscope measure --igtl [HOST:]PORT: the OpenIGTLink server (core/stream) fed from measure's
// frame loop, each tracker frame once, with the poses and angles the pipeline computed.
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/stream/igtl_frame.h"
#include "core/stream/igtl_server.h"
#include "core/measure/pipeline.h"
#include "core/tracking/tracker_frame.h"

namespace romscope::app {

class MeasureStream {
 public:
  // Listens now: UsageError for a malformed --igtl/--igtl-rate, IgtlError when it cannot.
  MeasureStream(const MeasureOptions& options, const PipelineConfig& config);

  // One processed frame. Frames older than the last one streamed (the neutral's frames written
  // again once the neutral is ready) are not sent twice.
  void frame(const TrackerFrame& f, const MeasurementPipeline& pipeline,
             const std::vector<CarrierObservation>& obs, const AngleFrame& angles);
  std::string address() const { return server_.address(); }
  std::string statusText() const;  // " | igtl 2 clients, 0 dropped"
  std::string summary() const;     // the end-of-run line

 private:
  IgtlServer server_;
  IgtlFrameBuilder builder_;
  std::int64_t last_host_ns_ = 0;
};

// nullptr without --igtl.
std::unique_ptr<MeasureStream> openMeasureStream(const MeasureOptions& options,
                                                 const PipelineConfig& config);

}  // namespace romscope::app
