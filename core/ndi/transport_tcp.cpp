// TCP transport (Polaris Vega, port 8765). Non-blocking connect bounded by poll; reads and
// writes through the shared poll helpers (fd_io.h). No SO_RCVTIMEO: Linux wants a struct timeval
// there, and ndicapi's int got EINVAL and left its reads blocking (docs/combined-api.md §1.5).
#include <cerrno>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <stdexcept>
#include <string>
#include <sys/socket.h>
#include <unistd.h>
#include <utility>

#include "core/error/error.h"
#include "core/ndi/fd_io.h"
#include "core/ndi/transport.h"

namespace romscope::ndi {
namespace {

using detail::errnoText;
using detail::UniqueFd;

std::string urlOf(const std::string& host, int port) {
  const bool v6 = host.find(':') != std::string::npos;
  return "tcp://" + (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

std::string numericAddress(const addrinfo& ai) {
  char buf[NI_MAXHOST] = {};
  if (::getnameinfo(ai.ai_addr, ai.ai_addrlen, buf, sizeof buf, nullptr, 0, NI_NUMERICHOST) != 0) {
    return "?";
  }
  return ai.ai_family == AF_INET6 ? "[" + std::string(buf) + "]" : std::string(buf);
}

// One connect attempt bounded by deadline. Returns the socket, or an empty one with why set.
UniqueFd connectOne(const addrinfo& ai, const detail::Deadline& deadline, int timeout_ms,
                    std::string& why) {
  UniqueFd fd(
      ::socket(ai.ai_family, ai.ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, ai.ai_protocol));
  if (!fd) {
    why = "socket: " + errnoText(errno);
    return {};
  }
  if (::connect(fd.get(), ai.ai_addr, ai.ai_addrlen) == 0) return fd;
  // EINTR: the connection goes on in the background, exactly as with EINPROGRESS.
  if (errno != EINPROGRESS && errno != EINTR) {
    why = errnoText(errno);
    return {};
  }
  for (;;) {
    pollfd p{fd.get(), POLLOUT, 0};
    const int r = ::poll(&p, 1, deadline.pollMs());
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) {
      why = "poll: " + errnoText(errno);
      return {};
    }
    if (r == 0) {
      why = "timed out after " + std::to_string(timeout_ms) + " ms";
      return {};
    }
    break;
  }
  int err = 0;
  socklen_t len = sizeof err;
  if (::getsockopt(fd.get(), SOL_SOCKET, SO_ERROR, &err, &len) != 0) err = errno;
  if (err != 0) {
    why = errnoText(err);
    return {};
  }
  return fd;
}

void tune(int fd) {
  const int one = 1;
  // Commands and replies are short: no Nagle delay.
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  // Notice a Vega that vanished while the link is idle (after ~10 s + 3 × 5 s) instead of never.
  ::setsockopt(fd, SOL_SOCKET, SO_KEEPALIVE, &one, sizeof one);
  const int idle = 10, interval = 5, count = 3;
  ::setsockopt(fd, IPPROTO_TCP, TCP_KEEPIDLE, &idle, sizeof idle);
  ::setsockopt(fd, IPPROTO_TCP, TCP_KEEPINTVL, &interval, sizeof interval);
  ::setsockopt(fd, IPPROTO_TCP, TCP_KEEPCNT, &count, sizeof count);
}

}  // namespace

// timeout_ms bounds the connect over all addresses the name gives (< 0: the kernel's own limit,
// about two minutes). The name lookup itself (getaddrinfo, e.g. an mDNS "P9-00312.local") is not
// bounded by it. host may be a name, an IPv4 address, or an IPv6 address with or without [ ].
std::unique_ptr<Transport> openTcp(const std::string& host_in, int port, int timeout_ms) {
  std::string host = host_in;
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
  }
  const std::string url = urlOf(host, port);
  const auto fail = [&](const std::string& why) -> std::unique_ptr<Transport> {
    throw Error(ErrorKind::Device, "cannot connect to " + url + ": " + why);
  };
  if (host.empty()) return fail("no host name given");
  if (port < 1 || port > 65535) return fail("port out of range (1…65535)");

  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_protocol = IPPROTO_TCP;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* list = nullptr;
  const std::string service = std::to_string(port);
  if (const int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &list); rc != 0) {
    return fail(rc == EAI_SYSTEM ? errnoText(errno) : std::string(::gai_strerror(rc)));
  }
  const std::unique_ptr<addrinfo, void (*)(addrinfo*)> owner(list, ::freeaddrinfo);

  const detail::Deadline deadline(timeout_ms);
  std::string reasons, last_why;
  int tried = 0;
  for (const addrinfo* ai = list; ai != nullptr; ai = ai->ai_next) {
    std::string why;
    UniqueFd fd = connectOne(*ai, deadline, timeout_ms, why);
    if (fd) {
      tune(fd.get());
      return std::make_unique<detail::FdTransport>(std::move(fd), url);
    }
    ++tried;
    last_why = why;
    if (!reasons.empty()) reasons += "; ";
    reasons += numericAddress(*ai) + ": " + why;
    if (deadline.expired()) break;
  }
  // One address: just the reason ("Connection refused"); several: each one with its address.
  if (tried == 0) return fail("no address");
  return fail(tried == 1 ? last_why : reasons);
}

}  // namespace romscope::ndi
