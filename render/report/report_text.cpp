#include "render/report/report_text.h"

#include <cctype>
#include <cstdio>
#include <utility>

#include "core/joints/vocabulary.h"

namespace romscope::report {
namespace {

const ReportLabels kEnglish = {
    "Joint range-of-motion examination report",
    "Subject",
    "ID",
    "Name",
    "Sex",
    "Born",
    "Exam",
    "Date",
    "Examiner",
    "Joint",
    "Protocol",
    "one side",
    "both sides",
    "Injured side",
    "Contralateral side",
    "Device",
    "Software",
    "Method",
    "Range of motion per direction (best trial; degrees)",
    "Direction",
    "Active",
    "Passive",
    "Normal",
    "% normal",
    "Contralat.",
    "Band",
    "Muscle",
    "Loss %",
    "±SD",
    "borderline",
    "Passive ROM against normal and the contralateral side",
    "bar: injured side, passive · tick: contralateral · frame: normal range",
    "Grading",
    "Not graded",
    "Joint function loss",
    "Contralateral joint loss",
    "Net loss (injured − contralateral)",
    "Clauses reached",
    "none (below the lowest clause)",
    "Notes",
    "Trials",
    {"side", "direction", "mode", "trial", "min", "max", "ROM", "valid"},
    "Audit",
    "Recording",
    "no recording kept",
    "Data SHA-256",
    "romscope verify FILE.pdf recomputes this from the store and the recordings, and checks the "
    "file's digital signature (pdfsig FILE.pdf checks the signature alone).",
    "This file carries a PDF digital signature (adbe.pkcs7.detached, SHA-256) by the certificate",
    "Signatures",
    "Examiner",
    "Reviewer",
    "Date",
    "Generated",
    "page",
    "—",
    "confined",
    "Angle–time plot of each trial",
    "No angle–time trace was kept for these trials (measured before romscope kept traces).",
    "s",
    "trial",
    "frames",
    "S/N",
    "Firmware",
    "±SD = 2 × the predicted SD. * confined (CN-2016 C.7 note 2).",
    "note (2)"};

const ReportLabels kChinese = {
    "关节活动度检查报告",
    "被检者",
    "编号",
    "姓名",
    "性别",
    "出生年份",
    "检查",
    "日期",
    "检查人",
    "关节",
    "方案",
    "单侧",
    "双侧",
    "伤侧",
    "健侧",
    "设备",
    "软件",
    "方法",
    "各方向关节活动度（最佳一次；度）",
    "方向",
    "主动",
    "被动",
    "正常值",
    "占正常 %",
    "健侧",
    "档位",
    "肌力",
    "丧失 %",
    "±SD",
    "临界",
    "被动活动度与正常值及健侧对比",
    "条：伤侧被动 · 刻线：健侧 · 框：正常范围",
    "评定",
    "未评定",
    "关节功能丧失",
    "健侧关节功能丧失",
    "净丧失（伤侧 − 健侧）",
    "达到的条款",
    "无（未达最低条款）",
    "说明",
    "各次测量",
    {"侧别", "方向", "方式", "次", "最小", "最大", "活动度", "有效"},
    "审计",
    "记录文件",
    "未保存记录文件",
    "数据 SHA-256",
    "romscope verify FILE.pdf 可依据数据库与记录文件重新计算此值，并检查本文件的"
    "数字签名（pdfsig FILE.pdf 仅检查签名）。",
    "本文件带有 PDF 数字签名（adbe.pkcs7.detached，SHA-256），签名证书",
    "签名",
    "检查人",
    "审核人",
    "日期",
    "生成时间",
    "页",
    "—",
    "单侧受限",
    "各次测量的角度–时间曲线",
    "这些测量未保存角度–时间曲线（在 romscope 保存曲线之前测得）。",
    "秒",
    "第{}次",
    "帧",
    "序列号",
    "固件版本",
    "±SD：预测标准差的 2 倍。* 单侧受限（C.7 注 2）。",
    "注 2"};

}  // namespace

const ReportLabels& labels(Language lang) {
  return lang == Language::Chinese ? kChinese : kEnglish;
}

// Joints, sides and directions are the shared vocabulary's (core/joints/vocabulary.h): the report
// capitalises the English side and writes the long Chinese joint name ("肘关节").
std::string jointLabel(Language lang, Joint joint) {
  return std::string(romscope::jointLabel(joint, lang));
}

std::string sideLabel(Language lang, Side side) {
  std::string out(romscope::sideLabel(side, lang));
  if (lang == Language::English) out[0] = static_cast<char>(std::toupper(out[0]));
  return out;
}

std::string sideJointLabel(Language lang, Side side, Joint joint) {
  return sideLabel(lang, side) + (lang == Language::Chinese ? "" : " ") + jointLabel(lang, joint);
}

std::string directionLabel(Language lang, Joint joint, const std::string& slug) {
  return romscope::directionLabel(joint, slug, lang);
}

std::string sexLabel(Language lang, char sex) {
  if (lang == Language::Chinese && (sex == 'F' || sex == 'f')) return "女";
  if (lang == Language::Chinese && (sex == 'M' || sex == 'm')) return "男";
  return std::string(1, sex);
}

std::string standardLabel(Language lang, Standard standard) {
  if (standard == Standard::Aaos)
    return lang == Language::Chinese ? "美国骨科医师学会正常值（AAOS）" : "AAOS normal ranges";
  return lang == Language::Chinese ? "《人体损伤致残程度分级》（2016）附录 C.7"
                                   : "CN-2016 Appendix C.7";
}

std::string deviceLabel(Language lang, const std::string& model) {
  if (lang == Language::English) return model;
  const std::string emulator = "romscope emulator (", recording = "recording of ";
  if (model.rfind(emulator, 0) == 0 && model.back() == ')')
    return "romscope 仿真器（" + model.substr(emulator.size(), model.size() - emulator.size() - 1) +
           "）";
  if (model.rfind(recording, 0) == 0) return "记录文件：" + model.substr(recording.size());
  return model;
}

std::string segmentLabel(Language lang, const std::string& segment) {
  return romscope::segmentLabel(segment, lang);
}

const AaosLabels& aaosLabels(Language lang) {
  static const AaosLabels en = {
      "Grading: AAOS (American Academy of Orthopaedic Surgeons, normal ranges via Norkin & "
      "White): each direction's passive reading from the neutral zero as a % of its normal range "
      "and of the contralateral side's; the elbow's and knee's extension as the deficit short of "
      "full extension. No loss % and no disability clause.",
      "Reading",
      "AAOS normal",
      "% of normal",
      "Deficit",
      "% of contra.",
      "Reading: the end position from the zero (passive, else active); % of normal from the "
      "passive reading where there is one. ±SD = 2 × predicted SD."};
  static const AaosLabels zh = {
      "评定：美国骨科医师学会（AAOS）正常值（据 Norkin 与 "
      "White）：各方向被动活动度自中立零位起的读数，"
      "以占正常范围及占健侧的百分比表示；肘、膝关节伸展以距完全伸直的欠缺度数表示。不计功能丧失 %，"
      "不对应伤残条款。",
      "读数",
      "AAOS 正常值",
      "占正常 %",
      "伸展欠缺",
      "占健侧 %",
      "读数：自零位起的终末位置（被动，无则主动）；占正常 % 以被动读数计。±SD = 2 × 预测标准差。"};
  return lang == Language::Chinese ? zh : en;
}

std::string misalignmentLabel(Language lang, const std::string& trial, double range_deg,
                              double limit_deg, double driven_deg) {
  char buf[512];
  if (lang == Language::Chinese)
    std::snprintf(
        buf, sizeof buf,
        "%s：未驱动的角度摆动 %.1f°（上限 %.1f°），而驱动的角度扫过 %.1f°：载体很可能与解剖"
        "结构未对齐，读数不确定；解剖标定可消除此误差。",
        trial.c_str(), range_deg, limit_deg, driven_deg);
  else
    std::snprintf(buf, sizeof buf,
                  "%s: an undriven angle swung %.1f° (limit %.1f°) while the driven one swept "
                  "%.1f°: the carriers are probably misaligned with the anatomy and the readings "
                  "are uncertain; an anatomical calibration removes it.",
                  trial.c_str(), range_deg, limit_deg, driven_deg);
  return buf;
}

const char* uncertainReadingLabel(Language lang) {
  return lang == Language::Chinese ? "读数不确定" : "reading uncertain";
}

}  // namespace romscope::report
