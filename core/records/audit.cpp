#include "core/records/audit.h"

#include <nlohmann/json.hpp>

#include "core/exam/trial_trace.h"
#include "core/io/sha256.h"
#include "core/io/utc_time.h"

namespace romscope::records {
namespace {

using nlohmann::json;

const std::string kGenesis(64, '0');  // prev_hash of the first entry

struct AuditEntry {
  long long seq = 0;
  std::string at, actor, action, entity, entity_id, digest, prev_hash, hash;
};

// The one text form everything is hashed in: keys sorted (json's std::map), numbers in their
// shortest exact form, invalid UTF-8 replaced rather than thrown on.
std::string canonical(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

// -0 and 0 are the same value, and a back end may keep either
double num(double x) {
  return x == 0 ? 0.0 : x;
}

json optionalInt(const std::optional<int>& v) {
  return v ? json(*v) : json(nullptr);
}

json measurementJson(const Measurement& m, int version) {
  json j = {{"side", std::string(sideName(m.side))},
            {"direction", m.direction},
            {"mode", std::string(examModeName(m.mode))},
            {"trial", m.trial},
            {"min_deg", num(m.min_deg)},
            {"max_deg", num(m.max_deg)},
            {"rom_deg", num(m.rom_deg)},
            {"sd_deg", num(m.sd_deg)},
            {"muscle", optionalInt(m.muscle)}};
  if (version >= 2) {
    j["valid_fraction"] = num(m.valid_fraction);
    j["frames"] = m.frames;
    j["confined"] = m.confined;
    j["started_at"] = m.started_at;
    j["duration_s"] = num(m.duration_s);
  }
  return j;
}

std::string entryHash(const AuditEntry& e) {
  const json text = json::array({e.seq, e.at, e.actor, e.action, e.entity, e.entity_id, e.digest});
  return sha256Hex(e.prev_hash + canonical(text));
}

}  // namespace

std::string subjectDigest(const SubjectRecord& s) {
  const json j = {{"id", s.id},
                  {"name", s.name ? json(*s.name) : json(nullptr)},
                  {"sex", s.sex ? json(std::string(1, *s.sex)) : json(nullptr)},
                  {"birth_year", optionalInt(s.birth_year)},
                  {"notes", s.notes},
                  {"created_at", s.created_at},
                  {"deleted", s.deleted}};
  return sha256Hex(canonical(j));
}

std::string examDigest(const ExamRecord& e, int version) {
  json measurements = json::array();
  for (const Measurement& m : e.measurements) measurements.push_back(measurementJson(m, version));
  json j = {{"id", e.id},
            {"subject", e.subject},
            {"started_at", e.started_at},
            {"ended_at", e.ended_at},
            {"examiner", e.examiner},
            {"joint", std::string(jointName(e.joint))},
            {"side", std::string(sideName(e.side))},
            {"protocol", std::string(protocolName(e.protocol))},
            {"device_model", e.device.model},
            {"device_serial", e.device.serial},
            {"device_firmware", e.device.firmware},
            {"software_version", e.software_version},
            {"calibration_json", e.calibration.json},
            {"calibration_sha256", e.calibration.sha256},
            {"carriers_json", e.carriers_json},
            {"notes", e.notes},
            {"measurements", measurements}};
  if (version >= 2) {
    json recordings = json::array();
    for (const RecordingRef& r : e.recordings)
      recordings.push_back({{"path", r.path}, {"sha256", r.sha256}, {"frames", r.frames}});
    j["recordings"] = recordings;
  }
  // version 3 keeps trial traces; an exam without any hashes as in version 2, so reports and
  // audit entries of older exams stay valid
  if (version >= 3 && !e.traces.empty()) {
    json traces = json::array();
    for (const TrialTrace& t : e.traces)
      traces.push_back({{"side", std::string(sideName(t.side))},
                        {"mode", std::string(examModeName(t.mode))},
                        {"started_at", t.started_at},
                        {"bucket_ms", t.bucket_ms},
                        {"buckets_sha256", sha256Hex(traceBucketsText(t))}});
    j["traces"] = traces;
  }
  // version 4 keeps the other side's calibration; an exam without one hashes as in version 3
  if (version >= 4 && !e.other_side_calibration.empty()) {
    j["other_side_calibration_json"] = e.other_side_calibration.json;
    j["other_side_calibration_sha256"] = e.other_side_calibration.sha256;
  }
  return sha256Hex(canonical(j));
}

std::string entityKey(std::string_view entity, std::string_view id) {
  return std::string(entity) + ":" + std::string(id);
}

void appendAudit(Db& db, const std::string& actor, std::string_view action, std::string_view entity,
                 const std::string& entity_id, const std::string& digest) {
  AuditEntry e;
  db.sql << "SELECT seq, hash FROM audit ORDER BY seq DESC LIMIT 1", soci::into(e.seq),
      soci::into(e.prev_hash);
  if (!db.sql.got_data()) e = {0, {}, {}, {}, {}, {}, {}, kGenesis, {}};
  e.seq += 1;
  e.at = utcNowIso8601();
  e.actor = actor;
  e.action = action;
  e.entity = entity;
  e.entity_id = entity_id;
  e.digest = digest;
  e.hash = entryHash(e);
  db.sql << "INSERT INTO audit (seq, at, actor, action, entity, entity_id, digest, prev_hash, "
            "hash) VALUES (:seq, :at, :actor, :action, :entity, :entity_id, :digest, :prev, "
            ":hash)",
      soci::use(e.seq), soci::use(e.at), soci::use(e.actor), soci::use(e.action),
      soci::use(e.entity), soci::use(e.entity_id), soci::use(e.digest), soci::use(e.prev_hash),
      soci::use(e.hash);
}

LatestDigests walkAudit(Db& db, VerifyReport* report) {
  LatestDigests latest;
  AuditEntry e;
  soci::statement st =
      (db.sql.prepare << "SELECT seq, at, actor, action, entity, entity_id, digest, prev_hash, "
                         "hash FROM audit ORDER BY seq",
       soci::into(e.seq), soci::into(e.at), soci::into(e.actor), soci::into(e.action),
       soci::into(e.entity), soci::into(e.entity_id), soci::into(e.digest), soci::into(e.prev_hash),
       soci::into(e.hash));
  st.execute();
  long long expected = 1;
  std::string prev_hash = kGenesis;
  const auto problem = [&](const std::string& text) {
    report->ok = false;
    report->problems.push_back(text);
  };
  while (st.fetch()) {
    if (report) {
      const std::string name = "audit entry " + std::to_string(e.seq);
      ++report->audit_entries;
      if (e.seq != expected)
        problem("audit: " +
                (e.seq == expected + 1 ? "entry " + std::to_string(expected) + " is"
                                       : "entries " + std::to_string(expected) + "–" +
                                             std::to_string(e.seq - 1) + " are") +
                " missing (deleted from the log?)");
      else if (e.prev_hash != prev_hash)
        problem(name + ": its prev_hash is not the hash of the entry before it");
      if (entryHash(e) != e.hash) problem(name + ": its hash does not match its content (edited?)");
    }
    prev_hash = e.hash;
    expected = e.seq + 1;
    latest[entityKey(e.entity, e.entity_id)] = e.digest;
  }
  return latest;
}

}  // namespace romscope::records
