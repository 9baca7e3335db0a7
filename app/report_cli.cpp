#include "app/report_cli.h"

namespace romscope::app {

CLI::App* addReportCommand(CLI::App& cli, ReportOptions* o) {
  auto* report = cli.add_subcommand(
      "report", "Stored exams as a signed-off A4 PDF: ROM per direction, grading, audit");
  report
      ->add_option("exams", o->exam_ids,
                   "Exam IDs (romscope exam list), of one subject: a section per joint")
      ->required();
  report->add_option("--lang", o->lang, "en (default) or zh");
  report->add_option("--standard", o->standard, "cn2016 (default) or aaos (% of normal)");
  report->add_option("--output", o->output, "The PDF to write")->required();
  report->add_option("--settings", o->settings,
                     "JSON with institution, department, address, examiner, reviewer "
                     "(default: ~/.config/romscope/report.json when it exists)");
  report->add_option("--sign-key", o->sign_key,
                     "The institution's PKCS#12 (.p12) to sign with, its password from "
                     "$ROMSCOPE_SIGN_PASSWORD or asked (default: the store's own key, made "
                     "beside it on first use)");
  report->add_option("--db", o->db,
                     "Store: an SQLite path or postgresql://USER@HOST:PORT/DB (default "
                     "$ROMSCOPE_DB, else ~/.local/share/romscope/romscope.db)");
  return report;
}

CLI::App* addVerifyCommand(CLI::App& cli, VerifyOptions* o) {
  auto* verify = cli.add_subcommand(
      "verify",
      "Whether a report is the signed file this store issued, untouched, and whether the data "
      "behind it still hold (exit 0: all hold; 1: not)");
  verify->add_option("file", o->pdf, "The report PDF")->required();
  verify->add_option("--db", o->db, "Store (as for report)");
  return verify;
}

}  // namespace romscope::app
