#include "render/report/report_method.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/joints/catalogue.h"

namespace romscope::report {
namespace {

using json = nlohmann::json;

std::string carriersLine(const ExamRecord& exam, bool zh) {
  const json j = json::parse(exam.carriers_json, nullptr, false);
  std::string names;
  if (j.is_object() && j.contains("carriers") && j["carriers"].is_array())
    for (const json& c : j["carriers"]) {
      if (!c.is_object() || !c.contains("name") || !c["name"].is_string()) continue;
      std::string item = c["name"].get<std::string>();
      const auto markers = c.contains("markers_mm") && c["markers_mm"].is_array()
                               ? c["markers_mm"].size()
                           : c.contains("labels") && c["labels"].is_array() ? c["labels"].size()
                                                                            : 0;
      if (markers > 0) item += " (" + std::to_string(markers) + (zh ? " 个标记球)" : " markers)");
      names += (names.empty() ? "" : ", ") + item;
    }
  if (names.empty()) return zh ? "标记架：未记录" : "Carriers: not recorded";
  return (zh ? "标记架：" : "Carriers: ") + names;
}

// One side's calibration: its SHA-256 and each carrier's misalignment. `label` names the side
// in a bilateral exam ("Right side: "), empty otherwise.
void calibrationLines(const CalibrationUsed& c, const std::string& label, bool zh,
                      std::vector<std::string>* out) {
  if (c.empty()) {
    out->push_back(label + (zh ? "未做解剖标定：角度取自标记架坐标系，相对于中立位"
                               : "No anatomical calibration: angles between the carriers' own "
                                 "frames, relative to the neutral pose (carriers taken as mounted "
                                 "along the segments)"));
    return;
  }
  out->push_back(label +
                 (zh ? "解剖标定（CAST，ISB 坐标系）SHA-256 "
                     : "Anatomical calibration (CAST, ISB frames), SHA-256 ") +
                 c.sha256.substr(0, 16) + "…");
  const json j = json::parse(c.json, nullptr, false);
  if (!j.is_object() || !j.contains("segments") || !j["segments"].is_array()) return;
  for (const json& s : j["segments"]) {
    if (!s.is_object()) continue;
    const std::string carrier = s.value("carrier", "?"), segment = s.value("segment", "?");
    const double mis = s.contains("misalignment_deg") && s["misalignment_deg"].is_number()
                           ? s["misalignment_deg"].get<double>()
                           : -1;
    char buf[64] = "";
    if (mis >= 0) std::snprintf(buf, sizeof buf, "%.1f°", mis);
    out->push_back(
        (zh ? "  标记架 " : "  carrier ") + carrier + " → " + segment +
        (mis >= 0 ? (zh ? "，与解剖轴偏差 " : ", off the anatomical axes by ") + std::string(buf)
                  : "") +
        " (" + s.value("method", "") + ")");
  }
}

// Each side's calibration; a bilateral exam saved before schema version 4 kept only the
// injured side's, and says so for the other.
std::vector<std::string> calibrationLines(const ExamRecord& exam, bool zh) {
  std::vector<std::string> out;
  if (exam.protocol != Protocol::Bilateral) {
    calibrationLines(exam.calibration, "", zh, &out);
    return out;
  }
  for (const Side side : {exam.side, otherSide(exam.side)}) {
    const bool injured = side == exam.side;
    const std::string label = zh ? std::string(injured ? "伤侧（" : "健侧（") +
                                       (side == Side::Left ? "左" : "右") + "）："
                                 : std::string(injured ? "Injured side (" : "Other side (") +
                                       std::string(sideName(side)) + "): ";
    calibrationLines(calibrationOf(exam, side), label, zh, &out);
  }
  return out;
}

}  // namespace

std::vector<std::string> methodLines(const ExamRecord& exam, bool zh) {
  std::vector<std::string> out;
  out.push_back(carriersLine(exam, zh));
  for (std::string& line : calibrationLines(exam, zh)) out.push_back(std::move(line));
  const JointPreset preset = jointPreset(exam.joint, exam.side);
  std::string angles;
  for (const ClinicalAngle& a : preset.angles)
    angles += (angles.empty() ? "" : ", ") + (zh ? a.name_zh : a.name);
  out.push_back(
      (zh ? "角度序列 " : "Angle sequence ") + preset.sequence.name() + " (" + angles + ")" +
      (preset.mirror
           ? (zh ? "；左侧按矢状面镜像" : "; the left side mirrored in the sagittal plane")
           : ""));
  out.push_back(exam.calibration.empty() && exam.other_side_calibration.empty()
                    ? (zh ? "中立位：关节静止（romscope 静止规则）时各帧的平均"
                          : "Neutral: the mean pose of a still window (romscope's stillness rule)")
                    : (zh ? "零位：解剖零位或标定静态姿势"
                          : "Zero: the anatomical zero or the calibration's static pose"));
  out.push_back(zh ? "评定：《人体损伤致残程度分级》(2016) 附录 C.7：被动活动度 × 肌力 → 功能丧失 "
                     "%，减去健侧（注 3）"
                   : "Grading: CN-2016 Appendix C.7: passive ROM × muscle grade → loss %, the "
                     "contralateral joint's loss subtracted (note 3)");
  return out;
}

}  // namespace romscope::report
