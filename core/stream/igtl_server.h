#pragma once
// The OpenIGTLink server (docs/openigtlink.md): our own listening socket (1.11's ServerSocket binds
// every interface), loopback by default, any number of clients. The frame loop publishes each
// frame: packed once, queued to every client's bounded queue, one wake-up of the server's I/O
// thread, which writes every client on non-blocking sockets. A client that reads slowly or not at
// all only fills its own socket and queue: the oldest frame is dropped and counted for that
// client, and neither the frame loop nor the other clients ever wait for it.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/error/error.h"
#include "core/stream/igtl_frame.h"

namespace romscope {

class IgtlError : public Error {
 public:
  explicit IgtlError(const std::string& what) : Error(ErrorKind::Stream, what) {}
};

inline constexpr int kIgtlDefaultPort = 18944;  // 3D Slicer's default

struct IgtlEndpoint {
  std::string host = "127.0.0.1";  // loopback unless asked; "0.0.0.0" = every interface
  int port = kIgtlDefaultPort;     // 0: any free port (see IgtlServer::port())
};
// "[HOST:]PORT" ("18944", "0.0.0.0:18944", "[::1]:18944"); throws IgtlError saying what is wrong.
IgtlEndpoint parseIgtlEndpoint(std::string_view text);

struct IgtlServerOptions {
  IgtlEndpoint endpoint;
  double rate_hz = 0;             // 0: every frame; else at most this many a second (tracker time)
  std::size_t queue_frames = 64;  // per client: beyond it the oldest frame is dropped, counted
  int send_buffer_bytes = 0;      // SO_SNDBUF of each client socket, 0 = the system's
};

struct IgtlClientStats {
  int id = 0;
  std::string peer;  // "127.0.0.1:50122"
  std::uint64_t frames_sent = 0, messages_sent = 0, bytes_sent = 0;
  std::uint64_t dropped = 0;   // frames this client's queue dropped
  std::uint64_t requests = 0;  // GET_/STT_/STP_ answered
  std::uint64_t skipped = 0;   // messages received and skipped (not understood, header v2)
  std::size_t queued = 0;
  std::uint8_t types = 0;  // IgtlTypeBit: what it is sent
};

struct IgtlServerStats {
  std::vector<IgtlClientStats> clients;
  std::uint64_t frames_published = 0;  // handed to publish()
  std::uint64_t frames_thinned = 0;    // left out by the rate limit
  std::uint64_t clients_served = 0;    // connections accepted so far
  std::uint64_t messages_sent = 0;     // over every client, gone ones included
  std::uint64_t dropped = 0;           // over every client, gone ones included
};

class IgtlServer {
 public:
  explicit IgtlServer(IgtlServerOptions options);  // listens now; throws IgtlError
  ~IgtlServer();
  IgtlServer(const IgtlServer&) = delete;
  IgtlServer& operator=(const IgtlServer&) = delete;

  int port() const;                    // the bound port
  const std::string& address() const;  // "127.0.0.1:18944"
  bool hasClients() const;
  // The frame loop, one thread: packs once for every client; never blocks on a client.
  void publish(const IgtlFrame& frame);
  IgtlServerStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace romscope
