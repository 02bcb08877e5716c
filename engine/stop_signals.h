#pragma once
// Graceful stops for long runs. SIGTERM (a batch system's time limit, scancel), SIGINT (Ctrl-C)
// and SIGUSR1 (SLURM's --signal) set a flag that the event loop reads between two events
// (Simulation::set_interrupt_flag): the run driver then writes a checkpoint and a consistent run
// file with status "interrupted", and `grainflow run --resume` continues bit-identically. A second
// SIGINT or SIGTERM ends the process at once (exit 130 or 143), except while a file is being
// written (WriteSection): then as soon as that write has finished, so the files stay readable.
#include <csignal>

namespace grainflow {

/// Installs the handlers for its lifetime (one at a time) and restores the previous ones after.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// Non-zero once a stop signal has arrived.
  static const volatile std::sig_atomic_t* flag();
  /// The first stop signal received (0: none).
  static int received();
  /// "SIGTERM", "SIGINT", "SIGUSR1" or "signal N".
  static const char* name(int signal);
};

/// While one lives, a second stop signal waits for the write to end instead of ending the process.
class WriteSection {
 public:
  WriteSection();
  ~WriteSection();
  WriteSection(const WriteSection&) = delete;
  WriteSection& operator=(const WriteSection&) = delete;
};

}  // namespace grainflow
