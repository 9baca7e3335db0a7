#include "core/sign/pdf_signature.h"

#include <algorithm>
#include <charconv>
#include <cstdio>

#include "core/sign/openssl_handles.h"
#include "core/sign/pdf_structure.h"

namespace romscope::sign {
namespace {

constexpr std::size_t kFirstContentsBytes = 8192;  // an ECDSA or RSA-4096 signature and chain
constexpr std::string_view kRangePlaceholder = "[0 0000000000 0000000000 0000000000]";

// "2026-12-23T21:37:00Z" → "D:20261223213700Z"
std::string pdfDate(std::string_view iso) {
  std::string digits;
  for (const char c : iso.substr(0, 19))
    if (c >= '0' && c <= '9') digits += c;
  return "D:" + digits + "Z";
}

std::string hex(std::string_view bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(bytes.size() * 2);
  for (const unsigned char b : bytes) {
    out += kDigits[b >> 4];
    out += kDigits[b & 15];
  }
  return out;
}

std::string signedBytes(std::string_view pdf, const long long r[4]) {
  std::string data(pdf.substr(static_cast<std::size_t>(r[0]), static_cast<std::size_t>(r[1])));
  data.append(pdf.substr(static_cast<std::size_t>(r[2]), static_cast<std::size_t>(r[3])));
  return data;
}

std::string cmsSign(const SigningKey& key, const std::string& data) {
  BioPtr in(BIO_new_mem_buf(data.data(), static_cast<int>(data.size())));
  const unsigned flags = CMS_DETACHED | CMS_BINARY | CMS_PARTIAL | CMS_NOSMIMECAP;
  const SigningKeyData& k = key.data();
  CmsPtr cms(CMS_sign(nullptr, nullptr, k.chain.get(), nullptr, flags));
  if (!cms || !CMS_add1_signer(cms.get(), k.certificate.get(), k.key.get(), EVP_sha256(), flags) ||
      !CMS_final(cms.get(), in.get(), nullptr, flags))
    throw SigningError("cannot make the CMS signature (" + openSslError() + ")");
  BioPtr out(BIO_new(BIO_s_mem()));
  if (!i2d_CMS_bio(out.get(), cms.get()))
    throw SigningError("cannot encode the CMS signature (" + openSslError() + ")");
  char* der = nullptr;
  const long n = BIO_get_mem_data(out.get(), &der);
  return std::string(der, static_cast<std::size_t>(n));
}

struct Update {
  std::string text;          // appended after the original bytes
  std::size_t range_at = 0;  // offsets within text
  std::size_t contents_at = 0;
};

std::string object(int number, std::string_view body) {
  return std::to_string(number) + " 0 obj\n" + std::string(body) + "\nendobj\n";
}

Update buildUpdate(std::string_view pdf, const SignatureRequest& r, std::size_t contents_bytes) {
  const PdfTrailer t = readTrailer(pdf);
  const std::string catalog = objectText(pdf, t, t.root);
  if (catalog.find("/AcroForm") != std::string::npos)
    throw SigningError("the PDF already has a form (signing it again is not supported)");
  const int page = firstPage(pdf, t);
  const std::string page_text = objectText(pdf, t, page);
  if (page_text.find("/Annots") != std::string::npos)
    throw SigningError("the PDF's first page already has annotations");
  if (t.root >= t.size || page >= t.size || page == t.root)
    throw SigningError("the PDF's catalog or first page lies outside its /Size");
  const int sig = t.size, field = t.size + 1;
  const std::string ref = std::to_string(field) + " 0 R";
  std::string sig_dict =
      "<< /Type /Sig /Filter /Adobe.PPKLite /SubFilter /adbe.pkcs7.detached"
      " /ByteRange " +
      std::string(kRangePlaceholder) + " /Contents <" + std::string(contents_bytes * 2, '0') +
      "> /M " + pdfTextString(pdfDate(r.signing_time));
  if (!r.name.empty()) sig_dict += " /Name " + pdfTextString(r.name);
  if (!r.reason.empty()) sig_dict += " /Reason " + pdfTextString(r.reason);
  if (!r.location.empty()) sig_dict += " /Location " + pdfTextString(r.location);
  sig_dict += " >>";
  const std::string widget = "<< /FT /Sig /T (romscope report signature) /V " +
                             std::to_string(sig) +
                             " 0 R /Type /Annot /Subtype /Widget"
                             " /Rect [0 0 0 0] /F 132 /P " +
                             std::to_string(page) + " 0 R >>";
  // object numbers in order, each with its text, for the xref section
  std::vector<std::pair<int, std::string>> objects = {
      {t.root,
       object(t.root, withEntry(catalog, "/AcroForm << /Fields [" + ref + "] /SigFlags 3 >>"))},
      {page, object(page, withEntry(page_text, "/Annots [" + ref + "]"))},
      {sig, object(sig, sig_dict)},
      {field, object(field, widget)}};
  std::sort(objects.begin(), objects.end());
  Update u;
  if (pdf.empty() || pdf.back() != '\n') u.text = "\n";
  std::string xref = "xref\n";
  for (const auto& [number, text] : objects) {
    char entry[32];
    std::snprintf(entry, sizeof entry, "%d 1\n%010zu 00000 n \n", number,
                  pdf.size() + u.text.size());
    xref += entry;
    if (number == sig) {
      u.range_at = u.text.size() + text.find(kRangePlaceholder);
      u.contents_at = u.text.size() + text.find("/Contents <") + 10;
    }
    u.text += text;
  }
  const std::size_t xref_at = pdf.size() + u.text.size();
  u.text += xref + "trailer\n<< /Size " + std::to_string(t.size + 2) + " /Root " +
            std::to_string(t.root) + " 0 R" + (t.info.empty() ? "" : " " + t.info) +
            (t.id.empty() ? "" : " " + t.id) + " /Prev " + std::to_string(t.startxref) +
            " >>\nstartxref\n" + std::to_string(xref_at) + "\n%%EOF\n";
  return u;
}

}  // namespace

std::string signPdf(std::string pdf, const SigningKey& key, const SignatureRequest& request) {
  for (std::size_t contents_bytes = kFirstContentsBytes;; contents_bytes *= 2) {
    const Update u = buildUpdate(pdf, request, contents_bytes);
    std::string out = pdf + u.text;
    const std::size_t lt = pdf.size() + u.contents_at, gt = lt + 2 * contents_bytes + 1;
    const long long r[4] = {0, static_cast<long long>(lt), static_cast<long long>(gt + 1),
                            static_cast<long long>(out.size() - gt - 1)};
    std::string ranges = "[0 " + std::to_string(r[1]) + " " + std::to_string(r[2]) + " " +
                         std::to_string(r[3]) + "]";
    ranges.resize(kRangePlaceholder.size(), ' ');
    out.replace(pdf.size() + u.range_at, ranges.size(), ranges);
    const std::string der = cmsSign(key, signedBytes(out, r));
    if (der.size() > contents_bytes) continue;  // a long chain: room for it, and again
    const std::string h = hex(der);
    out.replace(lt + 1, h.size(), h);
    return out;
  }
}

namespace {

bool parseRange(std::string_view pdf, std::size_t at, long long r[4]) {
  at = pdf.find('[', at);
  if (at == std::string_view::npos || at > pdf.size() - 2) return false;
  ++at;
  for (int i = 0; i < 4; ++i) {
    while (at < pdf.size() && (pdf[at] == ' ' || pdf[at] == '\n' || pdf[at] == '\r')) ++at;
    const auto [end, ec] = std::from_chars(pdf.data() + at, pdf.data() + pdf.size(), r[i]);
    if (ec != std::errc() || r[i] < 0) return false;
    at = static_cast<std::size_t>(end - pdf.data());
  }
  return true;
}

std::string fromHex(std::string_view h) {
  std::string out;
  out.reserve(h.size() / 2);
  const auto nibble = [](char c) {
    return c >= '0' && c <= '9'   ? c - '0'
           : c >= 'a' && c <= 'f' ? c - 'a' + 10
           : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                  : -1;
  };
  for (std::size_t i = 0; i + 1 < h.size(); i += 2) {
    const int hi = nibble(h[i]), lo = nibble(h[i + 1]);
    if (hi < 0 || lo < 0) return {};
    out += static_cast<char>(hi * 16 + lo);
  }
  return out;
}

// The value of `key` as a name or literal string inside `dict` ("" when absent).
std::string valueOf(std::string_view dict, std::string_view key) {
  const std::size_t k = dict.find(key);
  if (k == std::string_view::npos) return {};
  std::size_t at = k + key.size();
  while (at < dict.size() && dict[at] == ' ') ++at;
  if (at >= dict.size()) return {};
  const char open = dict[at];
  if (open == '/') {
    const std::size_t end = dict.find_first_of(" /<>[]()\r\n", at + 1);
    return std::string(dict.substr(at + 1, end == std::string_view::npos ? end : end - at - 1));
  }
  if (open == '(') {
    const std::size_t end = dict.find(')', at);
    return std::string(dict.substr(at + 1, end == std::string_view::npos ? end : end - at - 1));
  }
  return {};
}

// Whether the CMS in `der` verifies over `data`; fills the signer's certificate.
void checkCms(const std::string& der, const std::string& data, PdfSignature& s) {
  const auto* p = reinterpret_cast<const unsigned char*>(der.data());
  CmsPtr cms(d2i_CMS_ContentInfo(nullptr, &p, static_cast<long>(der.size())));
  if (!cms) {
    s.problem = "its /Contents is not a CMS signature";
    openSslError();
    return;
  }
  BioPtr in(BIO_new_mem_buf(data.data(), static_cast<int>(data.size())));
  // the certificate's trust is judged by the caller (the store's key, another); here the
  // digest and the signature over the signed attributes
  const bool ok = CMS_verify(cms.get(), nullptr, nullptr, in.get(), nullptr,
                             CMS_BINARY | CMS_NO_SIGNER_CERT_VERIFY) == 1;
  if (!ok) s.problem = "digest mismatch: the signed bytes were changed (" + openSslError() + ")";
  s.digest_valid = ok;
  STACK_OF(X509)* signers = CMS_get0_signers(cms.get());
  if (signers && sk_X509_num(signers) > 0) {
    X509* cert = sk_X509_value(signers, 0);
    s.signer_fingerprint = certificateFingerprint(certificateDer(cert));
    s.signer_subject = certificateSubject(cert);
  } else if (s.problem.empty()) {
    s.problem = "no signer certificate in the signature";
    s.digest_valid = false;
  }
  sk_X509_free(signers);
}

}  // namespace

std::vector<PdfSignature> findPdfSignatures(std::string_view pdf) {
  std::vector<PdfSignature> out;
  for (std::size_t at = pdf.find("/ByteRange"); at != std::string_view::npos;
       at = pdf.find("/ByteRange", at + 1)) {
    PdfSignature s;
    if (!parseRange(pdf, at + 10, s.range)) continue;
    const long long n = static_cast<long long>(pdf.size());
    const long long* r = s.range;
    if (r[1] < 1 || r[2] <= r[1] || r[0] + r[1] > n || r[2] + r[3] > n) continue;
    // the gap must be exactly the signature's /Contents <hex>
    const std::size_t lt = static_cast<std::size_t>(r[0] + r[1]);
    const std::size_t gt = static_cast<std::size_t>(r[2] - 1);
    const std::size_t key = pdf.rfind("/Contents", lt);
    if (pdf[lt] != '<' || pdf[gt] != '>' || key == std::string_view::npos || lt - key > 16)
      continue;
    const std::size_t obj = pdf.rfind("obj", at), end = pdf.find("endobj", at);
    const std::string_view dict = pdf.substr(
        obj == std::string_view::npos ? 0 : obj,
        end == std::string_view::npos ? 0 : end - (obj == std::string_view::npos ? 0 : obj));
    s.sub_filter = valueOf(dict, "/SubFilter");
    s.signed_at = valueOf(dict, "/M");
    s.signed_end = r[2] + r[3];
    s.whole_file = r[0] == 0 && s.signed_end == n;
    const std::string der = fromHex(pdf.substr(lt + 1, gt - lt - 1));
    if (der.empty())
      s.problem = "its /Contents is not a hex string";
    else
      checkCms(der, signedBytes(pdf, r), s);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace romscope::sign
