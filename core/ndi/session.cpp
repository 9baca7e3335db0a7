#include "core/ndi/session.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>

#include "core/ndi/rom_file.h"

namespace romscope::ndi {
namespace {

using Clock = std::chrono::steady_clock;

void sleepMs(int ms) {
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

std::string hex2(unsigned v) {
  char b[8];
  std::snprintf(b, sizeof b, "%02X", v & 0xFF);
  return b;
}

std::string hex4(unsigned v) {
  char b[8];
  std::snprintf(b, sizeof b, "%04X", v & 0xFFFF);
  return b;
}

std::string describeReply(const std::string& text) {
  std::string out;
  if (const auto e = parseError(text)) {
    out = "ERROR";
    out += hex2(*e);
    out += " (";
    out += errorDescription(*e);
    out += ")";
    return out;
  }
  out = "\"";
  out.append(text, 0, std::min<std::size_t>(text.size(), 60));
  out += "\"";
  return out;
}

// Rates to try, fastest first (docs/combined-api.md §1.3/§1.4).
constexpr int kBaudRates[] = {1228739, 921600, 230400, 115200, 57600, 38400, 19200, 9600};

}  // namespace

bool parseTcpAddress(const std::string& device, std::string* host, int* port) {
  constexpr std::string_view prefix = "tcp://";
  if (device.rfind(prefix, 0) != 0) return false;
  const std::string rest = device.substr(prefix.size());
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos) {
    *host = rest;
    *port = 8765;
  } else {
    *host = rest.substr(0, colon);
    try {
      *port = std::stoi(rest.substr(colon + 1));
    } catch (const std::exception&) {
      return false;
    }
  }
  if (host->size() > 2 && host->front() == '[' && host->back() == ']')
    *host = host->substr(1, host->size() - 2);
  return !host->empty() && *port > 0 && *port < 65536;
}

Session::Session(SessionConfig config, TransportFactory factory)
    : config_(std::move(config)), factory_(std::move(factory)) {}

Session::~Session() {
  try {
    close();
  } catch (...) {
    // destructor: the link may already be gone
  }
}

std::string Session::describe() const {
  return transport_ ? transport_->describe() : config_.device;
}

bool Session::readFrame(ReplyFrame* frame, int timeout_ms, bool give_up_on_bad_crc) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  std::uint8_t buffer[4096];
  for (;;) {
    const FramerCounters before = framer_.counters();
    const bool got = framer_.next(*frame);  // reuses frame's capacity: no allocation once warm
    const std::uint64_t bad = framer_.counters().crc_errors - before.crc_errors;
    counters_.crc_errors += bad;
    counters_.resyncs += framer_.counters().resyncs - before.resyncs;
    if (got) return true;
    // the reply was there but damaged: ask again now rather than wait out the timeout
    if (bad > 0 && give_up_on_bad_crc && framer_.buffered() == 0) return false;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return false;
    const IoResult r = transport_->read(buffer, static_cast<int>(left));
    // the latency clock starts here: the read() that brings a reply's last byte has returned
    last_read_ns_ = steadyNowNs();
    if (r.status == IoResult::Status::Closed)
      throw SessionError(describe() + ": the device closed the link");
    if (r.status == IoResult::Status::Error)
      throw SessionError(describe() + ": read failed: " + r.error);
    if (r.status == IoResult::Status::Timeout) return false;
    framer_.feed(std::span<const std::uint8_t>(buffer, r.bytes));
  }
}

std::string Session::command(std::string_view mnemonic, std::string_view params, int timeout_ms) {
  const std::string bytes = formatCommand(mnemonic, params);
  for (int attempt = 0; attempt < 3; ++attempt) {
    framer_.clear();
    transport_->discardInput();
    const IoResult w =
        transport_->write(std::span<const std::uint8_t>(
                              reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
                          timeout_ms);
    if (w.status == IoResult::Status::Closed)
      throw SessionError(describe() + ": the device closed the link");
    if (!w.ok()) throw SessionError(describe() + ": write failed: " + w.error);
    ReplyFrame reply;
    if (readFrame(&reply, timeout_ms)) {
      if (reply.type == ReplyFrame::Type::Ascii) return reply.text;
      ++counters_.bad_replies;  // a binary frame where text was due: stale, ask again
    } else {
      ++counters_.timeouts;
    }
  }
  throw SessionError(describe() + ": no valid reply to " + std::string(mnemonic) +
                     " after 3 tries");
}

std::string Session::expectOkay(std::string_view mnemonic, std::string_view params) {
  const std::string reply = command(mnemonic, params, config_.reply_timeout_ms);
  if (!isOkay(reply) && !parseWarning(reply))
    throw SessionError(describe() + ": " + std::string(mnemonic) + ":" + std::string(params) +
                       " answered " + describeReply(reply));
  return reply;
}

void Session::reset() {
  // A break resets a serial Polaris (reply RESET); a pty or TCP link cannot carry one, so the
  // RESET command (newer firmware, and romscope's emulator) stands in. Either way INIT follows.
  if (transport_->canBreak() && transport_->sendBreak()) {
    ReplyFrame reply;
    const auto deadline = Clock::now() + std::chrono::seconds(8);
    while (Clock::now() < deadline) {
      if (readFrame(&reply, 500) && reply.type == ReplyFrame::Type::Ascii && isReset(reply.text)) {
        log_.push_back("reset by serial break");
        transport_->setBaudRate(9600);
        baud_ = 9600;
        return;
      }
    }
    log_.push_back("no RESET after the break; trying INIT");
    return;
  }
  try {
    const std::string r = command("RESET", "0", 3000);
    log_.push_back(isReset(r) ? "reset by RESET command" : "RESET answered " + describeReply(r));
  } catch (const SessionError&) {
    log_.push_back("no reply to RESET; trying INIT");
  }
}

void Session::negotiateBaud() {
  if (!transport_->canChangeBaud()) return;
  for (int rate : kBaudRates) {
    if (rate > config_.max_baud) continue;
    if (rate == 9600) break;
    const char code = commBaudCode(rate);
    const std::string reply =
        command("COMM", std::string(1, code) + "0000", config_.reply_timeout_ms);
    if (!isOkay(reply)) {
      log_.push_back("COMM at " + std::to_string(rate) + " refused: " + describeReply(reply));
      continue;  // ERROR06: the device cannot; try the next rate
    }
    sleepMs(100);  // the device switches ~100 ms after OKAY
    if (transport_->setBaudRate(rate)) {
      try {
        const std::string check = command("VER", "5", config_.reply_timeout_ms);
        if (!parseError(check)) {
          baud_ = rate;
          log_.push_back("serial link at " + std::to_string(rate) + " baud");
          return;
        }
      } catch (const SessionError&) {
      }
    }
    // the device moved and the host could not follow: reset to 9600 and try a slower rate
    log_.push_back("host could not use " + std::to_string(rate) + " baud; falling back");
    transport_->setBaudRate(9600);
    reset();
    expectOkay("INIT", "");
  }
  log_.push_back("serial link at 9600 baud");
}

std::uint8_t Session::loadRom(const std::vector<std::uint8_t>& rom, const std::string& name) {
  const std::string reply = command("PHRQ", "*********1****", config_.reply_timeout_ms);
  const auto handle = parsePhrq(reply);
  if (!handle)
    throw SessionError(describe() + ": PHRQ for " + name + " answered " + describeReply(reply));
  for (const std::string& chunk : pvwrChunks(*handle, rom)) expectOkay("PVWR", chunk);
  expectOkay("PINIT", hex2(*handle));
  expectOkay("PENA", hex2(*handle) + "D");
  log_.push_back("tool " + name + " on port handle " + hex2(*handle));
  return *handle;
}

void Session::loadTools() {
  // free handles left by an earlier session
  const std::string stale = command("PHSR", "01", config_.reply_timeout_ms);
  if (const auto handles = parsePhsr(stale))
    for (const auto& h : *handles) expectOkay("PHF", hex2(h.handle));
  int loaded = 0;
  for (const auto& path : config_.tool_roms) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SessionError(path.string() + ": cannot be opened");
    std::vector<std::uint8_t> rom((std::istreambuf_iterator<char>(in)), {});
    parseRom(rom, path.string());  // validates; throws InputError with the file name
    loadRom(rom, path.filename().string());
    ++loaded;
  }
  if (loaded == 0 && config_.strays) {
    // Stray-marker mode: a Polaris fires its illuminators only with a tool loaded. The beacon is
    // a tool no carrier matches (three markers 200–310 mm apart): it reports MISSING, keeps the
    // illuminators firing and carries the frame number, and every carrier marker stays a stray.
    const CarrierDefinition beacon{"beacon", {{0, 0, 0}, {310, 0, 0}, {90, 230, 0}}};
    loadRom(makeRom(beacon, "romscope-beacon"), "beacon (for stray-marker mode)");
  }
}

void Session::open() {
  close();
  log_.clear();
  if (factory_) {
    transport_ = factory_();
  } else {
    std::string host;
    int port = 0;
    try {
      transport_ = parseTcpAddress(config_.device, &host, &port) ? openTcp(host, port)
                                                                 : openSerial(config_.device);
    } catch (const std::runtime_error& e) {
      throw SessionError(e.what());
    }
  }
  baud_ = 9600;
  tracking_ = false;
  have_frame_ = false;
  consecutive_timeouts_ = 0;

  // A serial tracker is reset first (break → RESET at 9600), so a device left tracking or at a
  // high baud rate by a crashed session starts clean. A pty or TCP link cannot carry a break:
  // INIT straight away, and the RESET command only if INIT goes unanswered.
  bool initialised = false;
  if (transport_->canBreak()) {
    reset();
  } else {
    try {
      initialised = isOkay(command("INIT", "", 2000));
    } catch (const SessionError&) {
    }
    if (!initialised) reset();
  }
  if (!initialised) expectOkay("INIT", "");
  log_.push_back("initialised");
  negotiateBaud();

  version_ = parseVersion(command("VER", "4", config_.reply_timeout_ms));
  log_.push_back(
      "device: " + (version_.freeze_tag.empty() ? version_.firmware : version_.freeze_tag) +
      (version_.serial.empty() ? "" : ", S/N " + version_.serial));

  const int rate_code = config_.rate_hz >= 60 ? 2 : config_.rate_hz >= 30 ? 1 : 0;
  const std::string set =
      command("SET", "Param.Tracking.Illuminator Rate=" + std::to_string(rate_code),
              config_.reply_timeout_ms);
  if (!isOkay(set)) {
    const std::string irate = command("IRATE", std::to_string(rate_code), config_.reply_timeout_ms);
    if (!isOkay(irate))
      log_.push_back("could not set the illuminator rate: " + describeReply(irate));
  }
  loadTools();
  // 0x0002: which of each tool's markers the tracker used (FrameObserver shows the rest unseen)
  bx_options_ =
      kReplyTransforms | kReplyToolInfo | (config_.strays ? (kReplyStrays | kReplyOutOfVolume) : 0);
  bx_command_ = formatCommand("BX", hex4(bx_options_));
  tx_command_ = formatCommand("TX", hex4(bx_options_));
  frame_step_ = rate_code == 2 ? 1 : rate_code == 1 ? 2 : 3;  // the counter runs at 60 Hz
  use_tx_ = tx_trial_ = notice_pending_ = false;
  bx_failures_ = 0;
  expectOkay("TSTART", "");
  tracking_ = true;
  log_.push_back("tracking at " + std::to_string(config_.rate_hz) + " Hz");
}

bool Session::takeNotice(std::string* text) {
  if (!notice_pending_) return false;
  notice_pending_ = false;
  *text = notice_;
  return true;
}

bool Session::parseTracking(const ReplyFrame& reply, TrackerFrame* parsed) const {
  // no error text: this runs for every frame, and a bad reply is only counted
  if (use_tx_)
    return reply.type == ReplyFrame::Type::Ascii &&
           parseTx(reply.text, bx_options_, parsed, nullptr);
  return reply.type == ReplyFrame::Type::Binary &&
         parseBx(reply.body, bx_options_, parsed, nullptr);
}

void Session::trackingFailed() {
  if (tx_trial_) {  // TX fails as well: not a BX firmware problem; back to BX for another round
    use_tx_ = tx_trial_ = false;
    bx_failures_ = 0;
    return;
  }
  if (!use_tx_ && ++bx_failures_ >= kBxFailuresBeforeTx) use_tx_ = tx_trial_ = true;
}

void Session::trackingSucceeded() {
  bx_failures_ = 0;
  if (!tx_trial_) return;
  tx_trial_ = false;
  ++counters_.tx_fallbacks;
  notice_ = describe() + ": " + std::to_string(kBxFailuresBeforeTx) +
            " BX replies in a row failed while TX answers; polling with TX from now on";
  notice_pending_ = true;
  log_.push_back(notice_);
}

bool Session::poll(TrackerFrame* frame) {
  if (!tracking_) throw SessionError(describe() + ": not tracking");
  const std::string& bytes = use_tx_ ? tx_command_ : bx_command_;  // built once at TSTART
  framer_.clear();
  const IoResult w =
      transport_->write(std::span<const std::uint8_t>(
                            reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
                        config_.tracking_timeout_ms);
  if (w.status == IoResult::Status::Closed)
    throw SessionError(describe() + ": the device closed the link");
  if (!w.ok()) throw SessionError(describe() + ": write failed: " + w.error);
  const std::uint64_t crc_before = counters_.crc_errors;
  if (!readFrame(&reply_, config_.tracking_timeout_ms, true)) {
    if (counters_.crc_errors > crc_before) {  // counted as a CRC error, not a timeout
      trackingFailed();
      return false;
    }
    ++counters_.timeouts;
    if (++consecutive_timeouts_ >= 8)
      throw SessionError(describe() + ": the device stopped answering");
    return false;
  }
  consecutive_timeouts_ = 0;
  const std::int64_t received = last_read_ns_;
  TrackerFrame parsed;
  if (!parseTracking(reply_, &parsed)) {
    ++counters_.bad_replies;
    trackingFailed();
    return false;
  }
  trackingSucceeded();
  if (have_frame_ && parsed.device_frame == last_frame_) {
    ++counters_.duplicates;
    return false;
  }
  if (have_frame_ && parsed.device_frame > last_frame_ + frame_step_)
    counters_.missed_frames += (parsed.device_frame - last_frame_) / frame_step_ - 1;
  have_frame_ = true;
  last_frame_ = parsed.device_frame;
  parsed.host_time_ns = received;
  *frame = parsed;
  ++counters_.frames;
  return true;
}

void Session::close() {
  if (!transport_) return;
  try {
    if (tracking_) command("TSTOP", "", 500);
    if (baud_ != 9600) command("COMM", "00000", 500);  // the next session opens at 9600
  } catch (const SessionError&) {
    // closing a lost link: nothing more to say to it
  }
  tracking_ = false;
  transport_.reset();
}

}  // namespace romscope::ndi
