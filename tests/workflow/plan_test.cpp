// The figure plan: runs are identified by their resolved configuration, shared between figures,
// and a cached run is recognised only when complete.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "reproduce/plan_executor.h"
#include "reproduce/recipes_common.h"

using namespace grainflow::reproduce;

TEST_CASE("a run's id is the hash of its resolved configuration", "[unit][plan]") {
  const RunSpec a = hcs_run("fig2", 256, 0.3, 0.85, 1, 100, 1, 0);
  RunSpec b = a;
  b.figure = "other";
  b.label = "another label";
  CHECK(a.id() == b.id());  // labels do not matter, physics does
  std::reverse(b.settings.begin(), b.settings.end());
  CHECK(a.id() == b.id());  // nor the order of the settings
  b.settings.push_back("system.seed=2");
  CHECK(a.id() != b.id());
  CHECK(a.id().size() == 16);
}

TEST_CASE("figures that need the same run share it", "[unit][plan]") {
  std::vector<RunSpec> plan;
  for (const Recipe& r : recipes()) {
    if (r.name != "fig5" && r.name != "fig7") continue;
    const auto runs = r.plan(Quality::quick);
    plan.insert(plan.end(), runs.begin(), runs.end());
  }
  REQUIRE(plan.size() == 2);
  CHECK(unique_runs(plan).size() == 1);
  CHECK(plan_json(plan).find(plan.front().id()) != std::string::npos);
}

TEST_CASE("every figure has a plan at both qualities and paper runs are no shorter", "[unit][plan]") {
  REQUIRE(recipes().size() == 7);
  for (const Recipe& r : recipes()) {
    INFO(r.name);
    const auto quick = r.plan(Quality::quick), paper = r.plan(Quality::paper);
    CHECK_FALSE(quick.empty());
    CHECK(paper.size() >= quick.size());
  }
}

TEST_CASE("only a complete run file counts as cached", "[unit][plan]") {
  const std::string path = (std::filesystem::temp_directory_path() / "grainflow_not_a_run.h5").string();
  std::ofstream(path) << "partial";
  CHECK_FALSE(run_is_complete(path));
  CHECK_FALSE(run_is_complete(path + ".missing"));
  std::filesystem::remove(path);
}
