#pragma once
// Runs a plan: every RunSpec once (specs with the same resolved configuration share one run),
// cached as <cache>/<id>.h5 and skipped when a complete run file is already there, so an
// interrupted reproduction resumes where it stopped. Runs execute on `jobs` threads, each run on
// one thread; a progress line tracks the whole plan.
#include <map>
#include <string>
#include <vector>

#include "reproduce/recipe.h"

namespace grainflow::reproduce {

struct PlanResult {
  std::map<std::string, std::string> files;  ///< id → run file
  std::size_t executed = 0, cached = 0;
  double wall_seconds = 0.0;
};

/// Unique specs of a plan (first occurrence wins), in plan order.
std::vector<RunSpec> unique_runs(const std::vector<RunSpec>& plan);

/// True if `path` is a run file whose status is "complete".
bool run_is_complete(const std::string& path);

PlanResult execute_plan(const std::vector<RunSpec>& plan, const std::string& cache_dir, int jobs, bool progress);

/// The plan as JSON lines, one run per line: {"id", "figure", "label", "settings": [...]}.
std::string plan_json(const std::vector<RunSpec>& plan);

}  // namespace grainflow::reproduce
