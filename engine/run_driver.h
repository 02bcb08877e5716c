#pragma once
// `grainflow run`: builds the system a configuration describes, runs it with its observers, writes
// the run file, and reports progress. This is the only place that maps configuration keys onto
// engine objects.
#include <string>

#include "engine/config.h"

namespace grainflow {

struct RunOptions {
  std::string output;     ///< run-file path (overrides output.file when non-empty)
  bool progress = true;   ///< progress display on stderr
};

struct RunSummary {
  std::string output;
  double collisions_per_particle = 0.0;  ///< τ reached
  double time = 0.0;                     ///< simulation time reached
  double wall_seconds = 0.0;             ///< event loop only (preparation excluded)
  double preparation_seconds = 0.0;
  double collisions_per_second = 0.0;
  double final_temperature = 0.0;
  bool collapsed = false;                ///< stopped by the inelastic-collapse guard
  std::string message;                   ///< why it stopped
};

/// Runs the configured simulation. Throws ConfigError for configurations that cannot be built
/// (before any file is created); returns a summary with `collapsed` set if the collapse guard fired.
RunSummary execute_run(const RunConfig& config, const RunOptions& options);

}  // namespace grainflow
