#pragma once
// One connected OpenIGTLink client, inside IgtlServer. The frame loop pushes packed frames into
// its bounded queue (the oldest dropped and counted when full); the server's one I/O thread
// writes them on the non-blocking socket (a client that does not read leaves its socket full:
// the rest of a frame waits for POLLOUT, the queue fills, frames drop, nothing else waits), and
// parses what the client sends: GET_/STT_/STP_ are answered, any other message (3D Slicer's
// opening header-v2 STATUS included) is skipped by its raw BODY_SIZE.
#include <array>
#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <sys/uio.h>
#include <vector>

#include "core/stream/igtl_messages.h"
#include "core/stream/igtl_server.h"
#include "core/stream/igtl_wire.h"

namespace romscope {

using IgtlFramePtr = std::shared_ptr<const IgtlPacked>;

class IgtlConnection {
 public:
  // fd: a connected non-blocking socket, owned (closed) from now on.
  IgtlConnection(int fd, int id, std::string peer, std::size_t queue_frames);
  ~IgtlConnection();
  IgtlConnection(const IgtlConnection&) = delete;
  IgtlConnection& operator=(const IgtlConnection&) = delete;

  int fd() const { return fd_; }
  // The frame loop: O(1) under a lock the I/O thread holds only to pop.
  void push(IgtlFramePtr frame);

  // The I/O thread. Each returns false when the connection is finished (closed, an error).
  bool readAvailable(const std::function<IgtlFramePtr()>& latest);
  bool flush();  // writes what is queued until done or the socket is full
  // The socket was full at the last flush: wait for POLLOUT before writing again.
  bool blocked() const { return blocked_; }
  IgtlClientStats stats() const;

 private:
  bool startNext();  // moves the next reply or frame into the write in progress
  void handle(const IgtlHeader& header, const std::function<IgtlFramePtr()>& latest);
  void reply(std::vector<std::uint8_t> bytes);

  static constexpr int kMaxIov = 32;
  const int fd_;
  const int id_;
  const std::string peer_;
  const std::size_t capacity_;

  mutable std::mutex mutex_;
  std::deque<IgtlFramePtr> frames_;  // guarded by mutex_

  // the I/O thread's own: replies waiting (sent before frames), the write in progress
  std::deque<std::vector<std::uint8_t>> replies_;
  std::atomic<std::size_t> replies_queued_{0};
  IgtlFramePtr writing_frame_;
  std::vector<std::uint8_t> writing_reply_;
  std::array<iovec, kMaxIov> iov_{};
  int iov_first_ = 0, iov_count_ = 0;
  std::uint64_t writing_messages_ = 0;
  bool writing_is_frame_ = false;
  bool blocked_ = false;

  std::atomic<std::uint8_t> types_{kIgtlDefaultTypes};
  std::atomic<std::uint64_t> frames_sent_{0}, messages_sent_{0}, bytes_sent_{0}, dropped_{0};
  std::atomic<std::uint64_t> requests_{0}, skipped_{0};

  // the I/O thread's parser state
  std::array<std::uint8_t, kIgtlHeaderSize> header_bytes_{};
  std::size_t header_have_ = 0;
  std::uint64_t body_left_ = 0;
  IgtlHeader pending_;
};

}  // namespace romscope
