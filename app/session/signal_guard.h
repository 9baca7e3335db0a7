#pragma once
// SignalGuard: SIGINT and SIGTERM ask a live session to stop. The guard installs a handler for
// both that only sets a flag (the one thing a handler may safely do), and its destructor puts the
// handlers that were there before back, also when the scope is left by an exception. A guard made
// inside another one saves the outer guard's handler and restores it; the flag is process-wide (a
// handler can reach no object), so the inner guard's stop request is seen by the outer one too.
#include <csignal>

namespace romscope::app {

class SignalGuard {
 public:
  SignalGuard();   // installs the handlers; a stop requested before is forgotten
  ~SignalGuard();  // restores the previous handlers
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

  bool stopRequested() const;
  int signalReceived() const;  // SIGINT or SIGTERM once one came, else 0

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace romscope::app
