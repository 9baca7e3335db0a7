// romscope measure --igtl: a client connected while measure runs gets the carriers, the joint
// and the elbow's angles with correct CRCs; bad values and a port in use give clear errors.
#include <arpa/inet.h>
#include <map>
#include <netinet/in.h>
#include <poll.h>
#include <set>
#include <string>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

#include <doctest/doctest.h>

#include "core/stream/igtl_server.h"
#include "core/stream/igtl_wire.h"
#include "support/run_romscope.h"
#include "support/wait_until.h"

namespace {

using romscope::test::Result;

const std::string kCarriers = std::string(ROMSCOPE_ASSETS_DIR) + "/carriers/default.json";
const std::string kElbow =
    " --carriers " + kCarriers + " --distal distal --proximal proximal --joint elbow --side right";

// A port nobody listens on now (the kernel's choice for a socket bound to port 0).
int freePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa);
  socklen_t len = sizeof sa;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len);
  ::close(fd);
  return ntohs(sa.sin_port);
}

bool readExactly(int fd, std::uint8_t* out, std::size_t n) {
  for (std::size_t have = 0; have < n;) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 3000) <= 0) return false;
    const ssize_t got = ::recv(fd, out + have, n - have, 0);
    if (got <= 0) return false;
    have += static_cast<std::size_t>(got);
  }
  return true;
}

}  // namespace

TEST_CASE("measure --igtl: bad values and a port in use are clear errors") {
  Result r =
      romscope::test::runRomscope("measure --device sim" + kElbow + " --output - --igtl nonsense");
  CHECK(r.code == 2);
  CHECK(r.err.find("--igtl") != std::string::npos);
  r = romscope::test::runRomscope("measure --device sim" + kElbow + " --output - --igtl-rate 30");
  CHECK(r.code == 2);
  CHECK(r.err.find("--igtl-rate needs --igtl") != std::string::npos);

  romscope::IgtlServerOptions taken;
  taken.endpoint.port = 0;
  const romscope::IgtlServer occupant(taken);
  r = romscope::test::runRomscope("measure --device sim" + kElbow +
                                  " --seconds 1 --output - --igtl " +
                                  std::to_string(occupant.port()));
  CHECK(r.code == 1);
  CHECK(r.err.find("cannot listen on 127.0.0.1:" + std::to_string(occupant.port())) !=
        std::string::npos);
  CHECK(r.err.find("in use") != std::string::npos);
}

TEST_CASE("measure --device sim --igtl PORT streams the exam to a client") {
  const int port = freePort();
  Result r;
  std::thread measure([&] {
    r = romscope::test::runRomscope("measure --device sim" + kElbow +
                                    " --neutral-seconds 1 --seconds 4 --output - --igtl " +
                                    std::to_string(port));
  });
  int fd = -1;
  romscope::test::waitUntil([&] {  // until measure listens (a refused connect: not yet)
    fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_port = htons(static_cast<std::uint16_t>(port));
    sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) == 0) return true;
    ::close(fd);
    fd = -1;
    return false;
  });
  REQUIRE(fd >= 0);
  std::map<std::string, int> seen;  // "TYPE NAME" → count
  int bad_crc = 0;
  for (int n = 0; n < 600; ++n) {
    std::vector<std::uint8_t> m(romscope::kIgtlHeaderSize);
    if (!readExactly(fd, m.data(), m.size())) break;
    const auto h = romscope::parseIgtlHeader(
        std::span<const std::uint8_t, romscope::kIgtlHeaderSize>(m.data(), m.size()));
    m.resize(romscope::kIgtlHeaderSize + h.body_size);
    if (!readExactly(fd, m.data() + romscope::kIgtlHeaderSize, h.body_size)) break;
    if (romscope::igtlCrc64(std::span(m).subspan(romscope::kIgtlHeaderSize)) != h.crc) ++bad_crc;
    ++seen[h.type + " " + h.name];
  }
  ::close(fd);
  measure.join();
  CHECK(r.code == 0);
  CHECK(bad_crc == 0);
  for (const char* expected :
       {"TRANSFORM DistalToTracker", "TRANSFORM ProximalToTracker", "TRANSFORM DistalToProximal",
        "STRING RElbowFlexion", "STATUS DistalToProximal"})
    CHECK_MESSAGE(seen.count(expected) == 1, expected);
  CHECK(r.err.find("OpenIGTLink server on 127.0.0.1:" + std::to_string(port)) != std::string::npos);
  CHECK(r.err.find("1 clients served") != std::string::npos);
}
