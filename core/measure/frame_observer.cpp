#include "core/measure/frame_observer.h"

#include <Eigen/Geometry>

namespace romscope {
namespace {

std::vector<CarrierDefinition> strayCarriers(const std::vector<CarrierDefinition>& all,
                                             const std::vector<int>& tool_of) {
  std::vector<CarrierDefinition> out;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (i >= tool_of.size() || tool_of[i] < 0) out.push_back(all[i]);
  if (out.empty()) out.push_back(all.front());  // the labeler needs one; its result is unused
  return out;
}

}  // namespace

FrameObserver::FrameObserver(std::vector<CarrierDefinition> carriers, std::vector<int> tool_of,
                             LabelingOptions options)
    : carriers_(std::move(carriers)),
      tool_of_(std::move(tool_of)),
      labeler_(strayCarriers(carriers_, tool_of_), options) {
  tool_of_.resize(carriers_.size(), -1);
  int next = 0;
  for (int t : tool_of_) stray_index_.push_back(t < 0 ? next++ : -1);
  strays_.reserve(kMaxStrays);
}

int FrameObserver::strayCarrierIndex(int carrier) const {
  return stray_index_[static_cast<std::size_t>(carrier)];
}

const LabelingResult& FrameObserver::observe(const TrackerFrame& frame,
                                             std::vector<CarrierObservation>* out) {
  strays_.clear();
  for (int i = 0; i < frame.stray_count; ++i) {
    const StrayMarker& s = frame.strays[static_cast<std::size_t>(i)];
    strays_.emplace_back(s.x_mm, s.y_mm, s.z_mm);
  }
  last_ = labeler_.label(strays_);
  out->resize(carriers_.size());
  for (std::size_t c = 0; c < carriers_.size(); ++c) {
    CarrierObservation& obs = (*out)[c];
    obs = CarrierObservation{};
    const CarrierDefinition& def = carriers_[c];
    obs.count = static_cast<int>(def.markers_mm.size());
    const int tool = tool_of_[c];
    if (tool < 0) {
      obs = labeler_.observation(last_, stray_index_[c], strays_);
      continue;
    }
    if (tool >= frame.tool_count) continue;
    const TrackedTool& t = frame.tools[static_cast<std::size_t>(tool)];
    if (!t.valid()) continue;
    // the tool's .rom was made from this carrier: its transform maps definition to tracker space
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(t.q[0], t.q[1], t.q[2], t.q[3]).normalized().toRotationMatrix();
    const Eigen::Vector3d p(t.t_mm[0], t.t_mm[1], t.t_mm[2]);
    for (std::size_t i = 0; i < def.markers_mm.size(); ++i) {
      obs.position_mm[i] = R * def.markers_mm[i] + p;
      // with marker information (reply option 0x0002) only the markers the tracker used
      obs.visible[i] = !t.has_marker_info || t.markerInfo(static_cast<int>(i)) == kMarkerUsed;
    }
  }
  return last_;
}

}  // namespace romscope
