#pragma once
// Checkpoints for exact resume. A checkpoint is taken at a sample boundary (no observer holds a
// partial interval then) right after the simulation's rebuild(), so that the running simulation and
// one constructed from the saved state execute bit-identical event sequences. It lives beside the
// run file as RUN.h5.checkpoint and is replaced atomically: written to RUN.h5.checkpoint.tmp,
// fsync'ed, renamed over the old one (and the directory fsync'ed), so a kill at any moment leaves
// either the previous or the new checkpoint, never a partial one.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/simulation.h"

namespace grainflow {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Everything a resumed run needs beyond its configuration's constants.
struct CheckpointState {
  std::string run_id;          ///< matches the run file's /parameters run_id (guards against a stale checkpoint)
  std::string config_ini;      ///< the resolved configuration (RunConfig::to_ini)
  int dimension = 3;
  double time = 0.0;           ///< simulation time t at the checkpoint
  SimulationCounters counters;
  std::vector<double> position;        ///< N × D, every particle advanced to `time`
  std::vector<double> velocity;        ///< N × D
  std::vector<double> last_collision;  ///< N (TC model clocks; −∞ before a particle's first collision)
  std::vector<std::uint32_t> counter;  ///< N (ParticleStore::counter)
  /// N: the label (run-file row) of the particle in each slot; the particle arrays above are in slot
  /// order, which relabel_spatially changes during a run.
  std::vector<std::uint32_t> label;
  std::string wall_rng;                ///< Rng::state() of the thermal walls (empty: no walls)
  double shear_start_time = 0.0;       ///< LeesEdwardsBoundary construction arguments (time, offset)
  double shear_start_offset = 0.0;
  double shear_offset = 0.0;           ///< δ(time), for information
  // the sampling loop
  std::uint64_t sample_index = 0, snapshot_index = 0, checkpoint_index = 0, rebuild_index = 0, relabel_index = 0;
  std::uint64_t last_sample_elastic_by_tc = 0, last_sample_collisions = 0;
  std::uint64_t samples_written = 0, frames_written = 0;  ///< run-file rows at the checkpoint

  std::size_t particles() const { return counter.size(); }
};

/// RUN.h5 → RUN.h5.checkpoint.
std::string checkpoint_path(const std::string& run_file);

/// Writes `state` to `path` atomically (temporary file, fsync, rename, directory fsync).
void write_checkpoint(const std::string& path, const CheckpointState& state);

/// Reads and validates a checkpoint; every problem (missing, foreign, truncated, inconsistent
/// shapes, non-finite positions) is a CheckpointError naming the file and what is wrong.
CheckpointState read_checkpoint(const std::string& path);

}  // namespace grainflow
