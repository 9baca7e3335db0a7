#pragma once
// A PDF digital signature (ISO 32000-1 clause 12.8) added as an incremental update: an invisible
// signature field on the first page, a /Sig dictionary whose /ByteRange covers the whole file
// but its /Contents, SubFilter adbe.pkcs7.detached, a detached CMS SignedData over SHA-256. And
// the check of every signature a PDF holds, whoever made it. See docs/signed-reports.md.
#include <string>
#include <string_view>
#include <vector>

#include "core/sign/signing_key.h"

namespace romscope::sign {

struct SignatureRequest {
  std::string signing_time;  // ISO 8601 UTC ("2026-12-23T21:37:00Z") → /M
  std::string name;          // /Name: who signs (the examiner)
  std::string reason;        // /Reason
  std::string location;      // /Location: the institution; may be empty
};

// `pdf` with the signature appended. Throws SigningError when the PDF cannot be updated (a
// cross-reference stream, a form already there) or CMS fails.
std::string signPdf(std::string pdf, const SigningKey& key, const SignatureRequest& request);

struct PdfSignature {
  std::string sub_filter;     // "adbe.pkcs7.detached", "ETSI.CAdES.detached", …
  long long range[4] = {};    // /ByteRange a b c d
  long long signed_end = 0;   // c + d: where the signed bytes end
  bool whole_file = false;    // a = 0 and c + d = the file's length
  bool digest_valid = false;  // the CMS signature verifies over the signed bytes
  std::string problem;        // why not valid ("digest mismatch", "no signer certificate", …)
  std::string signer_subject;
  std::string signer_fingerprint;  // SHA-256 of the signer certificate's DER
  std::string signed_at;           // /M as written
};

// Every signature dictionary with a /ByteRange whose gap is exactly a /Contents hex string, in
// file order. Never throws on damaged input: a signature it cannot check says why.
std::vector<PdfSignature> findPdfSignatures(std::string_view pdf);

}  // namespace romscope::sign
