#pragma once
// The tests' own OpenIGTLink client: a blocking TCP socket that reads whole messages by their raw
// header, checks each body's CRC with libOpenIGTLink's crc64, and decodes the two bodies the
// server streams most (TRANSFORM, STRING) with the library's own classes.
#include <arpa/inet.h>
#include <array>
#include <cstdint>
#include <cstring>
#include <igtlMessageHeader.h>
#include <igtlStringMessage.h>
#include <igtlTransformMessage.h>
#include <netinet/in.h>
#include <optional>
#include <poll.h>
#include <string>
#include <sys/socket.h>
#include <unistd.h>
#include <vector>

#include "core/stream/igtl_wire.h"
#include "core/tracking/tracker_frame.h"

namespace romscope::test {

struct Received {
  IgtlHeader header;
  std::vector<std::uint8_t> raw;  // header + body
  std::int64_t received_ns = 0;   // steady clock when its last byte was read
  bool crc_ok = false;
  std::span<const std::uint8_t> body() const {
    return std::span<const std::uint8_t>(raw).subspan(kIgtlHeaderSize);
  }
};

class TestClient {
 public:
  // receive_buffer > 0: a small SO_RCVBUF, set before connecting (a client that stops reading
  // then fills up quickly)
  explicit TestClient(int port, int receive_buffer = 0) {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (receive_buffer > 0)
      ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof receive_buffer);
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_port = htons(static_cast<std::uint16_t>(port));
    sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) == 0;
  }
  ~TestClient() { ::close(fd_); }
  TestClient(const TestClient&) = delete;
  TestClient& operator=(const TestClient&) = delete;
  bool connected() const { return connected_; }

  bool send(const std::vector<std::uint8_t>& bytes) {
    return ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL) ==
           static_cast<ssize_t>(bytes.size());
  }

  // One whole message, or nullopt after timeout_ms without one (or at the end of the stream).
  std::optional<Received> read(int timeout_ms = 2000) {
    Received r;
    r.raw.resize(kIgtlHeaderSize);
    if (!readExactly(r.raw.data(), kIgtlHeaderSize, timeout_ms)) return std::nullopt;
    r.header = parseIgtlHeader(
        std::span<const std::uint8_t, kIgtlHeaderSize>(r.raw.data(), kIgtlHeaderSize));
    r.raw.resize(kIgtlHeaderSize + r.header.body_size);
    if (!readExactly(r.raw.data() + kIgtlHeaderSize, r.header.body_size, timeout_ms))
      return std::nullopt;
    r.received_ns = steadyNowNs();
    r.crc_ok = igtlCrc64(r.body()) == r.header.crc;
    return r;
  }

 private:
  bool readExactly(std::uint8_t* out, std::size_t n, int timeout_ms) {
    std::size_t have = 0;
    while (have < n) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, timeout_ms) <= 0) return false;
      const ssize_t got = ::recv(fd_, out + have, n - have, 0);
      if (got <= 0) return false;
      have += static_cast<std::size_t>(got);
    }
    return true;
  }
  int fd_ = -1;
  bool connected_ = false;
};

// The library's own unpacking of a received message (the CRC checked again by Unpack(1)).
template <typename Message>
typename Message::Pointer unpackWithLibrary(const Received& r) {
  auto header = igtl::MessageHeader::New();
  header->InitPack();
  std::memcpy(header->GetPackPointer(), r.raw.data(), kIgtlHeaderSize);
  header->Unpack();
  auto msg = Message::New();
  msg->SetMessageHeader(header);
  msg->AllocatePack();
  std::memcpy(msg->GetPackBodyPointer(), r.raw.data() + kIgtlHeaderSize, r.header.body_size);
  if (!(msg->Unpack(1) & igtl::MessageHeader::UNPACK_BODY)) return typename Message::Pointer();
  return msg;
}

}  // namespace romscope::test
