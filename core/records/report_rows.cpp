#include "core/records/report_rows.h"

#include <nlohmann/json.hpp>

#include "core/io/sha256.h"

namespace romscope::records {
namespace {

std::string joinIds(const std::vector<std::int64_t>& ids) {
  std::string out;
  for (const std::int64_t id : ids) out += (out.empty() ? "" : ",") + std::to_string(id);
  return out;
}

std::vector<std::int64_t> splitIds(const std::string& text) {
  std::vector<std::int64_t> out;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    out.push_back(std::stoll(text.substr(at, comma - at)));
    at = comma + 1;
  }
  return out;
}

constexpr const char* kColumns =
    "SELECT pdf_sha256, issued_at, actor, exam_ids, data_sha256, signer_sha256 FROM "
    "issued_reports";

std::vector<IssuedReport> load(Db& db, const std::string* sha) {
  IssuedReport r;
  std::string ids;
  soci::statement st(db.sql);
  st.exchange(soci::into(r.pdf_sha256));
  st.exchange(soci::into(r.issued_at));
  st.exchange(soci::into(r.actor));
  st.exchange(soci::into(ids));
  st.exchange(soci::into(r.data_sha256));
  st.exchange(soci::into(r.signer_sha256));
  if (sha) st.exchange(soci::use(*sha));
  st.alloc();
  st.prepare(std::string(kColumns) + (sha ? " WHERE pdf_sha256 = :sha" : " ORDER BY issued_at"));
  st.define_and_bind();
  st.execute();
  std::vector<IssuedReport> out;
  while (st.fetch()) {
    IssuedReport row = r;
    try {
      row.exam_ids = splitIds(ids);
    } catch (const std::exception&) {
      row.exam_ids.clear();  // an edited row: its digest no longer matches, verify() says so
    }
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace

void insertIssuedReport(Db& db, const IssuedReport& r) {
  const std::string ids = joinIds(r.exam_ids);
  db.sql << "INSERT INTO issued_reports (pdf_sha256, issued_at, actor, exam_ids, data_sha256, "
            "signer_sha256) VALUES (:sha, :at, :actor, :ids, :data, :signer)",
      soci::use(r.pdf_sha256), soci::use(r.issued_at), soci::use(r.actor), soci::use(ids),
      soci::use(r.data_sha256), soci::use(r.signer_sha256);
}

std::optional<IssuedReport> loadIssuedReport(Db& db, const std::string& pdf_sha256) {
  if (db.version < 5) return std::nullopt;
  auto found = load(db, &pdf_sha256);
  return found.empty() ? std::nullopt : std::optional(std::move(found.front()));
}

std::vector<IssuedReport> loadIssuedReports(Db& db) {
  return db.version < 5 ? std::vector<IssuedReport>{} : load(db, nullptr);
}

std::size_t countIssuedReports(Db& db) {
  if (db.version < 5) return 0;
  long long n = 0;
  db.sql << "SELECT count(*) FROM issued_reports", soci::into(n);
  return static_cast<std::size_t>(n);
}

std::string issuedReportDigest(const IssuedReport& r) {
  const nlohmann::json j = {{"pdf_sha256", r.pdf_sha256},
                            {"issued_at", r.issued_at},
                            {"actor", r.actor},
                            {"exam_ids", r.exam_ids},
                            {"data_sha256", r.data_sha256},
                            {"signer_sha256", r.signer_sha256}};
  return sha256Hex(j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

std::optional<std::string> subjectDeletedAt(Db& db, const std::string& subject_id) {
  std::string at;
  soci::indicator ind = soci::i_null;
  db.sql << "SELECT max(at) FROM audit WHERE entity = 'subject' AND entity_id = :id AND "
            "action = 'subject.delete'",
      soci::into(at, ind), soci::use(subject_id);
  return ind == soci::i_ok ? std::optional(at) : std::nullopt;
}

}  // namespace romscope::records
