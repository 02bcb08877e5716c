#pragma once
// Strip profiles of conduction runs (physics.md §5): time averages of every element under
// /observables/strips with block-average errors, the Knudsen-layer bulk mask, and the wall heat
// fluxes. Run files that have no strip profiles are reported as such (has_strips = false).
#include <string>
#include <vector>

#include "apps/analyze_output.h"
#include "engine/run_file_reader.h"

namespace grainflow::cli {

/// Group of strip-profile elements in a run file (not yet part of run_file_schema.h).
inline constexpr const char* strips_group = "/observables/strips";

struct ProfileAnalysis {
  bool has_strips = false;
  Table profiles{"profiles"};  ///< one row per strip (empty without strips)
  Summary summary;
  std::vector<std::string> notes;
};

/// Requires a conduction run (std::invalid_argument otherwise). Each strip element is an H5MD
/// element G with G/value of shape frames × S (or frames × S × C); samples from the MSER-5 end of
/// the transient of the strip-averaged first element on are averaged in `block_count` blocks.
ProfileAnalysis analyze_profiles(const RunFileReader& run, std::size_t block_count);

}  // namespace grainflow::cli
