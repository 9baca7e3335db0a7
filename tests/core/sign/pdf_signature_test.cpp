// The PDF signature on a small classic-xref PDF written here (independent of cairo): made, found
// and checked; a flipped byte inside the signed range is a digest mismatch; an incremental update
// appended after signing (a new object, an xref section, a trailer with /Prev) leaves the
// signature valid over its range but no longer the whole file.
#include "core/sign/pdf_signature.h"

#include <cstdio>
#include <filesystem>
#include <string>

#include <doctest/doctest.h>

#include "core/sign/pdf_structure.h"

using namespace romscope::sign;
namespace fs = std::filesystem;

namespace {

// A one-page PDF with a correct xref table.
std::string tinyPdf() {
  const std::string objects[] = {
      "<< /Type /Catalog /Pages 2 0 R >>",
      "<< /Type /Pages /Kids [3 0 R] /Count 1 >>",
      "<< /Type /Page /Parent 2 0 R /MediaBox [0 0 595 842] /Contents 4 0 R >>",
      "<< /Length 0 >>\nstream\n\nendstream",
  };
  std::string pdf = "%PDF-1.5\n%\xe2\xe3\xcf\xd3\n";
  std::string xref = "xref\n0 5\n0000000000 65535 f \n";
  for (int i = 0; i < 4; ++i) {
    char entry[24];
    std::snprintf(entry, sizeof entry, "%010zu 00000 n \n", pdf.size());
    xref += entry;
    pdf += std::to_string(i + 1) + " 0 obj\n" + objects[i] + "\nendobj\n";
  }
  const std::size_t at = pdf.size();
  pdf +=
      xref + "trailer\n<< /Size 5 /Root 1 0 R >>\nstartxref\n" + std::to_string(at) + "\n%%EOF\n";
  return pdf;
}

fs::path scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("romscope_sign_" + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

const SigningKey& key() {
  static const SigningKey k = SigningKey::storeKey((scratch() / "k.pem").string(), "test store");
  return k;
}

SignatureRequest request() {
  return {"2026-12-23T21:37:05Z", "Dr. Zhang (张医生)", "romscope exam report, exam 1", "Clinic"};
}

// An incremental update that paints over page 1: a new content stream and the page pointing to it.
std::string appendRevision(const std::string& pdf) {
  const PdfTrailer t = readTrailer(pdf);
  const int page = firstPage(pdf, t), stream = t.size;
  const std::string painted = "q 1 1 1 rg 50 700 200 40 re f Q";
  std::string out = pdf;
  const std::size_t page_at = out.size();
  out += std::to_string(page) +
         " 0 obj\n<< /Type /Page /Parent 2 0 R /MediaBox [0 0 595 842] "
         "/Contents " +
         std::to_string(stream) + " 0 R >>\nendobj\n";
  const std::size_t stream_at = out.size();
  out += std::to_string(stream) + " 0 obj\n<< /Length " + std::to_string(painted.size()) +
         " >>\nstream\n" + painted + "\nendstream\nendobj\n";
  char xref[128];
  std::snprintf(xref, sizeof xref, "xref\n%d 1\n%010zu 00000 n \n%d 1\n%010zu 00000 n \n", page,
                page_at, stream, stream_at);
  const std::size_t xref_at = out.size();
  out += std::string(xref) + "trailer\n<< /Size " + std::to_string(stream + 1) + " /Root " +
         std::to_string(t.root) + " 0 R /Prev " + std::to_string(t.startxref) + " >>\nstartxref\n" +
         std::to_string(xref_at) + "\n%%EOF\n";
  return out;
}

}  // namespace

TEST_CASE("an unsigned PDF has no signature") {
  CHECK(findPdfSignatures(tinyPdf()).empty());
}

TEST_CASE("a signed PDF: one valid signature over the whole file, by the key's certificate") {
  const std::string original = tinyPdf();
  const std::string pdf = signPdf(original, key(), request());
  REQUIRE(pdf.size() > original.size());
  CHECK(pdf.compare(0, original.size(), original) == 0);  // an incremental update
  const auto sigs = findPdfSignatures(pdf);
  REQUIRE(sigs.size() == 1);
  const PdfSignature& s = sigs.front();
  CHECK(s.digest_valid);
  CHECK(s.problem.empty());
  CHECK(s.whole_file);
  CHECK(s.range[0] == 0);
  CHECK(s.signed_end == static_cast<long long>(pdf.size()));
  CHECK(s.sub_filter == "adbe.pkcs7.detached");
  CHECK(s.signed_at == "D:20261223213705Z");
  CHECK(s.signer_fingerprint == key().fingerprint());
  CHECK(s.signer_subject.find("CN=test store") != std::string::npos);
  // the update's catalog has the form, the trailer chains back
  const PdfTrailer t = readTrailer(pdf);
  CHECK(t.size == 7);
  CHECK(objectText(pdf, t, t.root).find("/SigFlags 3") != std::string::npos);
  CHECK(objectText(pdf, t, 3).find("/Annots [6 0 R]") != std::string::npos);
  CHECK(integerAfter(pdf.substr(pdf.rfind("trailer")), "/Prev") == readTrailer(original).startxref);
}

TEST_CASE("a byte flipped inside the signed range is a digest mismatch") {
  std::string pdf = signPdf(tinyPdf(), key(), request());
  const std::size_t at = pdf.find("595 842");
  REQUIRE(at != std::string::npos);
  pdf[at] = '5' == pdf[at] ? '6' : '5';
  const auto sigs = findPdfSignatures(pdf);
  REQUIRE(sigs.size() == 1);
  CHECK_FALSE(sigs.front().digest_valid);
  CHECK(sigs.front().problem.find("digest mismatch") != std::string::npos);
}

TEST_CASE("a revision appended after signing: the signature holds its range, not the file") {
  const std::string signed_pdf = signPdf(tinyPdf(), key(), request());
  const std::string pdf = appendRevision(signed_pdf);
  const auto sigs = findPdfSignatures(pdf);
  REQUIRE(sigs.size() == 1);
  CHECK(sigs.front().digest_valid);
  CHECK_FALSE(sigs.front().whole_file);
  CHECK(sigs.front().signed_end == static_cast<long long>(signed_pdf.size()));
}

TEST_CASE("a damaged signature value is reported, not thrown") {
  std::string pdf = signPdf(tinyPdf(), key(), request());
  const std::size_t contents = pdf.find("/Contents <", pdf.find("/ByteRange")) + 11;
  for (std::size_t i = 0; i < 64; ++i) pdf[contents + i] = 'f';
  const auto sigs = findPdfSignatures(pdf);
  REQUIRE(sigs.size() == 1);
  CHECK_FALSE(sigs.front().digest_valid);
  CHECK_FALSE(sigs.front().problem.empty());
}

TEST_CASE("PDFs that cannot take the update are refused with what is wrong") {
  CHECK_THROWS_WITH_AS(signPdf("not a pdf", key(), request()), doctest::Contains("not a PDF"),
                       SigningError);
  std::string stream_xref = tinyPdf();
  stream_xref.replace(stream_xref.rfind("xref"), 4, "XREF");
  CHECK_THROWS_AS(signPdf(stream_xref, key(), request()), SigningError);
  const std::string twice = signPdf(tinyPdf(), key(), request());
  CHECK_THROWS_WITH_AS(signPdf(twice, key(), request()), doctest::Contains("already has a form"),
                       SigningError);
  // an xref subsection that starts past any int object number (the fuzzer's: first + i
  // overflowed), or a negative count
  for (const char* header : {"xref\n9223372036854775807 5\n", "xref\n0 -5\n"}) {
    CAPTURE(header);
    std::string bad = tinyPdf();
    bad.replace(bad.rfind("xref\n0 5\n"), 9, header);
    CHECK_THROWS_WITH_AS(objectText(bad, readTrailer(bad), 1),
                         doctest::Contains("not a range of object numbers"), SigningError);
    CHECK_THROWS_AS(signPdf(bad, key(), request()), SigningError);
  }
}

TEST_CASE("text strings: ASCII escaped, anything else UTF-16BE") {
  CHECK(pdfTextString("a(b)\\c") == "(a\\(b\\)\\\\c)");
  CHECK(pdfTextString("张") == "<FEFF5F20>");
  CHECK(pdfTextString("\xF0\x9F\x98\x80") == "<FEFFD83DDE00>");  // U+1F600, a surrogate pair
}

namespace {

std::string run(const std::string& command) {
  std::string out;
  if (std::FILE* p = popen((command + " 2>&1").c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  return out;
}

void write(const fs::path& path, const std::string& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  REQUIRE(f);
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
}

}  // namespace

// poppler's pdfsig (Debian poppler-utils, installed by install-debian-packages.sh --test) as the
// independent verifier: what a court's expert would run.
TEST_CASE("poppler's pdfsig: valid and total; the appended revision no longer total") {
  REQUIRE_MESSAGE(
      run("command -v pdfsig").find("pdfsig") != std::string::npos,
      "pdfsig (poppler-utils) is needed: bash third_party/install-debian-packages.sh --test");
  const fs::path signed_path = scratch() / "signed.pdf", altered = scratch() / "altered.pdf";
  const std::string pdf = signPdf(tinyPdf(), key(), request());
  write(signed_path, pdf);
  write(altered, appendRevision(pdf));
  const std::string ok = run("pdfsig -nocert " + signed_path.string());
  CHECK_MESSAGE(ok.find("Signature is Valid") != std::string::npos, ok);
  CHECK_MESSAGE(ok.find("Total document signed") != std::string::npos, ok);
  CHECK_MESSAGE(ok.find("adbe.pkcs7.detached") != std::string::npos, ok);
  const std::string later = run("pdfsig -nocert " + altered.string());
  CHECK_MESSAGE(later.find("Signature is Valid") != std::string::npos, later);
  CHECK_MESSAGE(later.find("Total document signed") == std::string::npos, later);
  std::string flipped = pdf;
  flipped[flipped.find("595 842")] = '6';
  write(altered, flipped);
  const std::string bad = run("pdfsig -nocert " + altered.string());
  CHECK_MESSAGE(bad.find("Signature is Valid") == std::string::npos, bad);
}
