// Signed reports as a court's expert would check them: `romscope report` signs with the store's
// own key (made beside the store, 0600, shown by `db info`) or an institution's PKCS#12; poppler's
// pdfsig says valid and total; `romscope verify` says each thing separately and fails an
// incremental update painted over the figures, a flipped byte, a file another store issued, and
// passes a report whose subject's personal data were deleted since.
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>
#include <sys/stat.h>

#include <doctest/doctest.h>

#include "core/io/sha256.h"
#include "core/records/store.h"
#include "run_romscope.h"

namespace fs = std::filesystem;
using namespace romscope;
using romscope::test::Result;
using romscope::test::scratchDir;
using romscope::test::slurp;
using romscope::test::spit;

namespace {

fs::path dir() {
  static const fs::path path = [] {
    const fs::path p = scratchDir() / "signed";
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return path;
}

Result run(const std::string& args, const fs::path& db) {
  return test::runRomscope(args + " --db " + db.string());
}

std::string shell(const std::string& command) {
  std::string out;
  if (std::FILE* p = popen((command + " 2>&1").c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  return out;
}

// A store with one subject and one stored elbow exam (passive flexion/extension, both sides).
std::int64_t storeWithExam(const fs::path& db, const std::string& subject) {
  auto store = Store::open(StoreLocation{StoreLocation::Kind::Sqlite, db.string()}, "dr.zhou");
  SubjectRecord s;
  s.id = subject;
  s.name = "王五";
  store->addSubject(s);
  ExamRecord e;
  e.subject = subject;
  e.started_at = "2026-12-15T10:00:00Z";
  e.ended_at = "2026-12-15T10:20:00Z";
  e.examiner = "Dr. Zhou";
  e.joint = Joint::Elbow;
  e.side = Side::Right;
  e.protocol = Protocol::Bilateral;
  e.device = {"Polaris Spectra", "P6-01234", "Polaris Spectra Rev 007.000"};
  e.software_version = "0.1.0";
  for (const Side side : {Side::Right, Side::Left})
    for (const char* direction : {"flexion", "extension"}) {
      Measurement m;
      m.side = side;
      m.direction = direction;
      m.mode = ExamMode::Passive;
      m.min_deg = -2, m.max_deg = side == Side::Right ? 121 : 146;
      m.rom_deg = direction[0] == 'f' ? m.max_deg : 2;
      m.sd_deg = 0.3, m.valid_fraction = 1, m.frames = 600, m.duration_s = 10;
      m.started_at = e.started_at;
      if (side == Side::Right) m.muscle = 4;
      e.measurements.push_back(m);
    }
  const fs::path recording = db.parent_path() / (subject + ".rsrec");
  spit(recording, "romscope recording of " + subject);
  e.recordings.push_back({recording.string(), sha256File(recording), 600});
  return store->saveExam(e);
}

// What a forger appends: a content stream painting a white box (and a bar) over page 1, page 1
// again with that stream added to its /Contents, an xref section for the two and a trailer with
// /Prev. Read with regular expressions, independently of romscope's own PDF reader.
std::string paintOver(const std::string& pdf) {
  std::smatch m;
  REQUIRE(std::regex_search(pdf, m, std::regex(R"(/Kids \[ *(\d+) 0 R)")));
  const std::string page = m[1];
  const std::size_t page_at = pdf.rfind("\n" + page + " 0 obj") + 1;
  const std::size_t page_end = pdf.find("endobj", page_at);
  std::string page_text = pdf.substr(page_at, page_end - page_at);
  const std::size_t tr = pdf.rfind("trailer");
  const std::string trailer = pdf.substr(tr);
  REQUIRE(std::regex_search(trailer, m, std::regex(R"(/Size (\d+))")));
  const int size = std::stoi(m[1]);
  REQUIRE(std::regex_search(trailer, m, std::regex(R"(/Root (\d+) 0 R)")));
  const std::string root = m[1];
  REQUIRE(std::regex_search(trailer, m, std::regex(R"(startxref\s+(\d+))")));
  const std::string prev = m[1];
  const std::string stream = std::to_string(size);
  page_text = std::regex_replace(page_text, std::regex(R"(/Contents (\d+) 0 R)"),
                                 "/Contents [$1 0 R " + stream + " 0 R]");
  const std::string paint = "q 1 1 1 rg 40 300 500 200 re f 0 g 60 380 12 40 re f Q";
  std::string out = pdf;
  const std::size_t new_page_at = out.size();
  out += page_text + "endobj\n";
  const std::size_t stream_at = out.size();
  out += stream + " 0 obj\n<< /Length " + std::to_string(paint.size()) + " >>\nstream\n" + paint +
         "\nendstream\nendobj\n";
  char xref[160];
  std::snprintf(xref, sizeof xref, "xref\n%s 1\n%010zu 00000 n \n%d 1\n%010zu 00000 n \n",
                page.c_str(), new_page_at, size, stream_at);
  const std::size_t xref_at = out.size();
  out += std::string(xref) + "trailer\n<< /Size " + std::to_string(size + 1) + " /Root " + root +
         " 0 R /Prev " + prev + " >>\nstartxref\n" + std::to_string(xref_at) + "\n%%EOF\n";
  return out;
}

}  // namespace

TEST_CASE("report: signed with the store's own key, valid and total for pdfsig, verified") {
  const fs::path db = dir() / "a.db", pdf = dir() / "a.pdf";
  const std::int64_t exam = storeWithExam(db, "S-1");
  const fs::path key = fs::path(db.string() + ".signing-key.pem");
  CHECK_FALSE(fs::exists(key));
  Result r = run("db info", db);
  CHECK(r.out.find("not made yet") != std::string::npos);
  r = run("report " + std::to_string(exam) + " --output " + pdf.string(), db);
  REQUIRE_MESSAGE(r.code == 0, r.err);
  REQUIRE(fs::exists(key));
  struct stat st {};
  REQUIRE(stat(key.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0600);

  const std::string sig = shell("pdfsig -nocert " + pdf.string());
  CHECK_MESSAGE(sig.find("Signature is Valid") != std::string::npos, sig);
  CHECK_MESSAGE(sig.find("Total document signed") != std::string::npos, sig);
  CHECK(sig.find("SHA-256") != std::string::npos);

  // the fingerprint db info shows is the one the audit block prints
  r = run("db info", db);
  const std::size_t at = r.out.find("SHA-256 ");
  REQUIRE(at != std::string::npos);
  const std::string fingerprint = r.out.substr(at + 8, 64);
  CHECK(r.out.find("1 issued reports") != std::string::npos);
  CHECK(shell("pdftotext " + pdf.string() + " -").find(fingerprint) != std::string::npos);

  r = run("verify " + pdf.string(), db);
  CHECK_MESSAGE(r.code == 0, r.out);
  CHECK(r.out.find("signature: valid (adbe.pkcs7.detached") != std::string::npos);
  CHECK(r.out.find("signed range: the whole file") != std::string::npos);
  CHECK(r.out.find("certificate: this store's own key (SHA-256 " + fingerprint) !=
        std::string::npos);
  CHECK(r.out.find("file: issued by this store on ") != std::string::npos);
  CHECK(r.out.find("for exam " + std::to_string(exam)) != std::string::npos);
  CHECK(r.out.find("VERIFIED") != std::string::npos);
  CHECK(run("db verify", db).code == 0);

  // the report is never written over the store, the key or the settings it reads
  const std::string store_before = slurp(db), key_before = slurp(key);
  r = run("report " + std::to_string(exam) + " --output " + (dir() / "." / "a.db").string(), db);
  CHECK(r.code == 2);
  CHECK(r.err.find("is the store") != std::string::npos);
  r = run("report " + std::to_string(exam) + " --output " + key.string(), db);
  CHECK(r.code == 2);
  CHECK(slurp(key) == key_before);
  CHECK(slurp(db) == store_before);
  CHECK(run("report 1 --output x.pdf", dir() / "no-such.db").code == 1);
  CHECK_FALSE(fs::exists(dir() / "no-such.db"));
}

TEST_CASE("verify: a revision painted over the figures is altered after signing") {
  const fs::path db = dir() / "b.db", pdf = dir() / "b.pdf", forged = dir() / "b-forged.pdf";
  const std::int64_t exam = storeWithExam(db, "S-2");
  REQUIRE(run("report " + std::to_string(exam) + " --output " + pdf.string(), db).code == 0);
  spit(forged, paintOver(slurp(pdf)));
  // poppler reads the forged file: a real PDF, the box painted
  REQUIRE(shell("pdftoppm -r 20 -png -f 1 -l 1 " + forged.string() + " " +
                (dir() / "forged-page").string()) == "");
  const std::string sig = shell("pdfsig -nocert " + forged.string());
  CHECK_MESSAGE(sig.find("Total document signed") == std::string::npos, sig);
  Result r = run("verify " + forged.string(), db);
  CHECK(r.code == 1);
  CHECK(r.out.find("ALTERED AFTER SIGNING") != std::string::npos);
  CHECK(r.out.find("file: NOT issued by this store") != std::string::npos);
  CHECK(r.out.find("exam data: matches the report") != std::string::npos);  // said separately
  CHECK(r.out.find("DOES NOT MATCH") != std::string::npos);

  std::string flipped = slurp(pdf);
  const std::size_t in_range = flipped.size() / 3;  // inside the first signed range
  flipped[in_range] = static_cast<char>(flipped[in_range] ^ 0x01);
  spit(forged, flipped);
  r = run("verify " + forged.string(), db);
  CHECK(r.code == 1);
  CHECK_MESSAGE(r.out.find("signature: NOT VALID (digest mismatch") != std::string::npos, r.out);
  CHECK(r.out.find("DOES NOT MATCH") != std::string::npos);
}

TEST_CASE("verify: a report another store issued, and an unsigned one") {
  const fs::path db = dir() / "c.db", other = dir() / "c-other.db", pdf = dir() / "c.pdf";
  const std::int64_t exam = storeWithExam(db, "S-3");
  storeWithExam(other, "S-3");
  REQUIRE(run("report " + std::to_string(exam) + " --output " + pdf.string(), other).code == 0);
  Result r = run("verify " + pdf.string(), db);
  CHECK(r.code == 1);
  CHECK(r.out.find("certificate: ANOTHER key, not this store's") != std::string::npos);
  CHECK(r.out.find("file: NOT issued by this store") != std::string::npos);

  // the stamp alone, as reports before signing carried it
  const std::string signed_pdf = slurp(pdf);
  const std::string unsigned_pdf = signed_pdf.substr(0, signed_pdf.find("%%EOF") + 6);
  spit(pdf, unsigned_pdf);
  r = run("verify " + pdf.string(), other);
  CHECK(r.code == 1);
  CHECK(r.out.find("signature: NONE") != std::string::npos);
}

TEST_CASE("verify: personal data deleted since the report; measurements unchanged") {
  const fs::path db = dir() / "d.db", pdf = dir() / "d.pdf";
  const std::int64_t exam = storeWithExam(db, "S-4");
  REQUIRE(run("report " + std::to_string(exam) + " --output " + pdf.string(), db).code == 0);
  REQUIRE(run("subject delete S-4", db).code == 0);
  Result r = run("verify " + pdf.string(), db);
  CHECK_MESSAGE(r.code == 0, r.out);
  CHECK(r.out.find("exam data: personal data deleted on 20") != std::string::npos);
  CHECK(r.out.find("measurements unchanged") != std::string::npos);
  {  // a measurement edited afterwards is still caught
    auto store = Store::open(StoreLocation{StoreLocation::Kind::Sqlite, db.string()});
    ExamRecord e = *store->exam(exam);
    e.measurements.front().rom_deg += 5;
    store->updateExam(e);
  }
  r = run("verify " + pdf.string(), db);
  CHECK(r.code == 1);
  CHECK(r.out.find("exam data: CHANGED since the report was made") != std::string::npos);
}

TEST_CASE("report --sign-key: an institution's PKCS#12, its password from the environment") {
  const fs::path db = dir() / "e.db", pdf = dir() / "e.pdf", p12 = dir() / "clinic.p12";
  const std::int64_t exam = storeWithExam(db, "S-5");
  const fs::path pem = dir() / "clinic.pem";
  shell(
      "(openssl req -x509 -newkey rsa:2048 -nodes -days 30 -subj '/CN=Clinic Seal/O=Clinic'"
      " -keyout " +
      pem.string() + " -out " + pem.string() + " && openssl pkcs12 -export -in " + pem.string() +
      " -out " + p12.string() + " -passout pass:s3cret)");
  REQUIRE(fs::exists(p12));
  Result r =
      test::runRomscope("report " + std::to_string(exam) + " --output " + pdf.string() +
                            " --sign-key " + p12.string() + " --db " + db.string() + " </dev/null",
                        "env -u ROMSCOPE_SIGN_PASSWORD setsid -w");  // no terminal to ask on
  CHECK(r.code == 1);
  CHECK_FALSE(fs::exists(pdf));
  r = test::runRomscope("report " + std::to_string(exam) + " --output " + pdf.string() +
                            " --sign-key " + p12.string() + " --db " + db.string() + " </dev/null",
                        "env ROMSCOPE_SIGN_PASSWORD=wrong");
  CHECK(r.code == 1);
  CHECK(r.err.find("wrong password") != std::string::npos);
  r = test::runRomscope("report " + std::to_string(exam) + " --output " + pdf.string() +
                            " --sign-key " + p12.string() + " --db " + db.string(),
                        "env ROMSCOPE_SIGN_PASSWORD=s3cret");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  const std::string sig = shell("pdfsig -nocert " + pdf.string());
  CHECK_MESSAGE(sig.find("Signature is Valid") != std::string::npos, sig);
  CHECK(sig.find("Clinic Seal") != std::string::npos);
  r = run("verify " + pdf.string(), db);
  CHECK_MESSAGE(r.code == 0, r.out);
  CHECK(r.out.find("certificate: the key this store issued the report with") != std::string::npos);
}

// romscope's verifier reads signatures it did not make: the same report, unsigned, signed by
// poppler's own `pdfsig -add-signature` with a key in an NSS database (Debian libnss3-tools).
TEST_CASE("verify: a signature made by poppler's pdfsig is read and checked") {
  const fs::path db = dir() / "f.db", pdf = dir() / "f.pdf", nss = dir() / "nss";
  const fs::path unsigned_pdf = dir() / "f-unsigned.pdf", other = dir() / "f-poppler.pdf";
  const std::int64_t exam = storeWithExam(db, "S-6");
  REQUIRE(run("report " + std::to_string(exam) + " --output " + pdf.string(), db).code == 0);
  const std::string bytes = slurp(pdf);
  spit(unsigned_pdf, bytes.substr(0, bytes.find("%%EOF") + 6));
  fs::create_directories(nss);
  const fs::path pem = dir() / "poppler.pem", p12 = dir() / "poppler.p12";
  shell("(certutil -N -d sql:" + nss.string() +
        " --empty-password && openssl req -x509 -newkey "
        "rsa:2048 -nodes -days 30 -subj '/CN=Poppler Signer/O=Elsewhere' -keyout " +
        pem.string() + " -out " + pem.string() + " && openssl pkcs12 -export -in " + pem.string() +
        " -out " + p12.string() + " -passout pass:pw -name popsig && pk12util -i " + p12.string() +
        " -d sql:" + nss.string() + " -W pw && pdfsig -add-signature -nssdir sql:" + nss.string() +
        " -nick popsig " + unsigned_pdf.string() + " " + other.string() + ")");
  REQUIRE_MESSAGE(fs::exists(other), "certutil, pk12util (libnss3-tools) and pdfsig are needed");
  const Result r = run("verify " + other.string(), db);
  CHECK(r.code == 1);  // not the file this store issued, nor its key
  CHECK_MESSAGE(r.out.find("signature: valid (adbe.pkcs7.detached") != std::string::npos, r.out);
  CHECK(r.out.find("CN=Poppler Signer") != std::string::npos);
  CHECK(r.out.find("signed range: the whole file") != std::string::npos);
  CHECK(r.out.find("certificate: ANOTHER key") != std::string::npos);
  CHECK(r.out.find("file: NOT issued by this store") != std::string::npos);
  CHECK(r.out.find("exam data: matches the report") != std::string::npos);
}
