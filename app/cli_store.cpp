// The store's commands (subject, exam, history, db), grade, report and verify: their runners
// (cli_command.h); their options are declared by records_cli, grade_cli and report_cli.
#include <cstddef>
#include <memory>

#include <CLI/CLI.hpp>

#include "app/cli_command.h"
#include "app/commands.h"
#include "app/grade_cli.h"
#include "app/records_cli.h"
#include "app/report_cli.h"

namespace romscope::app {

namespace {

// Each action subcommand (subject add, exam show, …) runs its family's command with its action.
template <class Options>
void addActions(CommandTable& table, const std::shared_ptr<RecordsCli>& records,
                const std::vector<CLI::App*>& subcommands, const char* name,
                Options RecordsCli::*options, int (*run)(const Options&)) {
  for (CLI::App* sub : subcommands) {
    table.add(sub, name, [records, sub, options, run] {
      Options& o = (*records).*options;
      o.action = sub->get_name();
      return run(o);
    });
  }
}

}  // namespace

void addStoreCommands(CLI::App& cli, CommandTable& table) {
  const auto records = std::make_shared<RecordsCli>();
  addRecordsCommands(cli, records.get());
  addActions(table, records, records->subject_cmds, "subject", &RecordsCli::subject, runSubject);
  addActions(table, records, records->exam_cmds, "exam", &RecordsCli::exam, runExam);
  table.add(records->history_cmd, "history", [records] { return runHistory(records->history); });
  addActions(table, records, records->db_cmds, "db", &RecordsCli::db, runDb);

  const auto grade = std::make_shared<GradeOptions>();
  table.add(addGradeCommand(cli, grade.get()), "grade", [grade] { return runGrade(*grade); });
  const auto report = std::make_shared<ReportOptions>();
  table.add(addReportCommand(cli, report.get()), "report", [report] { return runReport(*report); });
  const auto verify = std::make_shared<VerifyOptions>();
  table.add(addVerifyCommand(cli, verify.get()), "verify", [verify] { return runVerify(*verify); });
}

}  // namespace romscope::app
