// stop_signals.h: how a vbrl service takes SIGINT and SIGTERM. They are blocked in the calling
// thread before DDS (or an HTTP server) starts its threads, which inherit the mask, and one
// thread waits for them (sigtimedwait / sigwait): no handler runs, so nothing
// async-signal-unsafe can happen. Used by qserver and vbrl_dashboard.
#pragma once

#include <csignal>

namespace vbrl {

// Blocks SIGINT and SIGTERM in this thread (and the threads it starts); returns that set.
inline sigset_t block_stop_signals() {
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);
  return stop;
}

}  // namespace vbrl
