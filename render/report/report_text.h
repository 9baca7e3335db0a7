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
};

const ReportLabels& labels(Lang lang);
std::string jointLabel(Lang lang, Joint joint);
std::string sideLabel(Lang lang, Side side);
std::string sideJointLabel(Lang lang, Side side, Joint joint);  // "Right elbow", "右肘关节"
std::string directionLabel(Lang lang, Joint joint, const std::string& slug);

}  // namespace romscope::report
