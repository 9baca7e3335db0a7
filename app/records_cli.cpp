#include "app/records_cli.h"

#include "app/number_checks.h"

namespace romscope::app {
namespace {

constexpr const char* kDbHelp =
    "Store: an SQLite file or postgresql://USER@HOST:PORT/DBNAME (default: $ROMSCOPE_DB, else "
    "$XDG_DATA_HOME/romscope/romscope.db)";

void addSubject(CLI::App& cli, RecordsCli* r) {
  auto* subject = cli.add_subcommand("subject", "Subjects in the store (pseudonymous IDs)");
  subject->require_subcommand(1);
  auto* add = subject->add_subcommand("add", "Add a subject");
  add->add_option("id", r->subject.id, "Pseudonymous ID: 1-64 of A-Z a-z 0-9 . _ -")->required();
  add->add_option("--name", r->subject.name, "Name (optional personal data)");
  add->add_option("--sex", r->subject.sex, "F or M");
  add->add_option("--birth-year", r->subject.birth_year, "Year of birth");
  add->add_option("--notes", r->subject.notes, "Free text");
  auto* list = subject->add_subcommand("list", "List the subjects");
  list->add_flag("--json", r->subject.json, "JSON instead of a table");
  auto* del = subject->add_subcommand(
      "delete", "Remove a subject's personal data and recordings (the ID, exams and audit stay)");
  del->add_option("id", r->subject.id, "Subject ID")->required();
  for (auto* c : {add, list, del}) {
    c->add_option("--db", r->subject.db, kDbHelp);
    r->subject_cmds.push_back(c);
  }
}

void addExam(CLI::App& cli, RecordsCli* r) {
  auto* exam = cli.add_subcommand("exam", "Exams in the store");
  exam->require_subcommand(1);
  auto* list = exam->add_subcommand("list", "List exams");
  list->add_option("--subject", r->exam.subject, "Only this subject's");
  list->add_flag("--json", r->exam.json, "JSON instead of a table");
  auto* limit = list->add_option("--limit", r->exam.limit,
                                 "The latest N exams (default: 100 in the table, all as JSON)")
                    ->check(CLI::PositiveNumber);
  list->add_flag("--all", r->exam.all, "Every exam, however many")->excludes(limit);
  auto* show = exam->add_subcommand("show", "One exam: both sides side by side, what is missing");
  show->add_option("id", r->exam.id, "Exam ID")->required();
  show->add_flag("--json", r->exam.json, "JSON instead of text");
  auto* exp = exam->add_subcommand("export", "One exam as JSON (with its calibration) or CSV");
  exp->add_option("id", r->exam.id, "Exam ID")->required();
  exp->add_flag("--json", r->exam.json, "JSON");
  exp->add_flag("--csv", r->exam.csv, "CSV, one row per trial and direction");
  exp->add_option("--output", r->exam.output, "File (default: standard output)");
  for (auto* c : {list, show, exp}) {
    c->add_option("--db", r->exam.db, kDbHelp);
    r->exam_cmds.push_back(c);
  }
}

void addHistoryAndDb(CLI::App& cli, RecordsCli* r) {
  auto* h = cli.add_subcommand("history", "A subject's ROM per direction over sessions");
  h->add_option("--subject", r->history.subject, "Subject ID")->required();
  h->add_option("--joint", r->history.joint, "Joint")->required();
  h->add_option("--side", r->history.side, "left or right")->required();
  h->add_flag("--json", r->history.json, "JSON instead of a table");
  h->add_option("--plot", r->history.plot, "Also draw it as a PNG");
  h->add_option("--db", r->history.db, kDbHelp);
  r->history_cmd = h;
  auto* db = cli.add_subcommand("db", "The store itself");
  db->require_subcommand(1);
  auto* verify = db->add_subcommand(
      "verify", "Integrity check, the audit chain and every row against its audited digest");
  auto* info = db->add_subcommand("info", "Where the store is, its schema version and size");
  for (auto* c : {verify, info}) {
    c->add_option("--db", r->db.db, kDbHelp);
    r->db_cmds.push_back(c);
  }
}

}  // namespace

void addRecordsCommands(CLI::App& cli, RecordsCli* records) {
  addSubject(cli, records);
  addExam(cli, records);
  addHistoryAndDb(cli, records);
}

void addMeasureRecordOptions(CLI::App* m, MeasureOptions* o) {
  m->add_option("--stillness-deg", o->stillness_deg,
                "Neutral: the still window restarts on more motion than this (default 1.5)")
      ->check(finiteIn(0.1, 90, "°"));
  auto* subject = m->add_option("--subject", o->subject,
                                "Keep the exam in the store for this subject (saved at the end "
                                "and on Ctrl-C); needs --joint");
  m->add_option("--exam", o->exam_id,
                "Add this side's trials to exam ID (the other side of a bilateral exam)")
      ->needs(subject);
  m->add_flag("--passive", o->passive, "The examiner moves the limb (passive ROM)")->needs(subject);
  m->add_option("--muscle", o->muscle, "Muscle grade per direction, e.g. flexion=M4,extension=M5")
      ->needs(subject);
  m->add_option("--directions", o->directions,
                "Directions this trial covers, e.g. flexion,extension (default: all)");
  m->add_option("--protocol", o->protocol, "unilateral (default) or bilateral (new exams)")
      ->check(CLI::IsMember({"unilateral", "bilateral"}))
      ->needs(subject);
  m->add_option("--examiner", o->examiner, "Who examines (default: the login name)");
  m->add_flag("--overwrite", o->overwrite,
              "--record may replace an existing recording (default: refused)");
  m->add_option("--db", o->db,
                "Store (default: $ROMSCOPE_DB, else $XDG_DATA_HOME/romscope/romscope.db)");
}

}  // namespace romscope::app
