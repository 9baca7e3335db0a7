#include "core/stream/igtl_messages.h"

#include <cstdio>
#include <cstring>
#include <igtlMath.h>
#include <igtlStatusMessage.h>
#include <igtlStringMessage.h>
#include <igtlTrackingDataMessage.h>
#include <igtlTransformMessage.h>
#include <iterator>

#include "core/stream/igtl_wire.h"

namespace romscope {
namespace {

constexpr igtlUint16 kUtf8 = 106;  // IANA MIBenum; the angles are ASCII, the names may not be

void toMatrix(const Eigen::Matrix3d& r, const Eigen::Vector3d& t, igtl::Matrix4x4& m) {
  igtl::IdentityMatrix(m);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i][j] = static_cast<float>(r(i, j));
    m[i][3] = static_cast<float>(t[i]);
  }
}

void append(IgtlPacked* out, igtl::MessageBase* msg, std::uint8_t type, const std::string& name,
            igtl::TimeStamp::Pointer& ts) {
  msg->SetDeviceName(name.c_str());
  msg->SetTimeStamp(ts);
  msg->Pack();
  const auto* p = static_cast<const std::uint8_t*>(msg->GetPackPointer());
  const auto size = static_cast<std::uint32_t>(msg->GetPackSize());
  out->segments.push_back({type, name, static_cast<std::uint32_t>(out->bytes.size()), size});
  out->bytes.insert(out->bytes.end(), p, p + size);
}

void appendTransform(IgtlPacked* out, const IgtlPose& pose, igtl::TimeStamp::Pointer& ts) {
  auto msg = igtl::TransformMessage::New();
  igtl::Matrix4x4 m;
  toMatrix(pose.rotation, pose.translation_mm, m);
  msg->SetMatrix(m);
  append(out, msg.GetPointer(), kIgtlTransform, pose.name, ts);
}

void appendTrackingData(IgtlPacked* out, const IgtlFrame& frame, igtl::TimeStamp::Pointer& ts) {
  auto msg = igtl::TrackingDataMessage::New();
  for (const auto& pose : frame.carriers) {
    if (!pose.valid) continue;
    auto element = igtl::TrackingDataElement::New();
    element->SetName(pose.name.c_str());
    element->SetType(igtl::TrackingDataElement::TYPE_6D);
    igtl::Matrix4x4 m;
    toMatrix(pose.rotation, pose.translation_mm, m);
    element->SetMatrix(m);
    msg->AddTrackingDataElement(element);
  }
  append(out, msg.GetPointer(), kIgtlTdata, "Tracker", ts);
}

}  // namespace

const char* igtlTypeName(std::uint8_t bit) {
  switch (bit) {
    case kIgtlTransform:
      return "TRANSFORM";
    case kIgtlString:
      return "STRING";
    case kIgtlStatus:
      return "STATUS";
    case kIgtlTdata:
      return "TDATA";
    default:
      return "";
  }
}

std::optional<std::uint8_t> igtlTypeOfQuery(std::string_view suffix) {
  if (suffix == "TRANS" || suffix == "TRANSFORM") return kIgtlTransform;
  if (suffix == "STRING") return kIgtlString;
  if (suffix == "STATUS") return kIgtlStatus;
  if (suffix == "TDATA") return kIgtlTdata;
  return std::nullopt;
}

std::string igtlQuerySuffix(std::uint8_t bit) {
  return bit == kIgtlTransform ? "TRANS" : igtlTypeName(bit);
}

IgtlPacked packIgtlFrame(const IgtlFrame& frame) {
  IgtlPacked out;
  out.device_frame = frame.device_frame;
  out.timestamp_ns = frame.timestamp_ns;
  out.made_ns = frame.made_ns;
  out.bytes.reserve(1024);
  auto ts = igtl::TimeStamp::New();
  ts->SetTimeInNanoseconds(frame.timestamp_ns);
  for (const auto& pose : frame.carriers)
    if (pose.valid) appendTransform(&out, pose, ts);
  if (frame.joint.valid) appendTransform(&out, frame.joint, ts);
  for (const auto& angle : frame.angles) {
    auto msg = igtl::StringMessage::New();
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", angle.deg);
    msg->SetString(text);
    msg->SetEncoding(kUtf8);
    append(&out, msg.GetPointer(), kIgtlString, angle.name, ts);
  }
  if (frame.send_status) {
    auto msg = igtl::StatusMessage::New();
    // NOT_READY before the neutral, NOT_PRESENT for a hidden carrier, else a plain error
    const bool ok = frame.valid;
    msg->SetCode(ok                                    ? igtl::StatusMessage::STATUS_OK
                 : frame.status_reason == "no_neutral" ? igtl::StatusMessage::STATUS_NOT_READY
                 : frame.status_reason == "occluded"   ? igtl::StatusMessage::STATUS_NOT_PRESENT
                                                       : igtl::StatusMessage::STATUS_UNKNOWN_ERROR);
    msg->SetSubCode(0);
    msg->SetErrorName(ok ? "" : frame.status_reason.substr(0, 19).c_str());
    msg->SetStatusString(frame.status_text.c_str());
    append(&out, msg.GetPointer(), kIgtlStatus, frame.joint.name, ts);
  }
  appendTrackingData(&out, frame, ts);
  return out;
}

std::vector<std::uint8_t> packIgtlRts(std::uint8_t type, std::uint64_t unix_ns) {
  const std::uint8_t ok = 0;  // RTS status: 0 success, 1 error (trackingdata.md)
  return packIgtlMessage("RTS_" + igtlQuerySuffix(type), "", unix_ns,
                         std::span<const std::uint8_t>(&ok, 1));
}

std::vector<std::uint8_t> packIgtlCapability(std::uint64_t unix_ns) {
  // N × TYPE[12] (capability.md), packed by hand: 1.11's CapabilityMessage::Pack() leaks the C
  // struct it allocates (LeakSanitizer), once per GET_CAPABIL
  static constexpr const char* kTypes[] = {"TRANSFORM",   "STRING",     "STATUS",     "TDATA",
                                           "GET_TRANS",   "GET_STRING", "GET_STATUS", "GET_TDATA",
                                           "GET_CAPABIL", "STT_TDATA",  "STP_TDATA"};
  std::vector<std::uint8_t> body(std::size(kTypes) * 12, 0);
  for (std::size_t i = 0; i < std::size(kTypes); ++i)
    std::memcpy(body.data() + 12 * i, kTypes[i], std::strlen(kTypes[i]));
  return packIgtlMessage("CAPABILITY", "romscope", unix_ns, body);
}

}  // namespace romscope
