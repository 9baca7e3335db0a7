#pragma once
// The append-only audit log. Each entry names a change (subject.add, exam.save, …), the entity
// and the digest of that entity's canonical content after the change, and is chained to the
// previous entry: hash = SHA-256(prev_hash + entry text). verify() recomputes both, so an edit of
// a row, or of the log itself, behind the store's back is found.
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>

#include "core/records/sql.h"

namespace romscope::records {

// Digests of the canonical content: sorted-key JSON of the values as stored, so that a row read
// back from either back end gives the same digest. An exam's content at schema 1 lacks the
// recordings and the measurement columns that version 2 added.
std::string subjectDigest(const SubjectRecord& subject);
std::string examDigest(const ExamRecord& exam, int schema_version);

// Appends one entry; call inside a write transaction (which serialises the chain).
void appendAudit(Db& db, const std::string& actor, std::string_view action, std::string_view entity,
                 const std::string& entity_id, const std::string& digest);

// "exam:4" → the digest of the entity's latest entry.
using LatestDigests = std::unordered_map<std::string, std::string>;
std::string entityKey(std::string_view entity, std::string_view id);

// Walks the whole log in order: problems of the chain (a hash that does not match its entry, a
// broken link, a gap in the sequence) go to the report. Returns the latest digests.
LatestDigests walkAudit(Db& db, VerifyReport* report);

}  // namespace romscope::records
