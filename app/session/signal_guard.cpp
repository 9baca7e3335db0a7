#include "app/session/signal_guard.h"

namespace romscope::app {
namespace {

// Written by the handler only; sig_atomic_t is the type a handler may write.
volatile std::sig_atomic_t g_signal = 0;

extern "C" void onLiveSessionSignal(int signal_number) {
  g_signal = signal_number;
}

}  // namespace

SignalGuard::SignalGuard() {
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = onLiveSessionSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking read in the loop returns EINTR and looks again
  sigaction(SIGINT, &action, &old_int_);
  sigaction(SIGTERM, &action, &old_term_);
}

SignalGuard::~SignalGuard() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

bool SignalGuard::stopRequested() const {
  return g_signal != 0;
}

int SignalGuard::signalReceived() const {
  return g_signal;
}

}  // namespace romscope::app
