#pragma once
// One connection to a tracker, start to finish (docs/combined-api.md §3.1):
// open → reset (break; where it cannot arrive, the RESET command or straight on with INIT) → INIT
// → COMM to the fastest rate both ends accept, falling back → VER → illuminator rate → tools
// (PHRQ, PVWR, PINIT, PENA) → TSTART → BX loop paced by the tracker's frame counter → TSTOP →
// COMM:00000 on close. Every reply is CRC-checked; bad ones are counted and skipped.
//
// Tracking allocates nothing per frame: the BX (and TX) command bytes are built once at TSTART,
// the reply is framed into a reused ReplyFrame, and error text is made only on the error path
// (tests/core/acquisition/alloc counts it). A reply's host time is taken right after the read()
// that delivered its last byte (TrackerFrame::host_time_ns).
//
// TX fallback: a firmware that mishandles BX (kBxFailuresBeforeTx replies in a row with a bad
// CRC, an unparsable body or an ERROR) is asked once with TX; if that reply parses, the session
// polls with TX from then on (same reply options, same frame fields; TX rounds positions to
// 0.01 mm and quaternions to 1e-4), counts it (SessionCounters::tx_fallbacks) and says so
// (takeNotice(), log()). If TX fails too, BX is tried for another round.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error/error.h"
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
  int rate_hz = 60;               // 20, 30 or 60
  int max_baud = 1228739;         // serial: the fastest rate to try
  int reply_timeout_ms = 1500;    // one command's reply
  int tracking_timeout_ms = 250;  // one BX reply while tracking
};

class SessionError : public Error {
 public:
  explicit SessionError(const std::string& what) : Error(ErrorKind::Device, what) {}
};

struct SessionCounters {
  std::uint64_t frames = 0;      // new tracker frames delivered
  std::uint64_t duplicates = 0;  // replies that repeated the previous frame number (skipped)
  std::uint64_t crc_errors = 0;
  std::uint64_t timeouts = 0;
  std::uint64_t resyncs = 0;
  std::uint64_t bad_replies = 0;  // CRC-valid but unparsable or ERRORxx while tracking
  // tracker frames this link skipped: frame-counter steps beyond one between delivered frames
  std::uint64_t missed_frames = 0;
  std::uint64_t tx_fallbacks = 0;  // 1 once the session polls with TX instead of BX
};

// BX replies failing in a row before TX is tried (2 % random corruption does this once in 1e13)
inline constexpr int kBxFailuresBeforeTx = 8;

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
  bool pollingWithTx() const { return use_tx_; }
  // frame-counter steps between consecutive frames (the counter runs at 60 Hz: 1, 2 or 3)
  std::uint32_t frameStep() const { return frame_step_; }
  // A change the user should hear of while tracking (the TX fallback): true once with its text.
  bool takeNotice(std::string* text);

 private:
  std::string command(std::string_view mnemonic, std::string_view params, int timeout_ms);
  std::string expectOkay(std::string_view mnemonic, std::string_view params);
  bool readFrame(ReplyFrame* frame, int timeout_ms, bool give_up_on_bad_crc = false);
  bool parseTracking(const ReplyFrame& reply, TrackerFrame* parsed) const;
  void trackingFailed();  // a BX reply failed (CRC, layout, ERROR): count towards the fallback
  void trackingSucceeded();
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
  std::string bx_command_, tx_command_;  // built at TSTART: the tracking loop sends these bytes
  ReplyFrame reply_;                     // reused for every tracking reply
  std::int64_t last_read_ns_ = 0;        // steady clock right after the last read() returned
  bool use_tx_ = false;                  // polling with TX (the fallback)
  bool tx_trial_ = false;                // the next TX reply decides whether TX stays
  int bx_failures_ = 0;                  // BX replies failed in a row
  std::uint32_t frame_step_ = 1;         // frame-counter steps per frame (60 Hz counter)
  std::string notice_;
  bool notice_pending_ = false;
  int baud_ = 9600;
  bool tracking_ = false;
  bool have_frame_ = false;
  std::uint32_t last_frame_ = 0;
  int consecutive_timeouts_ = 0;
};

// "tcp://host:port" → host, port; false when it is not a TCP address.
bool parseTcpAddress(const std::string& device, std::string* host, int* port);

}  // namespace romscope::ndi
