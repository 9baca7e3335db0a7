#pragma once
// An NDI Polaris Spectra emulator speaking the Combined API (docs/combined-api.md),
// driven by a simulated subject performing a ROM exam (exam_model.h). The protocol core is pure
// (bytes in, bytes out, explicit time) so it runs in-process in tests; EmulatorServer serves it
// over a pseudo-terminal or TCP from its own thread for `romscope sim` and for driver tests.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "core/sim/exam_model.h"
#include "core/tracking/tracker_frame.h"

namespace romscope::sim {

// The emulator's stand-in for the Spectra pyramid (tracker frame, mm; the tracker looks down −z):
// 950 ≤ −z ≤ 2400 and |x| ≤ 0.32·|z|, |y| ≤ 0.28·|z|. Markers outside are flagged out of volume.
bool inMeasurementVolume(const Eigen::Vector3d& p_mm);

struct FaultConfig {
  double corrupt_reply_probability = 0;  // flip a byte in a reply (its CRC then fails)
  double line_noise_probability = 0;     // insert random garbage bytes before a reply
  double stall_probability = 0;          // hold a reply back for stall_ms
  int stall_ms = 0;
  double disconnect_after_s = 0;  // > 0: drop the link this long after tracking starts
  // pty only (a pty path cannot be reopened by the device): the "pulled cable" stays silent this
  // long, reading and discarding what the host sends, then the link is back. TCP closes the
  // connection instead and accepts the next client.
  double link_down_s = 3.0;
  // a firmware that mishandles BX: every BX reply goes out with a wrong body CRC (TX is fine),
  // for the driver's TX fallback
  bool broken_bx = false;
};

struct EmulatorConfig {
  ExamConfig exam;          // the subject; its carriers are in exam.proximal/distal
  bool repeat_exam = true;  // start the exam over when it ends
  std::string firmware = "Polaris Spectra Rev 007.000";
  std::string serial_number = "P6-01234";
  double systematic_distortion_mm =
      0;                         // smooth spatial distortion amplitude (on top of exam noise)
  double phantom_rate_hz = 0.5;  // extra phantom reflections per second
  FaultConfig faults;
  std::uint32_t seed = 1;
  std::string truth_csv;  // non-empty: write ground truth per reported frame
  // pty only: bytes to the host leave at the emulated baud rate (10 bits a byte, baudRate()), as
  // on a real serial line, so a host cannot poll faster than the line allows. TCP is not paced.
  bool pace_serial_output = true;
  // Emulated seconds per real second (the server's clock): 10 runs a 10-minute session in one
  // minute at 600 frames/s, for accelerated soak tests. Pair it with SessionConfig::rate_hz.
  double time_scale = 1.0;
  // The server's clock (EmulatorServer): emulated seconds from any origin, read by its thread.
  // Empty: the steady clock × time_scale. A test passes a clock it moves by hand, so the fault
  // timers (disconnect_after_s, link_down_s, stalls) fire when the test says, not after a sleep.
  // Serial pacing stays on the steady clock: it is the line's speed, not the device's time.
  std::function<double()> clock;
};

struct EmulatorCounters {
  std::uint64_t commands = 0, bad_crc = 0, unknown = 0, frames_reported = 0;
  std::uint64_t corrupted = 0, noise_bursts = 0, stalls = 0, disconnects = 0;
};

class PolarisEmulator {
 public:
  explicit PolarisEmulator(EmulatorConfig config);
  ~PolarisEmulator();
  // Host bytes received at time now_s (seconds, any monotonic origin); replies are appended to out.
  void receive(std::span<const std::uint8_t> bytes, double now_s, std::vector<std::uint8_t>* out);
  // A serial break (or the equivalent a pty cannot carry): reset, reply RESET.
  void receiveBreak(double now_s, std::vector<std::uint8_t>* out);
  // Time passes without host bytes: the frame counter runs on, and replies held back by a stall
  // fault (faults.stall_*) whose time has come are appended to out. Stalled replies are not lost
  // and keep their order: later replies wait behind them.
  void advance(double now_s, std::vector<std::uint8_t>* out);
  // When the next held-back reply is due (+infinity when none is held).
  double nextReleaseTime() const;
  // The server acted on wantsDisconnect(): counts the disconnect, drops a half-received command
  // and held replies, and re-arms the fault for disconnect_after_s after now_s + down_s. The
  // device itself does not notice a pulled cable: its mode, tools and baud rate stay.
  void linkDropped(double now_s, double down_s = 0);
  // A client went away or a new one arrived (TCP): drop a half-received command and held replies;
  // the disconnect fault counts disconnect_after_s from now_s again (a new link, a new countdown).
  void linkReset(double now_s);
  // Baud rate the host must use after the last COMM (9600 after reset).
  int baudRate() const;
  bool tracking() const;
  // true once faults.disconnect_after_s has elapsed in tracking: the server drops the link.
  bool wantsDisconnect(double now_s) const;
  const EmulatorCounters& counters() const;
  // The frame (tools, strays, frame number) and ground truth most recently reported.
  const TrackerFrame& lastFrame() const;
  Eigen::Vector3d lastTruthClinicalDeg() const;
  // The exam sample behind the last reported frame (noise-free carrier poses, labeled markers
  // before the emulator's distortion).
  const SimFrame& lastSimFrame() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Serves a PolarisEmulator on a pty or a TCP listener from one thread; stop() (or the
// destructor) sets an atomic flag and joins.
class EmulatorServer {
 public:
  static std::unique_ptr<EmulatorServer> startPty(EmulatorConfig config);
  // host "127.0.0.1", port 0 picks a free one; address() gives the bound HOST:PORT. After a
  // disconnect fault (or a client closing), it accepts the next client.
  static std::unique_ptr<EmulatorServer> startTcp(EmulatorConfig config, const std::string& host,
                                                  int port);
  ~EmulatorServer();
  void stop();
  const std::string& address() const;  // pty: the slave path; tcp: "HOST:PORT"
  EmulatorCounters counters() const;   // a snapshot (thread-safe)

 private:
  EmulatorServer();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace romscope::sim
