#include "core/calibration/trial_poses.h"

#include <array>

#include "core/geometry/rigid_fit.h"

namespace romscope {

std::vector<std::optional<TrialPose>> carrierPoses(const TrcData& trial,
                                                   const std::vector<std::size_t>& columns,
                                                   const CarrierDefinition& layout,
                                                   std::size_t begin, std::size_t end) {
  const Eigen::Matrix3d frame_in_model = carrierFrame(layout.markers_mm).value();
  std::vector<std::optional<TrialPose>> out;
  out.reserve(end - begin);
  std::array<Eigen::Vector3d, kMaxCarrierMarkers> model, measured;
  for (std::size_t f = begin; f < end; ++f) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < columns.size() && i < layout.markers_mm.size(); ++i) {
      if (!trial.present(f, columns[i])) continue;
      const double* p = trial.marker(f, columns[i]);
      model[n] = layout.markers_mm[i];
      measured[n++] = Eigen::Vector3d(p[0], p[1], p[2]);
    }
    if (n < 3) {
      out.emplace_back();
      continue;
    }
    const RigidFit fit = fitRigid(std::span(model.data(), n), std::span(measured.data(), n));
    if (!fit.ok || fit.ill_conditioned) {
      out.emplace_back();
      continue;
    }
    TrialPose tp;
    tp.pose.R = fit.R * frame_in_model;
    tp.pose.o_mm = fit.R * layout.markers_mm[0] + fit.t;
    tp.rms_mm = fit.rms_mm;
    out.push_back(tp);
  }
  return out;
}

}  // namespace romscope
