// The store's own key: made on first use (0600), the same key and fingerprint when read again,
// refused when others may read it; an institution's PKCS#12 opened with its password, refused
// with a wrong one.
#include "core/sign/signing_key.h"

#include <filesystem>
#include <openssl/pkcs12.h>
#include <sys/stat.h>
#include <unistd.h>

#include <doctest/doctest.h>

#include "core/sign/openssl_handles.h"

using namespace romscope::sign;
namespace fs = std::filesystem;

namespace {

fs::path scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("romscope_key_" + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// A PKCS#12 of the store key's key and certificate, as an institution's CA would hand one out.
void writePkcs12(const SigningKey& key, const fs::path& path, const char* password) {
  const SigningKeyData& d = key.data();
  std::unique_ptr<PKCS12, OpenSslFree<PKCS12_free>> p12(
      PKCS12_create(password, "clinic", d.key.get(), d.certificate.get(), nullptr, 0, 0, 0, 0, 0));
  REQUIRE(p12);
  BioPtr out(BIO_new_file(path.c_str(), "wb"));
  REQUIRE(i2d_PKCS12_bio(out.get(), p12.get()) == 1);
}

}  // namespace

TEST_CASE("the store key is made once, private, and read back the same") {
  const fs::path path = scratch() / "sub" / "store.db.signing-key.pem";
  CHECK(SigningKey::existingStoreKey(path.string()) == nullptr);
  const SigningKey made = SigningKey::storeKey(path.string(), "romscope store SQLite /x.db");
  struct stat st {};
  REQUIRE(stat(path.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0600);
  CHECK(made.fingerprint().size() == 64);
  CHECK(made.subject().find("CN=romscope store SQLite /x.db") != std::string::npos);
  const SigningKey again = SigningKey::storeKey(path.string(), "ignored: it exists");
  CHECK(again.fingerprint() == made.fingerprint());
  const auto existing = SigningKey::existingStoreKey(path.string());
  REQUIRE(existing);
  CHECK(existing->fingerprint() == made.fingerprint());
  fs::remove(path);
  CHECK(SigningKey::storeKey(path.string(), "x").fingerprint() != made.fingerprint());
}

TEST_CASE("a store key that others may read is refused") {
  const fs::path path = scratch() / "open.pem";
  SigningKey::storeKey(path.string(), "x");
  chmod(path.c_str(), 0644);
  CHECK_THROWS_WITH_AS(SigningKey::storeKey(path.string(), "x"), doctest::Contains("chmod 600"),
                       SigningError);
}

TEST_CASE("a damaged key file names the file") {
  const fs::path path = scratch() / "bad.pem";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("-----BEGIN PRIVATE KEY-----\nnot base64\n", f);
    std::fclose(f);
  }
  chmod(path.c_str(), 0600);
  CHECK_THROWS_WITH_AS(SigningKey::storeKey(path.string(), "x"),
                       doctest::Contains((path.string() + ": holds no private key").c_str()),
                       SigningError);
}

TEST_CASE("an institution's PKCS#12: opened with its password, refused without") {
  const SigningKey store = SigningKey::storeKey((scratch() / "for-p12.pem").string(), "Clinic CA");
  const fs::path p12 = scratch() / "clinic.p12";
  writePkcs12(store, p12, "s3cret");
  const SigningKey opened = SigningKey::fromPkcs12(p12.string(), "s3cret");
  CHECK(opened.fingerprint() == store.fingerprint());
  CHECK_THROWS_WITH_AS(SigningKey::fromPkcs12(p12.string(), "wrong"),
                       doctest::Contains("wrong password"), SigningError);
  CHECK_THROWS_WITH_AS(SigningKey::fromPkcs12((scratch() / "none.p12").string(), "x"),
                       doctest::Contains("cannot be read"), SigningError);
}
