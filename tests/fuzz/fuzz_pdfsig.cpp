// libFuzzer target: arbitrary bytes through what `romscope verify` reads of a PDF anyone may hand
// it (core/sign: the signature finder, the trailer, xref and page-tree reader) and through the
// signer. Properties beyond "no crash, no UB, no out-of-bounds read" (ASan/UBSan):
// - findPdfSignatures never throws, and every range it reports lies inside the file;
// - the structure reader either answers or throws SigningError;
// - whatever the signer accepts comes out with a last signature that is valid and covers the
//   whole file, and with the input's bytes unchanged in front.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "core/sign/pdf_signature.h"
#include "core/sign/pdf_structure.h"

using namespace romscope::sign;

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

const SigningKey& key() {
  static const SigningKey k = [] {
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("romscope_fuzz_pdfsig_" + std::to_string(getpid()) + ".pem"))
                                 .string();
    SigningKey made = SigningKey::storeKey(path, "fuzz");
    std::filesystem::remove(path);
    return made;
  }();
  return k;
}

void checkFound(const std::string& pdf) {
  for (const PdfSignature& s : findPdfSignatures(pdf)) {
    const long long n = static_cast<long long>(pdf.size());
    check(s.range[0] + s.range[1] <= n && s.range[2] + s.range[3] <= n);
    check(s.whole_file == (s.range[0] == 0 && s.signed_end == n));
    check(!s.digest_valid || s.problem.empty());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string pdf(reinterpret_cast<const char*>(data), size);
  checkFound(pdf);
  try {
    const PdfTrailer t = readTrailer(pdf);
    (void)objectText(pdf, t, t.root);
    (void)firstPage(pdf, t);
  } catch (const SigningError&) {
  }
  std::string signed_pdf;
  try {
    signed_pdf = signPdf(pdf, key(), {"2026-12-23T00:00:00Z", "fuzz", "fuzz", ""});
  } catch (const SigningError&) {
    return 0;
  }
  check(signed_pdf.compare(0, pdf.size(), pdf) == 0);
  const auto found = findPdfSignatures(signed_pdf);
  check(!found.empty());
  check(found.back().digest_valid && found.back().whole_file);
  return 0;
}
