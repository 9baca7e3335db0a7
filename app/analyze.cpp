// romscope analyze: joint angles from a labeled TRC file through the measurement pipeline.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "app/angle_choice.h"
#include "app/commands.h"
#include "core/geometry/rotation.h"
#include "core/io/carrier_json.h"
#include "core/io/input_error.h"
#include "core/io/trc.h"
#include "core/measure/angle_csv.h"
#include "core/measure/pipeline.h"
#include "core/tracking/labeling.h"

namespace romscope::app {
namespace {

// TRC columns of carrier NAME: labels NAME_1, NAME_2, … in order.
std::vector<std::size_t> carrierColumns(const TrcData& trc, const std::string& name,
                                        const std::string& source) {
  std::vector<std::size_t> cols;
  for (int k = 1;; ++k) {
    const auto idx = trc.findLabel(name + "_" + std::to_string(k));
    if (!idx) break;
    cols.push_back(*idx);
  }
  if (cols.empty()) {
    std::string labels;
    for (std::size_t i = 0; i < trc.labels.size() && i < 12; ++i)
      labels += (i ? ", " : "") + trc.labels[i];
    throw InputError(source, "no markers labeled " + name + "_1, " + name +
                                 "_2, … (labels in the file: " + labels +
                                 (trc.labels.size() > 12 ? ", …" : "") + ")");
  }
  if (cols.size() < 3)
    throw InputError(source, "carrier \"" + name + "\" has " + std::to_string(cols.size()) +
                                 " marker(s) (" + name + "_1…" + name + "_" +
                                 std::to_string(cols.size()) + "); a carrier needs at least 3");
  if (cols.size() > static_cast<std::size_t>(kMaxCarrierMarkers))
    throw InputError(source, "carrier \"" + name + "\" has " + std::to_string(cols.size()) +
                                 " markers; at most " + std::to_string(kMaxCarrierMarkers) +
                                 " are supported");
  return cols;
}

CarrierObservation observe(const TrcData& trc, std::size_t frame,
                           const std::vector<std::size_t>& cols) {
  CarrierObservation obs;
  obs.count = static_cast<int>(cols.size());
  for (std::size_t i = 0; i < cols.size(); ++i) {
    obs.visible[i] = trc.present(frame, cols[i]);
    if (obs.visible[i]) {
      const double* p = trc.marker(frame, cols[i]);
      obs.position_mm[i] = {p[0], p[1], p[2]};
    }
  }
  return obs;
}

// Without --carriers the carrier is the marker layout averaged over the neutral window.
CarrierDefinition definitionFromWindow(const TrcData& trc, const std::string& name,
                                       const std::vector<std::size_t>& cols, std::size_t frames,
                                       const std::string& source) {
  CarrierDefinition def{name, {}};
  for (std::size_t i = 0; i < cols.size(); ++i) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (std::size_t f = 0; f < frames; ++f)
      if (trc.present(f, cols[i])) {
        const double* p = trc.marker(f, cols[i]);
        sum += Eigen::Vector3d(p[0], p[1], p[2]);
        ++n;
      }
    if (n == 0)
      throw InputError(
          source,
          "marker " + trc.labels[cols[i]] + " is never visible in the neutral window (frames 1–" +
              std::to_string(frames) +
              "), so the carrier layout cannot be taken from it; give --carriers FILE.json");
    def.markers_mm.push_back(sum / n);
  }
  if (!carrierFrame(def.markers_mm))
    throw InputError(source, "the first three markers of carrier \"" + name +
                                 "\" are collinear in the neutral window");
  return def;
}

CarrierDefinition definitionFromJson(const std::vector<CarrierDefinition>& defs,
                                     const std::string& name, std::size_t columns,
                                     const std::string& json_source,
                                     const std::string& trc_source) {
  for (const auto& d : defs)
    if (d.name == name) {
      if (d.markers_mm.size() != columns)
        throw InputError(json_source,
                         "carrier \"" + name + "\" has " + std::to_string(d.markers_mm.size()) +
                             " markers but " + trc_source + " has " + std::to_string(columns) +
                             " (" + name + "_1…" + name + "_" + std::to_string(columns) + ")");
      return d;
    }
  throw InputError(json_source, "no carrier named \"" + name + "\"");
}

void printRom(const MeasurementPipeline& pipeline, const JointPreset* preset) {
  const auto& ext = pipeline.rom().extents();
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string label = preset ? preset->angles[k].name : "angle" + std::to_string(k + 1);
    if (ext[k].empty()) {
      std::fprintf(stderr, "  %-28s no valid frames\n", label.c_str());
      continue;
    }
    std::fprintf(
        stderr,
        "  %-28s min %8.2f° (frame %ld, %.2f s)   max %8.2f° (frame %ld, %.2f s)   range %.2f°\n",
        label.c_str(), ext[k].min_deg, ext[k].min_frame, ext[k].min_time_s, ext[k].max_deg,
        ext[k].max_frame, ext[k].max_time_s, ext[k].range_deg());
  }
}

int analyze(const AnalyzeOptions& o) {
  // command-line values first: a bad value is a usage error (exit 2)
  PipelineConfig config;
  const AngleChoice angles = chooseAngles(o.sequence, o.joint, o.side, o.mode);
  const std::optional<JointPreset>& preset = angles.preset;
  config.sequence = angles.sequence;
  config.preset = preset;
  if (o.solver == "gauss-newton")
    config.solver = FitSolver::GaussNewton;
  else if (o.solver != "closed-form")
    throw UsageError("unknown --solver \"" + o.solver + "\" (closed-form or gauss-newton)");
  if (o.neutral_frames && *o.neutral_frames < 1)
    throw UsageError("--neutral-frames must be at least 1");
  if (o.proximal && *o.proximal == o.distal)
    throw UsageError("--proximal and --distal name the same carrier");
  config.marker_sigma_mm = o.noise_mm / std::sqrt(3.0);

  const TrcData trc = readTrc(o.trc_path);
  const std::string& src = o.trc_path;
  if (trc.frameCount() == 0) throw InputError(src, "has no data rows");
  const auto distal_cols = carrierColumns(trc, o.distal, src);
  std::vector<std::size_t> proximal_cols;
  if (o.proximal) proximal_cols = carrierColumns(trc, *o.proximal, src);

  std::size_t window = o.neutral_frames ? static_cast<std::size_t>(*o.neutral_frames)
                                        : static_cast<std::size_t>(std::lround(trc.data_rate_hz));
  if (o.neutral_frames && window > trc.frameCount())
    throw InputError(src, "--neutral-frames " + std::to_string(window) +
                              " is longer than the data (" + std::to_string(trc.frameCount()) +
                              " frames)");
  window = std::clamp<std::size_t>(window, 1, trc.frameCount());

  if (o.carriers_path) {
    const auto defs = loadCarriersJson(*o.carriers_path);
    config.distal = definitionFromJson(defs, o.distal, distal_cols.size(), *o.carriers_path, src);
    if (o.proximal)
      config.proximal =
          definitionFromJson(defs, *o.proximal, proximal_cols.size(), *o.carriers_path, src);
  } else {
    config.distal = definitionFromWindow(trc, o.distal, distal_cols, window, src);
    if (o.proximal)
      config.proximal = definitionFromWindow(trc, *o.proximal, proximal_cols, window, src);
  }
  for (const auto* def : {&config.distal, config.proximal ? &*config.proximal : nullptr})
    if (def)
      for (const auto& w : checkCarrierDefinition(*def))
        std::fprintf(stderr, "romscope: warning: %s\n", w.c_str());

  MeasurementPipeline pipeline(config);
  pipeline.beginNeutral();
  for (std::size_t f = 0; f < window; ++f) {
    const auto d = observe(trc, f, distal_cols);
    if (o.proximal) {
      const auto p = observe(trc, f, proximal_cols);
      pipeline.addNeutral(d, &p);
    } else {
      pipeline.addNeutral(d);
    }
  }
  if (!pipeline.finishNeutral())
    throw InputError(src, "no frame of the neutral window (frames 1–" + std::to_string(window) +
                              ") shows 3 or more markers of every carrier");

  std::FILE* out = stdout;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(nullptr, &std::fclose);
  if (o.output != "-") {
    file.reset(std::fopen(o.output.c_str(), "wb"));
    if (!file)
      throw InputError(o.output, std::string("cannot open for writing: ") + std::strerror(errno));
    out = file.get();
  }
  AngleCsvWriter csv(out, preset ? &*preset : nullptr, o.proximal.has_value());
  csv.writeHeader();
  long valid = 0, locked = 0;
  for (std::size_t f = 0; f < trc.frameCount(); ++f) {
    const auto d = observe(trc, f, distal_cols);
    AngleFrame a;
    if (o.proximal) {
      const auto p = observe(trc, f, proximal_cols);
      a = pipeline.process(d, &p, trc.frame_numbers[f], trc.times_s[f]);
    } else {
      a = pipeline.process(d, nullptr, trc.frame_numbers[f], trc.times_s[f]);
    }
    valid += a.valid ? 1 : 0;
    locked += a.gimbal_lock ? 1 : 0;
    csv.writeRow(trc.frame_numbers[f], trc.times_s[f], a);
  }
  if (!csv.flush())
    throw InputError(o.output, std::string("write failed: ") + std::strerror(errno));
  if (file && std::fclose(file.release()) != 0)
    throw InputError(o.output, std::string("write failed: ") + std::strerror(errno));

  const NeutralPose& n = pipeline.neutralDistal();
  std::fprintf(stderr, "romscope analyze: %s: %zu frames, %ld valid (%.1f %%), sequence %s%s%s\n",
               src.c_str(), trc.frameCount(), valid, 100.0 * valid / trc.frameCount(),
               pipeline.sequence().name().c_str(), preset ? ", " : "",
               preset ? preset->name.c_str() : "");
  std::fprintf(stderr, "  neutral: %d frames, stillness %.3f°%s\n", n.frames, n.stillness_deg,
               n.stillness_deg > 2.0 ? " (the segment moved during the neutral window)" : "");
  if (locked)
    std::fprintf(stderr, "  gimbal lock in %ld frames (angle 3 set to 0 there)\n", locked);
  if (preset && !preset->note.empty()) std::fprintf(stderr, "  note: %s\n", preset->note.c_str());
  std::fprintf(stderr, "  ROM:\n");
  printRom(pipeline, preset ? &*preset : nullptr);
  return kExitOk;
}

}  // namespace

int runAnalyze(const AnalyzeOptions& options) {
  try {
    return analyze(options);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "romscope analyze: %s\n", e.what());
    return kExitUsage;
  } catch (const InputError& e) {
    std::fprintf(stderr, "romscope analyze: %s\n", e.what());
    return kExitData;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "romscope analyze: %s\n", e.what());
    return kExitData;
  }
}

}  // namespace romscope::app
