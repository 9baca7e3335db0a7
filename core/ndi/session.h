#pragma once
// One connection to a tracker, start to finish (ndi-combined-api.md §3.1):
// open → reset (break; where it cannot arrive, the RESET command or straight on with INIT) → INIT
// → COMM to the fastest rate both ends accept, falling back → VER → illuminator rate → tools
// (PHRQ, PVWR, PINIT, PENA) → TSTART → BX loop paced by the tracker's frame counter → TSTOP →
// COMM:00000 on close. Every reply is CRC-checked; bad ones are counted and skipped.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/ndi/codec.h"
#include "core/ndi/transport.h"
#include "core/tracking/carrier.h"
#include "core/tracking/tracker_frame.h"

namespace romscope::ndi {

struct SessionConfig {
  std::string device;                            // "/dev/ttyUSB0" or "tcp://host:port"
  std::vector<std::filesystem::path> tool_roms;  // user .rom files, tracked as transforms
  // Stray-marker mode (the paper's): strays are reported (BX option 0x1000). A Polaris fires its
  // illuminators only with a tool loaded, so without user tools a beacon tool is loaded.
  bool strays = true;
  int rate_hz = 60;                         // 20, 30 or 60
  int max_baud = 1228739;                   // serial: the fastest rate to try
  int reply_timeout_ms = 1500;              // one command's reply
  int tracking_timeout_ms = 250;            // one BX reply while tracking
};

class SessionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SessionCounters {
  std::uint64_t frames = 0;      // new tracker frames delivered
  std::uint64_t duplicates = 0;  // replies that repeated the previous frame number (skipped)
  std::uint64_t crc_errors = 0;
  std::uint64_t timeouts = 0;
  std::uint64_t resyncs = 0;
  std::uint64_t bad_replies = 0;  // CRC-valid but unparsable or ERRORxx while tracking
};

class Session {
 public:
  using TransportFactory = std::function<std::unique_ptr<Transport>()>;
  // factory empty: opens config.device (serial path or tcp://host:port).
  explicit Session(SessionConfig config, TransportFactory factory = {});
  ~Session();

  // The whole start-up; throws SessionError saying which step failed and why.
  void open();
  // One tracking step: returns true with a new frame (never the same frame number twice);
  // false when nothing new arrived within the tracking timeout. Throws SessionError when the
  // link is lost (EOF, write failure, repeated timeouts).
  bool poll(TrackerFrame* frame);
  // TSTOP and COMM:00000 (best effort), then closes the transport.
  void close();

  const VersionInfo& version() const { return version_; }
  const SessionCounters& counters() const { return counters_; }
  int baudRate() const { return baud_; }
  std::string describe() const;
  const std::vector<std::string>& log() const { return log_; }  // start-up steps, for the user

 private:
  std::string command(std::string_view mnemonic, std::string_view params, int timeout_ms);
  std::string expectOkay(std::string_view mnemonic, std::string_view params);
  bool readFrame(ReplyFrame* frame, int timeout_ms, bool give_up_on_bad_crc = false);
  void reset();
  void negotiateBaud();
  void loadTools();
  std::uint8_t loadRom(const std::vector<std::uint8_t>& rom, const std::string& name);

  SessionConfig config_;
  TransportFactory factory_;
  std::unique_ptr<Transport> transport_;
  ReplyFramer framer_;
  VersionInfo version_;
  SessionCounters counters_;
  std::vector<std::string> log_;
  std::uint16_t bx_options_ = kReplyTransforms;
  int baud_ = 9600;
  bool tracking_ = false;
  bool have_frame_ = false;
  std::uint32_t last_frame_ = 0;
  int consecutive_timeouts_ = 0;
};

// "tcp://host:port" → host, port; false when it is not a TCP address.
bool parseTcpAddress(const std::string& device, std::string* host, int* port);

}  // namespace romscope::ndi
