#pragma once
// One frame's OpenIGTLink messages, packed once with libOpenIGTLink and shared by every client:
// a TRANSFORM per visible carrier (<Carrier>ToTracker), the joint rotation as a TRANSFORM
// (<Distal>To<Proximal>), each clinical angle as a STRING in degrees (Slicer: a text node), a
// STATUS with an invalid frame, and a TDATA of the visible carriers (for clients that ask).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/stream/igtl_frame.h"

namespace romscope {

// The message types streamed, as bits of a client's subscription.
enum IgtlTypeBit : std::uint8_t {
  kIgtlTransform = 1,
  kIgtlString = 2,
  kIgtlStatus = 4,
  kIgtlTdata = 8,
};
inline constexpr std::uint8_t kIgtlDefaultTypes = kIgtlTransform | kIgtlString | kIgtlStatus;
const char* igtlTypeName(std::uint8_t bit);  // "TRANSFORM", "STRING", "STATUS", "TDATA"
// The type a GET_/STT_/STP_ suffix names: "TRANS" (or "TRANSFORM"), "STRING", "STATUS",
// "TDATA"; nullopt for any other.
std::optional<std::uint8_t> igtlTypeOfQuery(std::string_view suffix);
std::string igtlQuerySuffix(std::uint8_t bit);  // "TRANS", "STRING", "STATUS", "TDATA"

// One message inside IgtlPacked::bytes.
struct IgtlSegment {
  std::uint8_t type = 0;  // IgtlTypeBit
  std::string name;
  std::uint32_t offset = 0, size = 0;
};

struct IgtlPacked {
  std::vector<std::uint8_t> bytes;  // every message, back to back
  std::vector<IgtlSegment> segments;
  std::uint32_t device_frame = 0;
  std::uint64_t timestamp_ns = 0;
  std::int64_t made_ns = 0;
};

IgtlPacked packIgtlFrame(const IgtlFrame& frame);

// Replies to queries.
std::vector<std::uint8_t> packIgtlRts(std::uint8_t type, std::uint64_t unix_ns);  // RTS_<type>
std::vector<std::uint8_t> packIgtlCapability(std::uint64_t unix_ns);  // the types streamed

}  // namespace romscope
