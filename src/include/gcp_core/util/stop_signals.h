// SIGINT and SIGTERM as a request to stop, for the processes that train (gcp_train, agent_node): each installs its
// handler here, which records the signal for RunOptions::stop.
#pragma once
#include <signal.h>

namespace gcp::core {

/// `handler` for SIGINT and SIGTERM (Ctrl-C, kill, a sweep or Slurm stopping the run, roslaunch's shutdown).
inline void onStopSignals(void (*handler)(int)) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace gcp::core
