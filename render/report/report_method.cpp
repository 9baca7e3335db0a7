#include "render/report/report_method.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/joints/catalogue.h"
#include "render/report/report_text.h"

namespace romscope::report {
namespace {

using json = nlohmann::json;

std::string markerCount(const json& carrier, bool zh) {
  const auto markers = carrier.contains("markers_mm") && carrier["markers_mm"].is_array()
                           ? carrier["markers_mm"].size()
                       : carrier.contains("labels") && carrier["labels"].is_array()
                           ? carrier["labels"].size()
                           : 0;
  if (markers == 0) return "";
  return zh ? "（" + std::to_string(markers) + " 个标记球）"
            : " (" + std::to_string(markers) + " markers)";
}

// The carriers the exam's carriers JSON names, else (a calibrated exam measured before romscope
// kept them) those of its calibrations' segments of this joint.
std::string carriersLine(const ExamRecord& exam, bool zh) {
  const json j = json::parse(exam.carriers_json, nullptr, false);
  std::string names;
  if (j.is_object() && j.contains("carriers") && j["carriers"].is_array())
    for (const json& c : j["carriers"]) {
      if (!c.is_object() || !c.contains("name") || !c["name"].is_string()) continue;
      names += (names.empty() ? ""
                : zh          ? "，"
                              : ", ") +
               c["name"].get<std::string>() + markerCount(c, zh);
    }
  if (!names.empty()) return (zh ? "标记架：" : "Carriers: ") + names;
  const JointPreset preset = jointPreset(exam.joint, exam.side);
  for (const CalibrationUsed* cal : {&exam.calibration, &exam.other_side_calibration}) {
    const json c = json::parse(cal->json, nullptr, false);
    if (!c.is_object() || !c.contains("segments") || !c["segments"].is_array()) continue;
    for (const json& s : c["segments"]) {
      if (!s.is_object() || !s.contains("carrier") || !s["carrier"].is_string()) continue;
      const std::string segment = s.value("segment", "");
      if (segment != preset.proximal_segment && segment != preset.distal_segment) continue;
      const std::string item = s["carrier"].get<std::string>() + markerCount(s, zh);
      const std::string on =
          zh ? "，" + segmentLabel(Language::Chinese, segment) : " on the " + segment;
      if (names.find(item) == std::string::npos)
        names += (names.empty() ? "" : zh ? "；" : "; ") + item + on;
    }
  }
  if (names.empty()) return zh ? "标记架：未记录" : "Carriers: not recorded";
  return (zh ? "标记架（取自标定文件）：" : "Carriers (from the calibration): ") + names;
}

// The zero a calibrated exam's angles were read from, as measure keeps it in the carriers JSON.
std::string zeroLine(const ExamRecord& exam, bool zh) {
  const json j = json::parse(exam.carriers_json, nullptr, false);
  const std::string zero = j.is_object() && j.contains("zero") && j["zero"].is_string()
                               ? j["zero"].get<std::string>()
                               : "";
  if (zero == "anatomical")
    return zh ? "零位：解剖零位（各节段解剖坐标系重合时各角为 0）"
              : "Zero: the anatomical zero (every angle 0 where the segments' anatomical frames "
                "coincide)";
  if (zero == "static")
    return zh ? "零位：标定时的静态姿势（静态试验中的体位为 0）"
              : "Zero: the calibration's static pose (the pose of the static trial reads 0)";
  return zh ? "零位：未记录（解剖零位或标定静态姿势，记录未保存所用的一种）"
            : "Zero: not recorded (the anatomical zero or the calibration's static pose; the "
              "exam does not say which)";
}

// A calibration method as CAL.json words it ("ISB femur (HJC, LE, ME); medio-lateral axis …"),
// in Chinese: the phrases romscope's calibration writes, landmark codes kept.
std::string methodText(const std::string& method, bool zh) {
  if (!zh) return method;
  static const std::pair<const char*, const char*> kPhrases[] = {
      {"; medio-lateral axis and distal centre from the SARA hinge axis",
       "；内外侧轴与远端中心取自 SARA 功能铰链轴"},
      {"; non-ISB, axes as the forearm's: zero = hand in line",
       "；非 ISB 定义，轴同前臂：手与前臂成一直线为零位"},
      {"; zero = the static pose", "；零位为静态姿势"},
      {"; Frankfort plane, romscope's convention", "；法兰克福平面，romscope 约定"},
      {" (or a hip centre method)", "（或髋关节中心估计法）"},
      {"ISB calcaneus = tibia frame at the static trial",
       "ISB 跟骨坐标系（取静态试验时的胫骨坐标系）"},
      {"ISB pelvis", "ISB 骨盆坐标系"},
      {"ISB femur", "ISB 股骨坐标系"},
      {"ISB tibia", "ISB 胫骨坐标系"},
      {"ISB humerus", "ISB 肱骨坐标系"},
      {"ISB forearm", "ISB 前臂坐标系"},
      {"ISB thorax", "ISB 胸廓坐标系"},
      {"hand (", "手坐标系 ("},
      {"head (", "头部坐标系 ("},
  };
  std::string out = method;
  for (const auto& [en, cn] : kPhrases)
    for (auto at = out.find(en); at != std::string::npos; at = out.find(en, at + 1))
      out.replace(at, std::string(en).size(), cn);
  return out;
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
    const std::string method = methodText(s.value("method", ""), zh);
    out->push_back(
        (zh ? "  标记架 " : "  carrier ") + carrier + " → " +
        segmentLabel(zh ? Language::Chinese : Language::English, segment) +
        (mis >= 0 ? (zh ? "，与解剖轴偏差 " : ", off the anatomical axes by ") + std::string(buf)
                  : "") +
        (method.empty() ? ""
         : zh           ? "（" + method + "）"
                        : " (" + method + ")"));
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
                    : zeroLine(exam, zh));
  out.push_back(zh ? "评定：《人体损伤致残程度分级》(2016) 附录 C.7：被动活动度 × 肌力 → 功能丧失 "
                     "%，减去健侧（注 3）"
                   : "Grading: CN-2016 Appendix C.7: passive ROM × muscle grade → loss %, the "
                     "contralateral joint's loss subtracted (note 3)");
  return out;
}

}  // namespace romscope::report
