// The listing queries: exam summaries and a subject's history. Both read only the listing
// indexes (exams_by_subject, exams_by_time: they hold every summary column) and, for history,
// the measurements.
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <libpq-fe.h>
#include <memory>
#include <soci/postgresql/soci-postgresql.h>
#include <soci/sqlite3/soci-sqlite3.h>
#include <string_view>

#include "core/exam/direction.h"
#include "core/records/rows.h"

namespace romscope::records {
namespace {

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
  std::optional<T> operator()(std::string_view text) {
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
std::vector<ExamSummary> listExamsSqlite(Db& db, const std::string& sql, const ExamQuery& q) {
  const std::optional<std::string>& subject = q.subject;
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
  if (q.limit)
    api::sqlite3_bind_int64(raw, subject ? 2 : 1, static_cast<api::sqlite3_int64>(*q.limit));
  const auto text = [&](int column) {
    return std::string(reinterpret_cast<const char*>(api::sqlite3_column_text(raw, column)),
                       static_cast<std::size_t>(api::sqlite3_column_bytes(raw, column)));
  };
  std::vector<ExamSummary> out;
  if (!subject && !q.limit) out.reserve(examCountBound(db));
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

// PostgreSQL through libpq, for the same reason: SOCI's bulk fetch cost three times the query
// itself. One round trip; the rows parsed straight out of the result.
// COPY's text format: a field with its backslash escapes undone (the listing's columns are
// never NULL).
std::string copyField(std::string_view field) {
  if (field.find('\\') == std::string_view::npos) return std::string(field);
  const char* p = field.data();
  const std::size_t n = field.size();
  std::string out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (p[i] != '\\' || i + 1 == n) {
      out += p[i];
      continue;
    }
    const char c = p[++i];
    switch (c) {
      case 'b':
        out += '\b';
        break;
      case 'f':
        out += '\f';
        break;
      case 'n':
        out += '\n';
        break;
      case 'r':
        out += '\r';
        break;
      case 't':
        out += '\t';
        break;
      case 'v':
        out += '\v';
        break;
      case 'x': {  // \xh or \xhh
        int v = 0, k = 0;
        for (; k < 2 && i + 1 < n && std::isxdigit(static_cast<unsigned char>(p[i + 1])); ++k)
          v = v * 16 + (std::isdigit(static_cast<unsigned char>(p[++i]))
                            ? p[i] - '0'
                            : (p[i] | 0x20) - 'a' + 10);
        out += k ? static_cast<char>(v) : 'x';
        break;
      }
      default:
        if (c >= '0' && c <= '7') {  // \o, \oo or \ooo
          int v = c - '0';
          for (int k = 0; k < 2 && i + 1 < n && p[i + 1] >= '0' && p[i + 1] <= '7'; ++k)
            v = v * 8 + (p[++i] - '0');
          out += static_cast<char>(v);
        } else {
          out += c;  // \\ and any other character stand for themselves
        }
    }
  }
  return out;
}

// Reads a COPY to its end and takes its results, so the connection leaves the COPY state: a
// throw in the middle of one would leave every later statement on it failing.
void drainCopy(PGconn* conn) {
  char* line = nullptr;
  while (PQgetCopyData(conn, &line, 0) > 0) PQfreemem(line);
  while (PGresult* rest = PQgetResult(conn)) PQclear(rest);
}

using JointNames = NameCache<Joint, decltype(&parseJoint)>;
using SideNames = NameCache<Side, decltype(&parseSide)>;
using ProtocolNames = NameCache<Protocol, decltype(&parseProtocol)>;

// One COPY line (its '\n' included) as a summary; throws StoreError for a malformed one.
void appendCopyRow(std::string_view line, JointNames& joints, SideNames& sides,
                   ProtocolNames& protocols, std::vector<ExamSummary>& out) {
  const std::string_view row = line.substr(0, line.size() - 1);  // less its '\n'
  std::string_view fields[7];
  std::size_t from = 0, count = 0;
  for (; count < 7; ++count) {
    const std::size_t tab = row.find('\t', from);
    fields[count] = row.substr(from, tab == std::string_view::npos ? row.npos : tab - from);
    if (tab == std::string_view::npos) break;
    from = tab + 1;
  }
  if (count != 6) throw StoreError("a listing row with the wrong number of fields");
  ExamSummary& s = out.emplace_back();
  long long id = 0;
  std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), id);
  s.id = id;
  s.subject = copyField(fields[1]);
  s.started_at = copyField(fields[2]);
  s.joint = parsedOrThrow(joints(fields[3]), "joint", std::string(fields[3]), s.id);
  s.side = parsedOrThrow(sides(fields[4]), "side", std::string(fields[4]), s.id);
  s.protocol = parsedOrThrow(protocols(fields[5]), "protocol", std::string(fields[5]), s.id);
  std::from_chars(fields[6].data(), fields[6].data() + fields[6].size(), s.measurements);
}

// Every exam: COPY streams the rows as lines, which costs the client a third of what a result
// set does (libpq builds no PGresult of 700,000 values). COPY takes no parameters; this query
// has none.
std::vector<ExamSummary> copyAllExams(PGconn* conn, const std::string& sql) {
  const std::unique_ptr<PGresult, void (*)(PGresult*)> started(
      PQexec(conn, ("COPY (" + sql + ") TO STDOUT").c_str()), PQclear);
  if (PQresultStatus(started.get()) != PGRES_COPY_OUT)
    throw soci::soci_error(PQresultErrorMessage(started.get()));
  std::vector<ExamSummary> out;
  JointNames joints(&parseJoint);
  SideNames sides(&parseSide);
  ProtocolNames protocols(&parseProtocol);
  char* line = nullptr;
  int length = 0;
  try {
    while ((length = PQgetCopyData(conn, &line, 0)) > 0) {
      const std::unique_ptr<char, void (*)(void*)> owned(line, PQfreemem);
      appendCopyRow(std::string_view(line, static_cast<std::size_t>(length)), joints, sides,
                    protocols, out);
    }
  } catch (...) {
    drainCopy(conn);
    throw;
  }
  const std::unique_ptr<PGresult, void (*)(PGresult*)> ended(PQgetResult(conn), PQclear);
  if (length == -2 || PQresultStatus(ended.get()) != PGRES_COMMAND_OK)
    throw soci::soci_error(PQerrorMessage(conn));
  while (PGresult* rest = PQgetResult(conn)) PQclear(rest);
  return out;
}

std::vector<ExamSummary> listExamsPostgresql(Db& db, const std::string& sql, const ExamQuery& q) {
  PGconn* conn = static_cast<soci::postgresql_session_backend*>(db.sql.get_backend())->conn_;
  if (!q.subject && !q.limit) return copyAllExams(conn, sql);
  const std::string limit = q.limit ? std::to_string(*q.limit) : "";
  const char* params[2] = {};
  int n = 0;
  if (q.subject) params[n++] = q.subject->c_str();
  if (q.limit) params[n++] = limit.c_str();
  const std::unique_ptr<PGresult, void (*)(PGresult*)> result(
      PQexecParams(conn, sql.c_str(), n, nullptr, params, nullptr, nullptr, 0), PQclear);
  if (PQresultStatus(result.get()) != PGRES_TUPLES_OK)
    throw soci::soci_error(PQresultErrorMessage(result.get()));
  PGresult* r = result.get();
  const auto text = [r](int row, int column) {
    return std::string(PQgetvalue(r, row, column),
                       static_cast<std::size_t>(PQgetlength(r, row, column)));
  };
  const int rows = PQntuples(r);
  std::vector<ExamSummary> out;
  out.reserve(static_cast<std::size_t>(rows));
  NameCache<Joint, decltype(&parseJoint)> joints(&parseJoint);
  NameCache<Side, decltype(&parseSide)> sides(&parseSide);
  NameCache<Protocol, decltype(&parseProtocol)> protocols(&parseProtocol);
  for (int i = 0; i < rows; ++i) {
    ExamSummary s;
    s.id = std::strtoll(PQgetvalue(r, i, 0), nullptr, 10);
    s.subject = text(i, 1);
    s.started_at = text(i, 2);
    const std::string joint = text(i, 3), side = text(i, 4), protocol = text(i, 5);
    s.joint = parsedOrThrow(joints(joint), "joint", joint, s.id);
    s.side = parsedOrThrow(sides(side), "side", side, s.id);
    s.protocol = parsedOrThrow(protocols(protocol), "protocol", protocol, s.id);
    s.measurements = static_cast<int>(std::strtol(PQgetvalue(r, i, 6), nullptr, 10));
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

std::vector<ExamSummary> listExams(Db& db, const ExamQuery& q) {
  // $1, $2: PostgreSQL's placeholders, which SQLite reads as parameters 1 and 2 too. The latest
  // N: the index read backwards, then put back in time order.
  const std::string columns = "id, subject, started_at, joint, side, protocol, measurement_count";
  const std::string where = q.subject ? " WHERE subject = $1" : "";
  const std::string sql =
      q.limit ? "SELECT " + columns + " FROM (SELECT " + columns + " FROM exams" + where +
                    " ORDER BY started_at DESC, id DESC LIMIT " + (q.subject ? "$2" : "$1") +
                    ") AS latest ORDER BY started_at, id"
              : "SELECT " + columns + " FROM exams" + where + " ORDER BY started_at, id";
  if (db.dialect == Dialect::Sqlite) return listExamsSqlite(db, sql, q);
  return listExamsPostgresql(db, sql, q);
}

std::size_t countExams(Db& db, const std::optional<std::string>& subject) {
  long long n = 0;
  if (subject)
    db.sql << "SELECT count(*) FROM exams WHERE subject = :s", soci::use(*subject), soci::into(n);
  else
    db.sql << "SELECT count(*) FROM exams", soci::into(n);
  return static_cast<std::size_t>(n);
}

std::vector<HistoryPoint> loadHistory(Db& db, const std::string& subject, Joint joint, Side side) {
  const std::string joint_name(jointName(joint)), side_name(sideName(side));
  long long exam = 0;
  std::string started, direction, mode;
  double rom = 0, sd = 0, lo = 0, hi = 0;
  int confined = 0;
  soci::statement st =
      (db.sql.prepare << "SELECT e.id, e.started_at, m.direction, m.mode, m.rom_deg, m.sd_deg, "
                         "m.min_deg, m.max_deg, " +
                             std::string(db.version >= 2 ? "m.confined " : "0 ") +
                             "FROM exams e JOIN measurements m ON m.exam_id = e.id "
                             "WHERE e.subject = :subject AND e.joint = :joint AND m.side = :side "
                             "ORDER BY e.started_at, e.id, m.id",
       soci::into(exam), soci::into(started), soci::into(direction), soci::into(mode),
       soci::into(rom), soci::into(sd), soci::into(lo), soci::into(hi), soci::into(confined),
       soci::use(subject), soci::use(joint_name), soci::use(side_name));
  st.execute();
  std::vector<HistoryPoint> out;
  std::size_t exam_start = 0;  // this exam's points begin here
  while (st.fetch()) {
    const ExamMode m = parsedOrThrow(parseExamMode(mode), "mode", mode, exam);
    Measurement stored;  // the reading as every view takes it (core/exam/direction.h)
    stored.min_deg = lo, stored.max_deg = hi, stored.rom_deg = rom, stored.confined = confined != 0;
    rom = storedReadingDeg(stored);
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
