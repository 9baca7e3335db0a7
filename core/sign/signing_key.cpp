#include "core/sign/signing_key.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs12.h>
#include <openssl/rand.h>
#include <openssl/x509v3.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/io/sha256.h"
#include "core/sign/openssl_handles.h"

namespace romscope::sign {
namespace {

constexpr long kValidDays = 30L * 365;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw SigningError(path + ": " + what + " (" + openSslError() + ")");
}

void addExtension(X509* cert, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, cert, cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  if (!ext || !X509_add_ext(cert, ext, -1)) {
    X509_EXTENSION_free(ext);
    throw SigningError("cannot add a certificate extension (" + openSslError() + ")");
  }
  X509_EXTENSION_free(ext);
}

SigningKeyData makeSelfSigned(const std::string& common_name) {
  SigningKeyData d;
  d.key.reset(EVP_EC_gen("P-256"));
  d.certificate.reset(X509_new());
  d.chain.reset(sk_X509_new_null());
  if (!d.key || !d.certificate || !d.chain)
    throw SigningError("cannot make a key pair (" + openSslError() + ")");
  X509* cert = d.certificate.get();
  unsigned char serial[8];
  RAND_bytes(serial, sizeof serial);
  serial[0] &= 0x7f;  // a positive serial number
  BIGNUM* bn = BN_bin2bn(serial, sizeof serial, nullptr);
  BN_to_ASN1_INTEGER(bn, X509_get_serialNumber(cert));
  BN_free(bn);
  X509_set_version(cert, 2);
  X509_gmtime_adj(X509_getm_notBefore(cert), 0);
  X509_time_adj_ex(X509_getm_notAfter(cert), kValidDays, 0, nullptr);
  X509_set_pubkey(cert, d.key.get());
  X509_NAME* name = X509_get_subject_name(cert);
  const auto add = [name](const char* field, const std::string& value) {
    X509_NAME_add_entry_by_txt(name, field, MBSTRING_UTF8,
                               reinterpret_cast<const unsigned char*>(value.c_str()), -1, -1, 0);
  };
  add("O", "romscope");
  add("CN", common_name);  // last: RFC 2253 names print it first
  X509_set_issuer_name(cert, name);
  addExtension(cert, NID_basic_constraints, "critical,CA:FALSE");
  addExtension(cert, NID_key_usage, "critical,digitalSignature,nonRepudiation");
  addExtension(cert, NID_subject_key_identifier, "hash");
  if (!X509_sign(cert, d.key.get(), EVP_sha256()))
    throw SigningError("cannot sign the certificate (" + openSslError() + ")");
  return d;
}

// Written beside the target 0600 and linked into place, so a second romscope racing to make the
// same key finds the first one's whole file, never half of it.
void writeNewPem(const std::string& path, const SigningKeyData& d) {
  const std::filesystem::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path(), ec);
  std::string temp = path + ".XXXXXX";
  const int fd = mkstemp(temp.data());
  if (fd < 0) throw SigningError(path + ": cannot be written: " + std::strerror(errno));
  fchmod(fd, 0600);
  BioPtr bio(BIO_new_fd(fd, BIO_CLOSE));
  const bool written =
      bio &&
      PEM_write_bio_PrivateKey(bio.get(), d.key.get(), nullptr, nullptr, 0, nullptr, nullptr) &&
      PEM_write_bio_X509(bio.get(), d.certificate.get()) && BIO_flush(bio.get()) == 1 &&
      fsync(fd) == 0;
  bio.reset();
  if (!written) {
    unlink(temp.c_str());
    fail(path, "cannot be written");
  }
  const int linked = link(temp.c_str(), path.c_str());
  const int link_errno = errno;
  unlink(temp.c_str());
  if (linked != 0 && link_errno != EEXIST)
    throw SigningError(path + ": cannot be written: " + std::strerror(link_errno));
}

SigningKeyData readPem(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0)
    throw SigningError(path + ": cannot be read: " + std::strerror(errno));
  if ((st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%03o", static_cast<unsigned>(st.st_mode & 0777));
    throw SigningError(path + ": the signing key is readable by others (mode " + mode +
                       "); make it private with chmod 600");
  }
  BioPtr bio(BIO_new_file(path.c_str(), "rb"));
  if (!bio) fail(path, "cannot be read");
  SigningKeyData d;
  d.key.reset(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
  if (!d.key) fail(path, "holds no private key");
  d.certificate.reset(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!d.certificate) fail(path, "holds no certificate after its key");
  if (X509_check_private_key(d.certificate.get(), d.key.get()) != 1)
    fail(path, "its certificate is not its key's");
  d.chain.reset(sk_X509_new_null());
  return d;
}

}  // namespace

std::string openSslError() {
  const unsigned long code = ERR_get_error();
  ERR_clear_error();
  if (code == 0) return "no error detail";
  char text[256];
  ERR_error_string_n(code, text, sizeof text);
  return text;
}

std::string certificateDer(X509* certificate) {
  unsigned char* der = nullptr;
  const int n = i2d_X509(certificate, &der);
  if (n <= 0) return {};
  std::string out(reinterpret_cast<char*>(der), static_cast<std::size_t>(n));
  OPENSSL_free(der);
  return out;
}

std::string certificateSubject(X509* certificate) {
  BioPtr bio(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(bio.get(), X509_get_subject_name(certificate), 0,
                     XN_FLAG_RFC2253 & ~ASN1_STRFLGS_ESC_MSB);
  char* text = nullptr;
  const long n = BIO_get_mem_data(bio.get(), &text);
  return std::string(text, static_cast<std::size_t>(n));
}

std::string certificateFingerprint(const std::string& der) {
  return sha256Hex(der);
}

SigningKey::SigningKey(std::unique_ptr<SigningKeyData> data) : data_(std::move(data)) {
  fingerprint_ = certificateFingerprint(certificateDer(data_->certificate.get()));
  subject_ = certificateSubject(data_->certificate.get());
}
SigningKey::SigningKey(SigningKey&&) noexcept = default;
SigningKey& SigningKey::operator=(SigningKey&&) noexcept = default;
SigningKey::~SigningKey() = default;

SigningKey SigningKey::fromPkcs12(const std::string& path, const std::string& password) {
  BioPtr bio(BIO_new_file(path.c_str(), "rb"));
  if (!bio) fail(path, "cannot be read");
  std::unique_ptr<PKCS12, OpenSslFree<PKCS12_free>> p12(d2i_PKCS12_bio(bio.get(), nullptr));
  if (!p12) fail(path, "is not a PKCS#12 file");
  EVP_PKEY* key = nullptr;
  X509* cert = nullptr;
  STACK_OF(X509)* chain = nullptr;
  if (!PKCS12_parse(p12.get(), password.c_str(), &key, &cert, &chain))
    fail(path, "cannot be opened (wrong password, or an algorithm OpenSSL does not offer)");
  auto d = std::make_unique<SigningKeyData>();
  d->key.reset(key);
  d->certificate.reset(cert);
  d->chain.reset(chain ? chain : sk_X509_new_null());
  if (!d->key || !d->certificate)
    throw SigningError(path + ": holds no private key and certificate");
  return SigningKey(std::move(d));
}

SigningKey SigningKey::storeKey(const std::string& path, const std::string& common_name) {
  if (!std::filesystem::exists(path)) writeNewPem(path, makeSelfSigned(common_name));
  return SigningKey(std::make_unique<SigningKeyData>(readPem(path)));
}

std::unique_ptr<SigningKey> SigningKey::existingStoreKey(const std::string& path) {
  if (!std::filesystem::exists(path)) return nullptr;
  return std::unique_ptr<SigningKey>(
      new SigningKey(std::make_unique<SigningKeyData>(readPem(path))));
}

}  // namespace romscope::sign
