#pragma once
// RAII for the OpenSSL objects the signing code holds, and the key data behind SigningKey.
#include <memory>
#include <openssl/bio.h>
#include <openssl/cms.h>
#include <openssl/evp.h>
#include <openssl/x509.h>
#include <string>

#include "core/sign/signing_key.h"

namespace romscope::sign {

template <auto Free>
struct OpenSslFree {
  template <typename T>
  void operator()(T* p) const {
    Free(p);
  }
};
using BioPtr = std::unique_ptr<BIO, OpenSslFree<BIO_free_all>>;
using PkeyPtr = std::unique_ptr<EVP_PKEY, OpenSslFree<EVP_PKEY_free>>;
using X509Ptr = std::unique_ptr<X509, OpenSslFree<X509_free>>;
using CmsPtr = std::unique_ptr<CMS_ContentInfo, OpenSslFree<CMS_ContentInfo_free>>;
struct X509StackFree {
  void operator()(STACK_OF(X509) * s) const { sk_X509_pop_free(s, X509_free); }
};
using X509StackPtr = std::unique_ptr<STACK_OF(X509), X509StackFree>;

struct SigningKeyData {
  PkeyPtr key;
  X509Ptr certificate;
  X509StackPtr chain;  // may be empty
};

// The last OpenSSL error as text ("no error detail" when the queue is empty); clears the queue.
std::string openSslError();
std::string certificateDer(X509* certificate);
std::string certificateSubject(X509* certificate);

}  // namespace romscope::sign
