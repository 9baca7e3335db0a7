#include "core/stream/igtl_server.h"

#include <arpa/inet.h>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <mutex>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

#include "core/stream/igtl_client.h"
#include "core/tracking/tracker_frame.h"

namespace romscope {
namespace {

std::string sockaddrText(const sockaddr_storage& sa) {
  char host[INET6_ADDRSTRLEN] = "?";
  int port = 0;
  if (sa.ss_family == AF_INET) {
    const auto* in = reinterpret_cast<const sockaddr_in*>(&sa);
    inet_ntop(AF_INET, &in->sin_addr, host, sizeof host);
    port = ntohs(in->sin_port);
    return std::string(host) + ":" + std::to_string(port);
  }
  const auto* in6 = reinterpret_cast<const sockaddr_in6*>(&sa);
  inet_ntop(AF_INET6, &in6->sin6_addr, host, sizeof host);
  port = ntohs(in6->sin6_port);
  return "[" + std::string(host) + "]:" + std::to_string(port);
}

// Binds and listens on host:port; returns the socket. Throws IgtlError naming the address.
int listenOn(const IgtlEndpoint& e) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string where = e.host + ":" + std::to_string(e.port);
  const std::string port = std::to_string(e.port);
  if (const int rc = getaddrinfo(e.host.c_str(), port.c_str(), &hints, &found); rc != 0)
    throw IgtlError("cannot listen on " + where + ": " + gai_strerror(rc));
  std::string error = "no address";
  int fd = -1;
  for (addrinfo* a = found; a && fd < 0; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    const int on = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
    if (::bind(fd, a->ai_addr, a->ai_addrlen) != 0 || ::listen(fd, 16) != 0) {
      error = std::strerror(errno);
      ::close(fd);
      fd = -1;
    }
  }
  freeaddrinfo(found);
  if (fd < 0)
    throw IgtlError("cannot listen on " + where + ": " + error +
                    (error == std::strerror(EADDRINUSE) ? " (choose another port)" : ""));
  return fd;
}

}  // namespace

IgtlEndpoint parseIgtlEndpoint(std::string_view text) {
  IgtlEndpoint e;
  std::string_view port = text;
  if (const auto colon = text.rfind(':'); colon != std::string_view::npos) {
    std::string_view host = text.substr(0, colon);
    if (host.size() >= 2 && host.front() == '[' && host.back() == ']')
      host = host.substr(1, host.size() - 2);
    if (host.empty())
      throw IgtlError("\"" + std::string(text) + "\": the host before ':' is empty");
    e.host = std::string(host);
    port = text.substr(colon + 1);
  }
  int value = -1;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || ec != std::errc() || end != port.data() + port.size() || value < 0 ||
      value > 65535)
    throw IgtlError("\"" + std::string(text) +
                    "\": expected [HOST:]PORT with PORT 0-65535 (0 = any free port)");
  e.port = value;
  return e;
}

struct IgtlServer::Impl {
  IgtlServerOptions options;
  int listen_fd = -1;
  int wake_fd = -1;
  int port = 0;
  std::string address;

  mutable std::mutex clients_mutex;
  std::vector<std::unique_ptr<IgtlConnection>> clients;  // guarded by clients_mutex
  std::atomic<int> client_count{0};
  std::mutex latest_mutex;
  IgtlFramePtr latest;  // guarded by latest_mutex, for GET_

  std::atomic<bool> stopping{false};
  std::atomic<std::uint64_t> published{0}, thinned{0}, served{0};
  std::atomic<std::uint64_t> gone_messages{0}, gone_dropped{0};
  std::uint64_t next_due_ns = 0;  // the frame loop's own (rate limit)
  int next_id = 1;                // the I/O thread's own
  std::thread io;                 // ioLoop()

  void wake() const {
    const std::uint64_t one = 1;
    [[maybe_unused]] const auto n = ::write(wake_fd, &one, sizeof one);
  }
  IgtlFramePtr latestFrame() {
    const std::lock_guard lock(latest_mutex);
    return latest;
  }
  void accept();
  void ioLoop();
  void remove(std::size_t index);
  bool due(std::uint64_t timestamp_ns);
};

void IgtlServer::Impl::accept() {
  sockaddr_storage sa{};
  socklen_t len = sizeof sa;
  const int fd = ::accept4(listen_fd, reinterpret_cast<sockaddr*>(&sa), &len, SOCK_CLOEXEC);
  if (fd < 0) return;
  const int on = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &on, sizeof on);  // a frame goes out at once
  if (options.send_buffer_bytes > 0)
    ::setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &options.send_buffer_bytes,
                 sizeof options.send_buffer_bytes);
  auto client =
      std::make_unique<IgtlConnection>(fd, next_id++, sockaddrText(sa), options.queue_frames);
  const std::lock_guard lock(clients_mutex);
  clients.push_back(std::move(client));
  client_count.store(static_cast<int>(clients.size()), std::memory_order_release);
  served.fetch_add(1, std::memory_order_relaxed);
}

void IgtlServer::Impl::remove(std::size_t index) {
  std::unique_ptr<IgtlConnection> gone;
  {
    const std::lock_guard lock(clients_mutex);
    gone = std::move(clients[index]);
    clients.erase(clients.begin() + static_cast<std::ptrdiff_t>(index));
    client_count.store(static_cast<int>(clients.size()), std::memory_order_release);
    const IgtlClientStats s = gone->stats();
    gone_messages.fetch_add(s.messages_sent, std::memory_order_relaxed);
    gone_dropped.fetch_add(s.dropped, std::memory_order_relaxed);
  }
}

// The one I/O thread: accepts, reads every client's requests, writes every client's frames.
// Woken by publish() (one eventfd write per frame, whatever the number of clients) and by
// sockets that drained.
void IgtlServer::Impl::ioLoop() {
  std::vector<pollfd> fds;
  while (!stopping.load(std::memory_order_acquire)) {
    fds.assign({{wake_fd, POLLIN, 0}, {listen_fd, POLLIN, 0}});
    for (const auto& c : clients)  // only this thread changes the list: no lock to read it
      fds.push_back({c->fd(), static_cast<short>(POLLIN | (c->blocked() ? POLLOUT : 0)), 0});
    if (::poll(fds.data(), fds.size(), 500) < 0 && errno != EINTR) break;
    if (fds[0].revents & POLLIN) {
      std::uint64_t count = 0;
      [[maybe_unused]] const auto n = ::read(wake_fd, &count, sizeof count);
    }
    for (std::size_t i = fds.size(); i-- > 2;) {  // backwards: remove() keeps lower indices
      IgtlConnection* c = clients[i - 2].get();
      bool alive = true;
      if (fds[i].revents & (POLLIN | POLLHUP | POLLERR))
        alive = c->readAvailable([this] { return latestFrame(); });
      // a full socket waits for POLLOUT; the others take what was queued (and any answer)
      if (alive && (!c->blocked() || (fds[i].revents & POLLOUT))) alive = c->flush();
      if (!alive) remove(i - 2);
    }
    if (fds[1].revents & POLLIN) accept();
  }
}

bool IgtlServer::Impl::due(std::uint64_t timestamp_ns) {
  if (options.rate_hz <= 0) return true;
  const auto period = static_cast<std::uint64_t>(1e9 / options.rate_hz);
  if (next_due_ns != 0 && timestamp_ns < next_due_ns) return false;
  // on time: the next one a period after this slot (the average rate is exact); late or
  // the first: a period from now
  next_due_ns = (next_due_ns == 0 || timestamp_ns - next_due_ns > period) ? timestamp_ns + period
                                                                          : next_due_ns + period;
  return true;
}

IgtlServer::IgtlServer(IgtlServerOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = std::move(options);
  m.listen_fd = listenOn(m.options.endpoint);
  sockaddr_storage sa{};
  socklen_t len = sizeof sa;
  ::getsockname(m.listen_fd, reinterpret_cast<sockaddr*>(&sa), &len);
  m.address = sockaddrText(sa);
  m.port = sa.ss_family == AF_INET ? ntohs(reinterpret_cast<sockaddr_in*>(&sa)->sin_port)
                                   : ntohs(reinterpret_cast<sockaddr_in6*>(&sa)->sin6_port);
  m.wake_fd = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (m.wake_fd < 0) {
    ::close(m.listen_fd);
    throw IgtlError(std::string("eventfd: ") + std::strerror(errno));
  }
  m.io = std::thread([&m] { m.ioLoop(); });
}

IgtlServer::~IgtlServer() {
  Impl& m = *impl_;
  m.stopping.store(true, std::memory_order_release);
  m.wake();
  m.io.join();
  {
    const std::lock_guard lock(m.clients_mutex);
    m.clients.clear();  // each closes its socket
  }
  ::close(m.listen_fd);
  ::close(m.wake_fd);
}

int IgtlServer::port() const {
  return impl_->port;
}

const std::string& IgtlServer::address() const {
  return impl_->address;
}

bool IgtlServer::hasClients() const {
  return impl_->client_count.load(std::memory_order_acquire) > 0;
}

void IgtlServer::publish(const IgtlFrame& frame) {
  Impl& m = *impl_;
  const std::int64_t start = frame.made_ns != 0 ? frame.made_ns : steadyNowNs();
  m.published.fetch_add(1, std::memory_order_relaxed);
  if (!m.due(frame.timestamp_ns)) {
    m.thinned.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  if (!hasClients()) return;  // nobody to pack for
  auto packed = std::make_shared<IgtlPacked>(packIgtlFrame(frame));
  packed->made_ns = start;
  IgtlFramePtr shared = std::move(packed);
  {
    const std::lock_guard lock(m.latest_mutex);
    m.latest = shared;
  }
  {
    const std::lock_guard lock(m.clients_mutex);
    for (const auto& c : m.clients) c->push(shared);
  }
  m.wake();  // one wake-up for every client: the I/O thread writes them all
}

IgtlServerStats IgtlServer::stats() const {
  const Impl& m = *impl_;
  IgtlServerStats s;
  s.frames_published = m.published.load(std::memory_order_relaxed);
  s.frames_thinned = m.thinned.load(std::memory_order_relaxed);
  s.clients_served = m.served.load(std::memory_order_relaxed);
  const std::lock_guard lock(m.clients_mutex);  // remove() moves a client's counts under it
  s.messages_sent = m.gone_messages.load(std::memory_order_relaxed);
  s.dropped = m.gone_dropped.load(std::memory_order_relaxed);
  for (const auto& c : m.clients) {
    s.clients.push_back(c->stats());
    s.messages_sent += s.clients.back().messages_sent;
    s.dropped += s.clients.back().dropped;
  }
  return s;
}

}  // namespace romscope
