// OpenIGTLink streaming: packing one frame, and what publish() costs the frame loop with four
// clients reading and with one of them stalled (its queue full: a drop, never a wait).
#include <atomic>
#include <netinet/in.h>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/stream/igtl_messages.h"
#include "core/stream/igtl_server.h"

using namespace romscope;

namespace {

IgtlFrame benchFrame(std::uint32_t i) {
  IgtlFrame f;
  f.device_frame = i;
  f.timestamp_ns = 1'700'000'000'000'000'000ull + i * 2'500'000ull;
  f.carriers = {{"DistalToTracker", Eigen::Matrix3d::Identity(), {1, 2, 3}, true},
                {"ProximalToTracker", Eigen::Matrix3d::Identity(), {4, 5, 6}, true}};
  f.joint = {"DistalToProximal", Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), true};
  f.angles = {{"RKneeFlexion", 45.0}, {"RKneeVarus", 1.0}, {"RKneeIntRotation", -3.0}};
  f.valid = true;
  return f;
}

int connectTo(int port, int receive_buffer) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (receive_buffer > 0)
    ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof receive_buffer);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(static_cast<std::uint16_t>(port));
  sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::connect(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa);
  return fd;
}

}  // namespace

static void BM_IgtlPackFrame(benchmark::State& state) {
  const IgtlFrame f = benchFrame(1);
  for (auto _ : state) benchmark::DoNotOptimize(packIgtlFrame(f));
}
BENCHMARK(BM_IgtlPackFrame);

// Arg: stalled clients among the four. The readers drain their sockets as fast as they can.
static void BM_IgtlPublish_FourClients(benchmark::State& state) {
  IgtlServerOptions options;
  options.endpoint.port = 0;
  options.send_buffer_bytes = 4096;
  IgtlServer server(options);
  const int stalled = static_cast<int>(state.range(0));
  std::vector<int> fds;
  for (int c = 0; c < 4; ++c) fds.push_back(connectTo(server.port(), c < stalled ? 4096 : 0));
  while (server.stats().clients.size() < 4) std::this_thread::yield();
  std::atomic<bool> stop{false};
  std::vector<std::thread> readers;
  for (int c = stalled; c < 4; ++c)
    readers.emplace_back([&, c] {
      char buf[65536];
      while (!stop.load() && ::recv(fds[static_cast<std::size_t>(c)], buf, sizeof buf, 0) > 0) {
      }
    });
  std::uint32_t i = 0;
  for (auto _ : state) server.publish(benchFrame(++i));
  const IgtlServerStats s = server.stats();
  state.counters["dropped"] = static_cast<double>(s.dropped);
  stop = true;
  for (int fd : fds) ::shutdown(fd, SHUT_RDWR);
  for (auto& t : readers) t.join();
  for (int fd : fds) ::close(fd);
}
BENCHMARK(BM_IgtlPublish_FourClients)->Arg(0)->Arg(1)->UseRealTime();
