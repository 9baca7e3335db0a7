#include "core/records/rows.h"

namespace romscope::records {

void insertSubject(Db& db, const SubjectRecord& s) {
  const std::string name = s.name.value_or("");
  const std::string sex = s.sex ? std::string(1, *s.sex) : "";
  const int birth_year = s.birth_year.value_or(0);
  const int deleted = s.deleted ? 1 : 0;
  soci::indicator name_ind = s.name ? soci::i_ok : soci::i_null;
  soci::indicator sex_ind = s.sex ? soci::i_ok : soci::i_null;
  soci::indicator year_ind = s.birth_year ? soci::i_ok : soci::i_null;
  db.sql << "INSERT INTO subjects (id, name, sex, birth_year, notes, created_at, deleted) "
            "VALUES (:id, :name, :sex, :birth_year, :notes, :created_at, :deleted)",
      soci::use(s.id), soci::use(name, name_ind), soci::use(sex, sex_ind),
      soci::use(birth_year, year_ind), soci::use(s.notes), soci::use(s.created_at),
      soci::use(deleted);
}

std::vector<SubjectRecord> loadSubjects(Db& db, const std::string& id) {
  SubjectRecord s;
  std::string name, sex;
  int birth_year = 0, deleted = 0;
  soci::indicator name_ind, sex_ind, year_ind;
  soci::statement st(db.sql);
  st.exchange(soci::into(s.id));
  st.exchange(soci::into(name, name_ind));
  st.exchange(soci::into(sex, sex_ind));
  st.exchange(soci::into(birth_year, year_ind));
  st.exchange(soci::into(s.notes));
  st.exchange(soci::into(s.created_at));
  st.exchange(soci::into(deleted));
  if (!id.empty()) st.exchange(soci::use(id));
  st.alloc();
  st.prepare("SELECT id, name, sex, birth_year, notes, created_at, deleted FROM subjects" +
             std::string(id.empty() ? " ORDER BY id" : " WHERE id = :id"));
  st.define_and_bind();
  st.execute();
  std::vector<SubjectRecord> out;
  while (st.fetch()) {
    SubjectRecord r = s;
    r.name = name_ind == soci::i_ok ? std::optional(name) : std::nullopt;
    r.sex = sex_ind == soci::i_ok && !sex.empty() ? std::optional(sex[0]) : std::nullopt;
    r.birth_year = year_ind == soci::i_ok ? std::optional(birth_year) : std::nullopt;
    r.deleted = deleted != 0;
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<std::int64_t> redactSubject(Db& db, const std::string& id) {
  db.sql << "UPDATE subjects SET name = NULL, sex = NULL, birth_year = NULL, notes = '', "
            "deleted = 1 WHERE id = :id",
      soci::use(id);
  std::vector<std::int64_t> exams;
  if (db.version < 2) return exams;  // no recordings before version 2
  long long exam = 0;
  soci::statement st = (db.sql.prepare << "SELECT DISTINCT r.exam_id FROM recordings r JOIN "
                                          "exams e ON e.id = r.exam_id WHERE e.subject = :id "
                                          "ORDER BY r.exam_id",
                        soci::into(exam), soci::use(id));
  st.execute();
  while (st.fetch()) exams.push_back(exam);
  db.sql << "DELETE FROM recordings WHERE exam_id IN (SELECT id FROM exams WHERE subject = :id)",
      soci::use(id);
  return exams;
}

}  // namespace romscope::records
