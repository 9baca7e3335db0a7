#pragma once
// The key a report is signed with: the institution's PKCS#12 (a private key, its certificate and
// chain), or the store's own key pair and self-signed certificate, made on first use beside the
// store (mode 0600). OpenSSL stays behind this header.
#include <memory>
#include <stdexcept>
#include <string>

#include "core/error/error.h"

namespace romscope::sign {

// A key that cannot be loaded, made or used; the message names the file and why.
class SigningError : public Error {
 public:
  explicit SigningError(const std::string& what) : Error(ErrorKind::Signing, what) {}
};

struct SigningKeyData;  // OpenSSL's key, certificate and chain

class SigningKey {
 public:
  // A PKCS#12 file (.p12/.pfx) and its password.
  static SigningKey fromPkcs12(const std::string& path, const std::string& password);
  // The PEM file at `path` (key and certificate); made when it does not exist: an ECDSA P-256
  // key and a self-signed certificate for `common_name`, valid 30 years, written 0600.
  static SigningKey storeKey(const std::string& path, const std::string& common_name);
  // The store key at `path` if it exists (db info, verify), without making one.
  static std::unique_ptr<SigningKey> existingStoreKey(const std::string& path);

  SigningKey(SigningKey&&) noexcept;
  SigningKey& operator=(SigningKey&&) noexcept;
  ~SigningKey();

  // SHA-256 of the certificate's DER, 64 lower-case hex digits (what `db info`, the report's
  // audit block and `verify` print).
  const std::string& fingerprint() const { return fingerprint_; }
  const std::string& subject() const { return subject_; }  // "CN=…, O=…"
  const SigningKeyData& data() const { return *data_; }

 private:
  explicit SigningKey(std::unique_ptr<SigningKeyData> data);
  std::unique_ptr<SigningKeyData> data_;
  std::string fingerprint_, subject_;
};

// "SHA256-fingerprint" of a DER certificate; the same form as SigningKey::fingerprint().
std::string certificateFingerprint(const std::string& der);

}  // namespace romscope::sign
