#pragma once
// The report's words in English and Chinese: labels, joints, sides, directions.
#include <string>

#include "core/exam/exam_record.h"
#include "render/report/exam_report.h"

namespace romscope::report {

struct ReportLabels {
  const char* title;
  const char* subject;
  const char* subject_id;
  const char* name;
  const char* sex;
  const char* birth_year;
  const char* exam;
  const char* exam_date;
  const char* examiner;
  const char* joint;
  const char* protocol;
  const char* unilateral;
  const char* bilateral;
  const char* injured_side;
  const char* contralateral_side;
  const char* device;
  const char* software;
  const char* method;
  const char* rom_table;
  const char* direction;
  const char* active;
  const char* passive;
  const char* normal;
  const char* percent_normal;
  const char* contralateral;
  const char* band;
  const char* muscle;
  const char* loss;
  const char* sd;
  const char* borderline;
  const char* chart;
  const char* chart_legend;
  const char* grading;
  const char* grading_none;
  const char* joint_loss;
  const char* contralateral_loss;
  const char* net_loss;
  const char* clauses;
  const char* no_clause;
  const char* notes;
  const char* trials;
  const char* trial_columns[8];
  const char* audit;
  const char* recording;
  const char* no_recording;
  const char* data_hash;
  const char* verify_hint;
  const char* digital_signature;  // before the signing certificate's subject and fingerprint
  const char* signatures;
  const char* signature_examiner;
  const char* signature_reviewer;
  const char* signature_date;
  const char* generated;
  const char* page;
  const char* not_given;
  const char* confined;
  const char* traces;
  const char* traces_none;
  const char* seconds;
  const char* trial;
  const char* frames;
  // the device's identity and the ROM table's notes (no English left in the Chinese report)
  const char* serial;
  const char* firmware;
  const char* sd_note;     // the ±SD column and the * mark, under the ROM table
  const char* band_note2;  // the band of a confined direction (CN-2016 C.7 note 2)
};

const ReportLabels& labels(Language lang);
std::string jointLabel(Language lang, Joint joint);
std::string sideLabel(Language lang, Side side);
std::string sideJointLabel(Language lang, Side side, Joint joint);  // "Right elbow", "右肘关节"
std::string directionLabel(Language lang, Joint joint, const std::string& slug);
// Chinese: "F" → "女", "M" → "男"; English and other values as given.
std::string sexLabel(Language lang, char sex);
// "CN-2016", "《人体损伤致残程度分级》(2016)", "AAOS", …: the standard a grading follows.
std::string standardLabel(Language lang, Standard standard);
// The device as the exam names it, the words romscope itself adds translated: "romscope emulator
// (Polaris Vega)" → "romscope 仿真器（Polaris Vega）", "recording of X" → "记录文件：X".
std::string deviceLabel(Language lang, const std::string& model);
// "femur" → "股骨"; a name the report does not know is kept as given.
std::string segmentLabel(Language lang, const std::string& segment);

// The AAOS grading's words: its method statement and the ROM table's own columns.
struct AaosLabels {
  const char* method;
  const char* reading;
  const char* normal;
  const char* percent_normal;
  const char* deficit;
  const char* percent_contralateral;
  const char* note;  // under the table
};
const AaosLabels& aaosLabels(Language lang);
// The plausibility warning (core/exam/plausibility.h), and the mark of an uncertain reading.
std::string misalignmentLabel(Language lang, const std::string& trial, double range_deg,
                              double limit_deg, double driven_deg);
const char* uncertainReadingLabel(Language lang);

}  // namespace romscope::report
