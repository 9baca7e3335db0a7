// Tests core/io/sha256.cpp against the FIPS 180-4 example vectors, across the padding boundaries
// and through files.
#include "core/io/sha256.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <doctest/doctest.h>

#include "input_error_capture.h"

using namespace romscope;

namespace {

// Bytes (i·mul + add) mod m, i = 0…n−1: a reproducible pattern (expected digests from Python's
// hashlib).
std::string pattern(std::size_t n, unsigned mul, unsigned add, unsigned mod) {
  std::string s(n, '\0');
  for (std::size_t i = 0; i < n; ++i) s[i] = static_cast<char>((i * mul + add) % mod);
  return s;
}

}  // namespace

TEST_CASE("FIPS 180-4 examples: empty, abc, the 448-bit and 896-bit messages, a million a") {
  CHECK(sha256Hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(sha256Hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(sha256Hex(
            "abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklm"
            "nopqrlmnopqrsmnopqrstnopqrstu") ==
        "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
  CHECK(sha256Hex(std::string(1000000, 'a')) ==
        "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("lengths around the padding boundaries (55, 56, 63, 64, 65, 119, 120 bytes)") {
  const std::pair<std::size_t, const char*> cases[] = {
      {55, "e7313d333c272e639f790978283f9eb392e843d0f29b7016828bb1daa4aac70b"},
      {56, "4324d65f3c103567f5589c710bc08f8523f929a9272e3af36fc968e52abc6c27"},
      {63, "81c80242132f230c3bd41b3e63bbcff16107339549214a99614ff26664625055"},
      {64, "39e3d7b6b5d075d37d053ad89b24b41bef4f3c29760c84447cab3f3be1882241"},
      {65, "aacca6ff74fdbb296d165a45cecfa04e5127bc008770fbbdd48006f2d2fae95e"},
      {119, "9ce7368e4daf32341631b492e80359dc9f594b48453cd0dd5bf0b19279cc177e"},
      {120, "7836b787757e95e58b3ca5aec90b1b004e8deba1e50e9675af9cabf1a13a04b5"},
  };
  for (const auto& [n, digest] : cases) {
    CAPTURE(n);
    CHECK(sha256Hex(pattern(n, 7, 3, 256)) == digest);
  }
}

TEST_CASE("update in pieces of any size gives the one-shot digest") {
  const std::string data = pattern(1000, 7, 3, 256);
  const std::string whole = sha256Hex(data);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    Sha256 h;
    std::size_t at = 0;
    while (at < data.size()) {
      const std::size_t n =
          std::min(data.size() - at, std::uniform_int_distribution<std::size_t>(0, 130)(rng));
      h.update(data.data() + at, n);
      at += n;
    }
    CHECK(h.hexDigest() == whole);
  }
}

TEST_CASE("sha256File reads a file of several read blocks; a missing file names itself") {
  const auto path = std::filesystem::temp_directory_path() /
                    ("romscope_sha256_" + std::to_string(std::random_device{}()) + ".bin");
  {
    std::ofstream out(path, std::ios::binary);
    out << pattern(200003, 131, 17, 251);  // 3 × 64 KiB + a partial block
  }
  CHECK(sha256File(path) == "e0864fb0ff5d65021507bdfc1942aae777c8955f05322280362177cdf82b1c6e");
  { std::ofstream out(path, std::ios::binary | std::ios::trunc); }
  CHECK(sha256File(path) == sha256Hex(""));
  std::filesystem::remove(path);
  const std::string e = test::errorOf([&] { sha256File(path); });
  CHECK(e.find(path.string()) != std::string::npos);
  CHECK(e.find("cannot be opened") != std::string::npos);
}
