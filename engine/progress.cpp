#include "engine/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace grainflow {

Progress::Progress(std::string label, double total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled), terminal_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()), last_print_(start_) {}

namespace {
std::string format_seconds(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "--";
  if (s < 60) std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
  return buf;
}
}  // namespace

void Progress::update(double done, const std::string& detail) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = total_ > 0 ? std::min(1.0, done / total_) : 1.0;
  const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : NAN;
  if (terminal_) {
    if (std::chrono::duration<double>(now - last_print_).count() < 0.2 && fraction < 1.0) return;
    last_print_ = now;
    const int width = 30, filled = static_cast<int>(fraction * width);
    std::fprintf(stderr, "\r\033[K%s [%s%s] %5.1f%%  %s  ETA %s", label_.c_str(), std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), 100 * fraction, detail.c_str(), format_seconds(eta).c_str());
  } else {
    const int decile = static_cast<int>(fraction * 10);
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s %5.1f%%  %s  elapsed %s  ETA %s\n", label_.c_str(), 100 * fraction, detail.c_str(),
                 format_seconds(elapsed).c_str(), format_seconds(eta).c_str());
  }
  std::fflush(stderr);
}

void Progress::finish(const std::string& detail) {
  if (!enabled_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "%s%s done in %s  %s\n", terminal_ ? "\r\033[K" : "", label_.c_str(), format_seconds(elapsed).c_str(),
               detail.c_str());
  std::fflush(stderr);
}

}  // namespace grainflow
