#include "engine/stop_signals.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <stdexcept>

namespace grainflow {
namespace {

volatile std::sig_atomic_t stop_requested = 0;
volatile std::sig_atomic_t first_signal = 0;
// lock-free atomics: safe in a signal handler, and runs in several threads (reproduce) may write
std::atomic<int> writes_open{0};
std::atomic<int> abort_status{0};  ///< exit status of a second signal that arrived mid-write
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");
bool installed = false;

constexpr int handled[] = {SIGTERM, SIGINT, SIGUSR1};
struct sigaction previous[3];

extern "C" void on_stop_signal(int signal) {
  const bool repeated = stop_requested != 0 && signal != SIGUSR1;
  if (!repeated) {
    if (first_signal == 0) first_signal = signal;
    stop_requested = 1;
    return;
  }
  if (writes_open.load() > 0) {
    abort_status.store(128 + signal);
    return;
  }
  static const char text[] = "\ngrainflow: second stop signal: aborted at once (the run file keeps its last sample)\n";
  (void)!::write(STDERR_FILENO, text, sizeof text - 1);
  ::_exit(128 + signal);
}

}  // namespace

StopSignals::StopSignals() {
  if (installed) throw std::logic_error("StopSignals: the handlers are installed already");
  stop_requested = 0;
  first_signal = 0;
  abort_status.store(0);
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write interrupted by the signal goes on
  for (int k = 0; k < 3; ++k) sigaction(handled[k], &action, &previous[k]);
  installed = true;
}

StopSignals::~StopSignals() {
  for (int k = 0; k < 3; ++k) sigaction(handled[k], &previous[k], nullptr);
  installed = false;
}

const volatile std::sig_atomic_t* StopSignals::flag() { return &stop_requested; }
int StopSignals::received() { return first_signal; }

const char* StopSignals::name(int signal) {
  switch (signal) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGUSR1: return "SIGUSR1";
    default: return "a signal";
  }
}

WriteSection::WriteSection() { writes_open.fetch_add(1); }

WriteSection::~WriteSection() {
  if (writes_open.fetch_sub(1) == 1 && abort_status.load() != 0) {
    static const char text[] = "\ngrainflow: second stop signal: aborted after the write in progress\n";
    (void)!::write(STDERR_FILENO, text, sizeof text - 1);
    ::_exit(abort_status.load());
  }
}

}  // namespace grainflow
