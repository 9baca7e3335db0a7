// The listing queries: exam summaries and a subject's history. Both read only the listing
// indexes (exams_by_subject, exams_by_time: they hold every summary column) and, for history,
// the measurements.
#include <memory>
#include <soci/sqlite3/soci-sqlite3.h>

#include "core/records/rows.h"

namespace romscope::records {
namespace {

constexpr std::size_t kBatch = 2000;  // rows per bulk fetch

template <class T>
T parsedOrThrow(const std::optional<T>& value, const char* what, const std::string& text,
                long long exam) {
  if (!value)
    throw StoreError("exam " + std::to_string(exam) + " has an unknown " + what + " \"" + text +
                     "\" (see romscope verify)");
  return *value;
}

// Summaries repeat a handful of names: parse each distinct one once.
template <class T, class Parse>
class NameCache {
 public:
  explicit NameCache(Parse parse) : parse_(parse) {}
  std::optional<T> operator()(const std::string& text) {
    if (text != last_text_) {
      last_text_ = text;
      last_ = parse_(text);
    }
    return last_;
  }

 private:
  Parse parse_;
  std::string last_text_ = "\x01";
  std::optional<T> last_;
};

// At least the number of exams (IDs are not reused), to fill the whole list without regrowing it.
std::size_t examCountBound(Db& db) {
  long long n = 0;
  soci::indicator ind = soci::i_null;
  db.sql << "SELECT max(id) FROM exams", soci::into(n, ind);
  return ind == soci::i_ok && n > 0 ? static_cast<std::size_t>(n) : 0;
}

// SQLite through its C API: SOCI's bulk fetch copies every text twice (most of the cost of
// listing 100,000 exams). The same query, the same bound parameter.
std::vector<ExamSummary> listExamsSqlite(Db& db, const std::string& sql,
                                         const std::optional<std::string>& subject) {
  namespace api = sqlite_api;
  api::sqlite3* handle = static_cast<soci::sqlite3_session_backend*>(db.sql.get_backend())->conn_;
  api::sqlite3_stmt* raw = nullptr;
  if (api::sqlite3_prepare_v2(handle, sql.c_str(), -1, &raw, nullptr) != SQLITE_OK)
    throw soci::soci_error(api::sqlite3_errmsg(handle));
  const std::unique_ptr<api::sqlite3_stmt, int (*)(api::sqlite3_stmt*)> st(raw,
                                                                           api::sqlite3_finalize);
  if (subject)
    api::sqlite3_bind_text(raw, 1, subject->data(), static_cast<int>(subject->size()),
                           SQLITE_STATIC);
  const auto text = [&](int column) {
    return std::string(reinterpret_cast<const char*>(api::sqlite3_column_text(raw, column)),
                       static_cast<std::size_t>(api::sqlite3_column_bytes(raw, column)));
  };
  std::vector<ExamSummary> out;
  if (!subject) out.reserve(examCountBound(db));
  NameCache<Joint, decltype(&parseJoint)> joints(&parseJoint);
  NameCache<Side, decltype(&parseSide)> sides(&parseSide);
  NameCache<Protocol, decltype(&parseProtocol)> protocols(&parseProtocol);
  int rc;
  while ((rc = api::sqlite3_step(raw)) == SQLITE_ROW) {
    ExamSummary s;
    s.id = api::sqlite3_column_int64(raw, 0);
    s.subject = text(1);
    s.started_at = text(2);
    const std::string joint = text(3), side = text(4), protocol = text(5);
    s.joint = parsedOrThrow(joints(joint), "joint", joint, s.id);
    s.side = parsedOrThrow(sides(side), "side", side, s.id);
    s.protocol = parsedOrThrow(protocols(protocol), "protocol", protocol, s.id);
    s.measurements = api::sqlite3_column_int(raw, 6);
    out.push_back(std::move(s));
  }
  if (rc != SQLITE_DONE) throw soci::soci_error(api::sqlite3_errmsg(handle));
  return out;
}

}  // namespace

std::vector<ExamSummary> listExams(Db& db, const std::optional<std::string>& subject) {
  const std::string sql =
      "SELECT id, subject, started_at, joint, side, protocol, measurement_count FROM exams" +
      std::string(subject ? " WHERE subject = :subject" : "") + " ORDER BY started_at, id";
  if (db.dialect == Dialect::Sqlite) return listExamsSqlite(db, sql, subject);
  std::vector<long long> id(kBatch);
  std::vector<std::string> subjects(kBatch), started(kBatch), joint(kBatch), side(kBatch),
      protocol(kBatch);
  std::vector<int> count(kBatch);
  soci::statement st(db.sql);
  st.exchange(soci::into(id));
  st.exchange(soci::into(subjects));
  st.exchange(soci::into(started));
  st.exchange(soci::into(joint));
  st.exchange(soci::into(side));
  st.exchange(soci::into(protocol));
  st.exchange(soci::into(count));
  if (subject) st.exchange(soci::use(*subject));
  st.alloc();
  st.prepare(sql);
  st.define_and_bind();
  st.execute();
  std::vector<ExamSummary> out;
  if (!subject) out.reserve(examCountBound(db));
  NameCache<Joint, decltype(&parseJoint)> joints(&parseJoint);
  NameCache<Side, decltype(&parseSide)> sides(&parseSide);
  NameCache<Protocol, decltype(&parseProtocol)> protocols(&parseProtocol);
  while (st.fetch()) {
    for (std::size_t i = 0; i < id.size(); ++i) {
      ExamSummary s;
      s.id = id[i];
      s.subject = std::move(subjects[i]);
      s.started_at = std::move(started[i]);
      s.joint = parsedOrThrow(joints(joint[i]), "joint", joint[i], id[i]);
      s.side = parsedOrThrow(sides(side[i]), "side", side[i], id[i]);
      s.protocol = parsedOrThrow(protocols(protocol[i]), "protocol", protocol[i], id[i]);
      s.measurements = count[i];
      out.push_back(std::move(s));
    }
    for (auto* v : {&subjects, &started, &joint, &side, &protocol}) v->resize(kBatch);
    id.resize(kBatch);
    count.resize(kBatch);
  }
  return out;
}

std::vector<HistoryPoint> loadHistory(Db& db, const std::string& subject, Joint joint, Side side) {
  const std::string joint_name(jointName(joint)), side_name(sideName(side));
  long long exam = 0;
  std::string started, direction, mode;
  double rom = 0, sd = 0;
  soci::statement st =
      (db.sql.prepare << "SELECT e.id, e.started_at, m.direction, m.mode, m.rom_deg, m.sd_deg "
                         "FROM exams e JOIN measurements m ON m.exam_id = e.id "
                         "WHERE e.subject = :subject AND e.joint = :joint AND m.side = :side "
                         "ORDER BY e.started_at, e.id, m.id",
       soci::into(exam), soci::into(started), soci::into(direction), soci::into(mode),
       soci::into(rom), soci::into(sd), soci::use(subject), soci::use(joint_name),
       soci::use(side_name));
  st.execute();
  std::vector<HistoryPoint> out;
  std::size_t exam_start = 0;  // this exam's points begin here
  while (st.fetch()) {
    const ExamMode m = parsedOrThrow(parseExamMode(mode), "mode", mode, exam);
    if (out.empty() || out.back().exam != exam) exam_start = out.size();
    HistoryPoint* point = nullptr;
    for (std::size_t i = exam_start; i < out.size() && !point; ++i)
      if (out[i].direction == direction && out[i].mode == m) point = &out[i];
    if (!point) {
      out.push_back({exam, started, direction, m, rom, sd, 0});
      point = &out.back();
    } else if (rom > point->rom_deg) {  // the best trial; a tie keeps the earlier one
      point->rom_deg = rom;
      point->sd_deg = sd;
    }
    ++point->trials;
  }
  return out;
}

}  // namespace romscope::records
