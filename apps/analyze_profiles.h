#pragma once
// Strip profiles of conduction runs (physics.md §5) for `grainflow analyze profiles`: reads the
// strip series of /observables/strips (run_file_schema.h, run_file::strips) and hands them to
// analysis::analyse_conduction (block-averaged n, T, q, P_xx, balances, Knudsen layers, GD99
// Navier–Stokes heat flux, flux-law fits), plus the wall heat fluxes. Run files without strip
// profiles are reported as such (has_strips = false).
#include <string>
#include <vector>

#include "analysis/conduction_profiles.h"
#include "apps/analyze_output.h"
#include "engine/run_file_reader.h"

namespace grainflow::cli {

struct ProfileAnalysis {
  bool has_strips = false;
  Table profiles{"profiles"};  ///< one row per (coarse) strip
  Table planes{"planes"};      ///< one row per strip edge: P_xx and q
  Summary summary;
  std::vector<std::string> notes;
};

/// Requires a conduction run (std::invalid_argument otherwise). `options` go to analyse_conduction;
/// `block_count` is used for the wall heat fluxes.
ProfileAnalysis analyze_profiles(const RunFileReader& run, const analysis::ConductionOptions& options,
                                 std::size_t block_count);

}  // namespace grainflow::cli
