#include <iterator>

#include "core/records/rows.h"

namespace romscope::records {
namespace {

// The exams row's own values, as text where the record has an enum.
struct ExamColumns {
  std::string joint, side, protocol;
  int measurement_count = 0;
  explicit ExamColumns(const ExamRecord& e)
      : joint(jointName(e.joint)),
        side(sideName(e.side)),
        protocol(protocolName(e.protocol)),
        measurement_count(static_cast<int>(e.measurements.size())) {}
};

// The columns that insert and replace both write, in bindExam's order.
constexpr const char* kExamColumns[] = {"started_at",
                                        "joint",
                                        "side",
                                        "protocol",
                                        "measurement_count",
                                        "ended_at",
                                        "examiner",
                                        "device_model",
                                        "device_serial",
                                        "device_firmware",
                                        "software_version",
                                        "calibration_sha256",
                                        "notes",
                                        "carriers_json",
                                        "calibration_json",
                                        "other_side_calibration_sha256",
                                        "other_side_calibration_json"};
constexpr std::size_t kColumnsBefore4 = 2;  // the last two came with version 4

std::size_t examColumnCount(const Db& db) {
  return std::size(kExamColumns) - (db.version >= 4 ? 0 : kColumnsBefore4);
}

void bindExam(const Db& db, soci::statement& st, const ExamRecord& e, const ExamColumns& c) {
  st.exchange(soci::use(e.started_at));
  st.exchange(soci::use(c.joint));
  st.exchange(soci::use(c.side));
  st.exchange(soci::use(c.protocol));
  st.exchange(soci::use(c.measurement_count));
  st.exchange(soci::use(e.ended_at));
  st.exchange(soci::use(e.examiner));
  st.exchange(soci::use(e.device.model));
  st.exchange(soci::use(e.device.serial));
  st.exchange(soci::use(e.device.firmware));
  st.exchange(soci::use(e.software_version));
  st.exchange(soci::use(e.calibration.sha256));
  st.exchange(soci::use(e.notes));
  st.exchange(soci::use(e.carriers_json));
  st.exchange(soci::use(e.calibration.json));
  if (db.version < 4) return;
  st.exchange(soci::use(e.other_side_calibration.sha256));
  st.exchange(soci::use(e.other_side_calibration.json));
}

void run(soci::statement& st, const std::string& sql) {
  st.alloc();
  st.prepare(sql);
  st.define_and_bind();
  st.execute(true);
}

// All measurements in one bulk insert (SOCI binds vectors: one statement, n executions).
void insertMeasurements(Db& db, long long exam_id, const std::vector<Measurement>& ms) {
  if (ms.empty()) return;  // SOCI refuses empty vectors
  const std::size_t n = ms.size();
  std::vector<long long> exam(n, exam_id), frames(n);
  std::vector<std::string> side(n), direction(n), mode(n), started_at(n);
  std::vector<int> trial(n), muscle(n), confined(n);
  std::vector<soci::indicator> muscle_ind(n);
  std::vector<double> min(n), max(n), rom(n), sd(n), valid(n), duration(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Measurement& m = ms[i];
    side[i] = sideName(m.side);
    direction[i] = m.direction;
    mode[i] = examModeName(m.mode);
    trial[i] = m.trial;
    min[i] = m.min_deg;
    max[i] = m.max_deg;
    rom[i] = m.rom_deg;
    sd[i] = m.sd_deg;
    muscle[i] = m.muscle.value_or(0);
    muscle_ind[i] = m.muscle ? soci::i_ok : soci::i_null;
    valid[i] = m.valid_fraction;
    frames[i] = m.frames;
    confined[i] = m.confined ? 1 : 0;
    started_at[i] = m.started_at;
    duration[i] = m.duration_s;
  }
  soci::statement st(db.sql);
  st.exchange(soci::use(exam));
  st.exchange(soci::use(side));
  st.exchange(soci::use(direction));
  st.exchange(soci::use(mode));
  st.exchange(soci::use(trial));
  st.exchange(soci::use(min));
  st.exchange(soci::use(max));
  st.exchange(soci::use(rom));
  st.exchange(soci::use(sd));
  st.exchange(soci::use(muscle, muscle_ind));
  std::string sql =
      "INSERT INTO measurements (exam_id, side, direction, mode, trial, min_deg, max_deg, "
      "rom_deg, sd_deg, muscle";
  if (db.version >= 2) {
    st.exchange(soci::use(valid));
    st.exchange(soci::use(frames));
    st.exchange(soci::use(confined));
    st.exchange(soci::use(started_at));
    st.exchange(soci::use(duration));
    sql += ", valid_fraction, frames, confined, started_at, duration_s) VALUES (" +
           std::string(":e, :s, :d, :m, :t, :lo, :hi, :rom, :sd, :mu, :v, :f, :c, :st, :du)");
  } else {
    sql += ") VALUES (:e, :s, :d, :m, :t, :lo, :hi, :rom, :sd, :mu)";
  }
  run(st, sql);
}

void insertRecordings(Db& db, long long exam_id, const std::vector<RecordingRef>& rs) {
  if (rs.empty() || db.version < 2) return;  // no recordings before version 2
  std::vector<long long> exam(rs.size(), exam_id), frames;
  std::vector<std::string> path, sha256;
  for (const RecordingRef& r : rs) {
    path.push_back(r.path);
    sha256.push_back(r.sha256);
    frames.push_back(r.frames);
  }
  db.sql << "INSERT INTO recordings (exam_id, path, sha256, frames) VALUES (:e, :p, :h, :f)",
      soci::use(exam), soci::use(path), soci::use(sha256), soci::use(frames);
}

}  // namespace

std::int64_t insertExam(Db& db, const ExamRecord& e) {
  const ExamColumns c(e);
  long long id = 0;
  soci::statement st(db.sql);
  st.exchange(soci::into(id));
  st.exchange(soci::use(e.subject));
  bindExam(db, st, e, c);
  std::string columns = "subject", values = ":subject";
  for (std::size_t i = 0; i < examColumnCount(db); ++i) {
    columns += std::string(", ") + kExamColumns[i];
    values += ", :v" + std::to_string(i);
  }
  // RETURNING: both back ends (SQLite since 3.35) hand the new ID back in the same statement
  run(st, "INSERT INTO exams (" + columns + ") VALUES (" + values + ") RETURNING id");
  insertMeasurements(db, id, e.measurements);
  insertRecordings(db, id, e.recordings);
  insertTraces(db, id, e.traces);
  return id;
}

void replaceExam(Db& db, const ExamRecord& e) {
  const ExamColumns c(e);
  const long long id = e.id;
  soci::statement st(db.sql);
  bindExam(db, st, e, c);
  st.exchange(soci::use(id));
  std::string sets;
  for (std::size_t i = 0; i < examColumnCount(db); ++i)
    sets += (i ? ", " : "") + std::string(kExamColumns[i]) + " = :v" + std::to_string(i);
  run(st, "UPDATE exams SET " + sets + " WHERE id = :id");
  db.sql << "DELETE FROM measurements WHERE exam_id = :id", soci::use(id);
  if (db.version >= 2) db.sql << "DELETE FROM recordings WHERE exam_id = :id", soci::use(id);
  deleteTraces(db, id);
  insertMeasurements(db, id, e.measurements);
  insertRecordings(db, id, e.recordings);
  insertTraces(db, id, e.traces);
}

std::int64_t examIdAfter(Db& db, std::int64_t after, int count) {
  long long last = 0, from = after;
  soci::indicator ind = soci::i_null;
  db.sql << "SELECT max(id) FROM (SELECT id FROM exams WHERE id > :after ORDER BY id LIMIT :n) "
            "AS chunk",
      soci::into(last, ind), soci::use(from), soci::use(count);
  return ind == soci::i_ok ? last : 0;
}

}  // namespace romscope::records
