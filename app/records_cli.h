#pragma once
// The command line of the subject/exam store: subject, exam, history, db, and the options that
// make `measure` keep its exam (--subject …).
#include <vector>

#include <CLI/CLI.hpp>

#include "app/commands.h"

namespace romscope::app {

struct RecordsCli {
  SubjectOptions subject;
  ExamOptions exam;
  HistoryOptions history;
  DbOptions db;
  std::vector<CLI::App*> subject_cmds, exam_cmds, db_cmds;
  CLI::App* history_cmd = nullptr;
};

void addRecordsCommands(CLI::App& cli, RecordsCli* records);
void addMeasureRecordOptions(CLI::App* measure, MeasureOptions* options);
// The exit code when one of the records commands was given.

}  // namespace romscope::app
