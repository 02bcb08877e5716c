#pragma once
// Progress display on stderr: a bar with rate and ETA on a terminal, one plain line per 10% otherwise.
#include <chrono>
#include <string>

namespace grainflow {

class Progress {
 public:
  /// `total` in the unit the caller counts (collisions per particle here).
  Progress(std::string label, double total, bool enabled);
  void update(double done, const std::string& detail);
  void finish(const std::string& detail);

 private:
  std::string label_;
  double total_;
  bool enabled_, terminal_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace grainflow
