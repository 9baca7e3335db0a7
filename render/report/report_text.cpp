#include "render/report/report_text.h"

#include <map>
#include <utility>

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
    "romscope verify FILE.pdf recomputes this from the store and the recordings.",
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
    "frames"};

const ReportLabels kChinese = {"关节活动度检查报告",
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
                               "romscope verify FILE.pdf 可依据数据库与记录文件重新计算此值。",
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
                               "帧"};

}  // namespace

const ReportLabels& labels(Lang lang) {
  return lang == Lang::Zh ? kChinese : kEnglish;
}

std::string jointLabel(Lang lang, Joint joint) {
  if (lang == Lang::En) return std::string(jointName(joint));
  static const char* zh[] = {"颈部",   "腰部",   "肩关节", "肘关节",
                             "腕关节", "髋关节", "膝关节", "踝关节"};
  return zh[static_cast<int>(joint)];
}

std::string sideLabel(Lang lang, Side side) {
  if (lang == Lang::En) return side == Side::Right ? "Right" : "Left";
  return side == Side::Right ? "右" : "左";
}

std::string sideJointLabel(Lang lang, Side side, Joint joint) {
  return sideLabel(lang, side) + (lang == Lang::Zh ? "" : " ") + jointLabel(lang, joint);
}

std::string directionLabel(Lang lang, Joint joint, const std::string& slug) {
  if (lang == Lang::En) {
    std::string out = slug;
    for (char& c : out)
      if (c == '_') c = ' ';
    return out;
  }
  const bool sagittal_forward = joint == Joint::Shoulder || joint == Joint::Hip ||
                                joint == Joint::Neck || joint == Joint::Waist;
  static const std::map<std::string, std::string> zh = {{"abduction", "外展"},
                                                        {"adduction", "内收"},
                                                        {"internal_rotation", "内旋"},
                                                        {"external_rotation", "外旋"},
                                                        {"radial_deviation", "桡偏"},
                                                        {"ulnar_deviation", "尺偏"},
                                                        {"dorsiflexion", "背屈"},
                                                        {"plantarflexion", "跖屈"},
                                                        {"pronation", "旋前"},
                                                        {"supination", "旋后"},
                                                        {"inversion", "内翻"},
                                                        {"eversion", "外翻"},
                                                        {"right_lateral_flexion", "右侧屈"},
                                                        {"left_lateral_flexion", "左侧屈"},
                                                        {"right_rotation", "右旋"},
                                                        {"left_rotation", "左旋"}};
  if (slug == "flexion") return joint == Joint::Wrist ? "掌屈" : sagittal_forward ? "前屈" : "屈曲";
  if (slug == "extension")
    return joint == Joint::Wrist ? "背伸" : sagittal_forward ? "后伸" : "伸展";
  const auto it = zh.find(slug);
  return it != zh.end() ? it->second : slug;
}

}  // namespace romscope::report
