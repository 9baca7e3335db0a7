// Reading exams back: whole records by ID range (exam(), verify, migrations).
#include <algorithm>

#include "core/records/rows.h"

namespace romscope::records {
namespace {

// Sets out from a parsed name, or notes the first name that does not parse.
template <class T>
void parsed(const std::optional<T>& value, T& out, const char* what, const std::string& text,
            std::string& problem) {
  if (value)
    out = *value;
  else if (problem.empty())
    problem = std::string("unknown ") + what + " \"" + text + "\"";
}

std::vector<LoadedExam> loadExamRows(Db& db, long long first, long long last) {
  std::vector<LoadedExam> out;
  ExamRecord e;
  long long id = 0;
  int count = 0;
  std::string joint, side, protocol;
  soci::statement st =
      (db.sql.prepare << "SELECT id, subject, started_at, ended_at, examiner, joint, side, "
                         "protocol, device_model, device_serial, device_firmware, "
                         "software_version, calibration_json, calibration_sha256, "
                         "carriers_json, notes, measurement_count FROM exams "
                         "WHERE id >= :first AND id <= :last ORDER BY id",
       soci::into(id), soci::into(e.subject), soci::into(e.started_at), soci::into(e.ended_at),
       soci::into(e.examiner), soci::into(joint), soci::into(side), soci::into(protocol),
       soci::into(e.device.model), soci::into(e.device.serial), soci::into(e.device.firmware),
       soci::into(e.software_version), soci::into(e.calibration.json),
       soci::into(e.calibration.sha256), soci::into(e.carriers_json), soci::into(e.notes),
       soci::into(count), soci::use(first), soci::use(last));
  st.execute();
  while (st.fetch()) {
    LoadedExam x{e, count, {}};
    x.record.id = id;
    parsed(parseJoint(joint), x.record.joint, "joint", joint, x.problem);
    parsed(parseSide(side), x.record.side, "side", side, x.problem);
    parsed(parseProtocol(protocol), x.record.protocol, "protocol", protocol, x.problem);
    out.push_back(std::move(x));
  }
  return out;
}

LoadedExam* byId(std::vector<LoadedExam>& exams, long long id) {
  const auto it =
      std::lower_bound(exams.begin(), exams.end(), id,
                       [](const LoadedExam& x, long long v) { return x.record.id < v; });
  return it != exams.end() && it->record.id == id ? &*it : nullptr;
}

void loadMeasurements(Db& db, std::vector<LoadedExam>& exams, long long first, long long last) {
  Measurement m;
  long long exam = 0, frames = 0;
  std::string side, mode;
  int muscle = 0, confined = 0;
  soci::indicator muscle_ind = soci::i_null;
  // version 1 has no quality columns: their version 2 defaults
  const std::string quality = db.version >= 2
                                  ? "valid_fraction, frames, confined, started_at, duration_s"
                                  : "0.0, 0, 0, '', 0.0";
  soci::statement st =
      (db.sql.prepare << "SELECT exam_id, side, direction, mode, trial, min_deg, max_deg, "
                         "rom_deg, sd_deg, muscle, " +
                             quality +
                             " FROM measurements WHERE exam_id >= :first AND exam_id <= :last "
                             "ORDER BY exam_id, id",
       soci::into(exam), soci::into(side), soci::into(m.direction), soci::into(mode),
       soci::into(m.trial), soci::into(m.min_deg), soci::into(m.max_deg), soci::into(m.rom_deg),
       soci::into(m.sd_deg), soci::into(muscle, muscle_ind), soci::into(m.valid_fraction),
       soci::into(frames), soci::into(confined), soci::into(m.started_at), soci::into(m.duration_s),
       soci::use(first), soci::use(last));
  st.execute();
  while (st.fetch()) {
    LoadedExam* x = byId(exams, exam);
    if (!x) continue;
    Measurement r = m;
    parsed(parseSide(side), r.side, "measurement side", side, x->problem);
    parsed(parseExamMode(mode), r.mode, "mode", mode, x->problem);
    r.muscle = muscle_ind == soci::i_ok ? std::optional(muscle) : std::nullopt;
    r.frames = static_cast<long>(frames);
    r.confined = confined != 0;
    x->record.measurements.push_back(std::move(r));
  }
}

void loadRecordings(Db& db, std::vector<LoadedExam>& exams, long long first, long long last) {
  if (db.version < 2) return;
  RecordingRef r;
  long long exam = 0, frames = 0;
  soci::statement st =
      (db.sql.prepare << "SELECT exam_id, path, sha256, frames FROM recordings "
                         "WHERE exam_id >= :first AND exam_id <= :last ORDER BY exam_id, id",
       soci::into(exam), soci::into(r.path), soci::into(r.sha256), soci::into(frames),
       soci::use(first), soci::use(last));
  st.execute();
  while (st.fetch()) {
    if (LoadedExam* x = byId(exams, exam)) {
      r.frames = static_cast<long>(frames);
      x->record.recordings.push_back(r);
    }
  }
}

// Version 4: the other side's calibration, read only where there is one (most exams have none).
void loadOtherSideCalibrations(Db& db, std::vector<LoadedExam>& exams, long long first,
                               long long last) {
  if (db.version < 4) return;
  long long exam = 0;
  CalibrationUsed c;
  soci::statement st =
      (db.sql.prepare << "SELECT id, other_side_calibration_json, other_side_calibration_sha256 "
                         "FROM exams WHERE id >= :first AND id <= :last AND "
                         "other_side_calibration_json <> '' ORDER BY id",
       soci::into(exam), soci::into(c.json), soci::into(c.sha256), soci::use(first),
       soci::use(last));
  st.execute();
  while (st.fetch())
    if (LoadedExam* x = byId(exams, exam)) x->record.other_side_calibration = c;
}

}  // namespace

std::vector<LoadedExam> loadExams(Db& db, std::int64_t first_id, std::int64_t last_id) {
  const long long first = first_id, last = last_id;
  std::vector<LoadedExam> exams = loadExamRows(db, first, last);
  if (exams.empty()) return exams;
  loadMeasurements(db, exams, first, last);
  loadRecordings(db, exams, first, last);
  loadTraces(db, exams, first, last);
  loadOtherSideCalibrations(db, exams, first, last);
  return exams;
}

}  // namespace romscope::records
