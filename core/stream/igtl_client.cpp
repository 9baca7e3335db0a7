#include "core/stream/igtl_client.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

namespace romscope {
namespace {

constexpr std::size_t kMaxReplies = 64;  // a client asking faster than it reads loses answers

std::uint64_t unixNowNs() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

}  // namespace

IgtlConnection::IgtlConnection(int fd, int id, std::string peer, std::size_t queue_frames)
    : fd_(fd), id_(id), peer_(std::move(peer)), capacity_(queue_frames == 0 ? 1 : queue_frames) {}

IgtlConnection::~IgtlConnection() {
  ::close(fd_);
}

void IgtlConnection::push(IgtlFramePtr frame) {
  const std::lock_guard lock(mutex_);
  if (frames_.size() >= capacity_) {  // the newest matter for a live view: drop the oldest
    frames_.pop_front();
    dropped_.fetch_add(1, std::memory_order_relaxed);
  }
  frames_.push_back(std::move(frame));
}

void IgtlConnection::reply(std::vector<std::uint8_t> bytes) {
  if (replies_.size() >= kMaxReplies) return;
  replies_.push_back(std::move(bytes));
  replies_queued_.store(replies_.size(), std::memory_order_relaxed);
  requests_.fetch_add(1, std::memory_order_relaxed);
}

bool IgtlConnection::startNext() {
  iov_first_ = iov_count_ = 0;
  writing_messages_ = 0;
  writing_frame_.reset();
  if (!replies_.empty()) {  // answers first: they are few and a client waits for them
    writing_reply_ = std::move(replies_.front());
    replies_.pop_front();
    replies_queued_.store(replies_.size(), std::memory_order_relaxed);
    iov_[0] = {writing_reply_.data(), writing_reply_.size()};
    iov_count_ = 1;
    writing_messages_ = 1;
    writing_is_frame_ = false;
    return true;
  }
  {
    const std::lock_guard lock(mutex_);
    if (frames_.empty()) return false;
    writing_frame_ = std::move(frames_.front());
    frames_.pop_front();
  }
  writing_is_frame_ = true;
  const std::uint8_t types = types_.load(std::memory_order_relaxed);
  auto* bytes = const_cast<std::uint8_t*>(writing_frame_->bytes.data());
  for (const auto& seg : writing_frame_->segments) {
    if ((seg.type & types) == 0) continue;
    iovec& last = iov_[static_cast<std::size_t>(iov_count_ > 0 ? iov_count_ - 1 : 0)];
    if (iov_count_ > 0 &&
        static_cast<std::uint8_t*>(last.iov_base) + last.iov_len == bytes + seg.offset) {
      last.iov_len += seg.size;  // contiguous: one piece
    } else if (iov_count_ < kMaxIov) {
      iov_[static_cast<std::size_t>(iov_count_++)] = {bytes + seg.offset, seg.size};
    } else {
      break;
    }
    ++writing_messages_;
  }
  return true;
}

bool IgtlConnection::flush() {
  blocked_ = false;
  for (;;) {
    if (iov_first_ == iov_count_) {
      if (iov_count_ > 0) {  // the one in progress is out
        if (writing_is_frame_) frames_sent_.fetch_add(1, std::memory_order_relaxed);
        messages_sent_.fetch_add(writing_messages_, std::memory_order_relaxed);
      }
      if (!startNext()) return true;
      if (iov_count_ == 0) continue;  // a frame with nothing this client takes
    }
    msghdr msg{};
    msg.msg_iov = &iov_[static_cast<std::size_t>(iov_first_)];
    msg.msg_iovlen = static_cast<std::size_t>(iov_count_ - iov_first_);
    const ssize_t n = ::sendmsg(fd_, &msg, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) {
        blocked_ = true;  // full: the rest when the socket drains
        return true;
      }
      return false;
    }
    bytes_sent_.fetch_add(static_cast<std::uint64_t>(n), std::memory_order_relaxed);
    auto left = static_cast<std::size_t>(n);
    while (iov_first_ < iov_count_ && left >= iov_[static_cast<std::size_t>(iov_first_)].iov_len)
      left -= iov_[static_cast<std::size_t>(iov_first_++)].iov_len;
    if (iov_first_ < iov_count_) {
      iovec& part = iov_[static_cast<std::size_t>(iov_first_)];
      part.iov_base = static_cast<char*>(part.iov_base) + left;
      part.iov_len -= left;
    }
  }
}

bool IgtlConnection::readAvailable(const std::function<IgtlFramePtr()>& latest) {
  std::uint8_t buffer[4096];
  for (;;) {
    const ssize_t n = ::recv(fd_, buffer, sizeof buffer, MSG_DONTWAIT);
    if (n == 0) return false;
    if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR;
    std::size_t pos = 0;
    const auto size = static_cast<std::size_t>(n);
    while (pos < size) {
      if (body_left_ > 0) {  // bodies are never needed: skip by the raw BODY_SIZE
        const std::uint64_t skip = std::min<std::uint64_t>(body_left_, size - pos);
        body_left_ -= skip;
        pos += static_cast<std::size_t>(skip);
        if (body_left_ == 0) handle(pending_, latest);
        continue;
      }
      const std::size_t take = std::min(kIgtlHeaderSize - header_have_, size - pos);
      std::copy(buffer + pos, buffer + pos + take, header_bytes_.begin() + header_have_);
      header_have_ += take;
      pos += take;
      if (header_have_ < kIgtlHeaderSize) break;
      header_have_ = 0;
      pending_ = parseIgtlHeader(header_bytes_);
      body_left_ = pending_.body_size;
      if (body_left_ == 0) handle(pending_, latest);
    }
  }
}

void IgtlConnection::handle(const IgtlHeader& h, const std::function<IgtlFramePtr()>& latest) {
  const std::string_view type = h.type;
  const std::string_view verb = type.substr(0, 4);
  // 0: not a type this server sends
  const std::uint8_t bit =
      type.size() > 4 ? igtlTypeOfQuery(type.substr(4)).value_or(std::uint8_t{0}) : std::uint8_t{0};
  const std::uint64_t now = unixNowNs();
  if (verb == "GET_" && type.substr(4) == "CAPABIL") {
    reply(packIgtlCapability(now));
  } else if (verb == "GET_" && bit != 0) {
    // the latest of that type and name (every device of the type when the name is empty), or
    // an empty body of the type when there is none (query.md)
    std::vector<std::uint8_t> out;
    if (const IgtlFramePtr frame = latest())
      for (const auto& seg : frame->segments)
        if (seg.type == bit && (h.name.empty() || seg.name == h.name))
          out.insert(out.end(), frame->bytes.begin() + seg.offset,
                     frame->bytes.begin() + seg.offset + seg.size);
    reply(out.empty() ? packIgtlMessage(igtlTypeName(bit), h.name, now) : std::move(out));
  } else if ((verb == "STT_" || verb == "STP_") && bit != 0) {
    if (verb == "STT_")
      types_.fetch_or(bit, std::memory_order_relaxed);
    else
      types_.fetch_and(static_cast<std::uint8_t>(~bit), std::memory_order_relaxed);
    reply(packIgtlRts(bit, now));
  } else {
    skipped_.fetch_add(1, std::memory_order_relaxed);
  }
}

IgtlClientStats IgtlConnection::stats() const {
  IgtlClientStats s;
  s.id = id_;
  s.peer = peer_;
  s.frames_sent = frames_sent_.load(std::memory_order_relaxed);
  s.messages_sent = messages_sent_.load(std::memory_order_relaxed);
  s.bytes_sent = bytes_sent_.load(std::memory_order_relaxed);
  s.dropped = dropped_.load(std::memory_order_relaxed);
  s.requests = requests_.load(std::memory_order_relaxed);
  s.skipped = skipped_.load(std::memory_order_relaxed);
  s.types = types_.load(std::memory_order_relaxed);
  const std::lock_guard lock(mutex_);
  s.queued = frames_.size() + replies_queued_.load(std::memory_order_relaxed);
  return s;
}

}  // namespace romscope
