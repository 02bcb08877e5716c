// The bad-input contract of the analysis subcommands: every problem with the input or the output
// location gives one clear error line naming it and exit code 2, never a crash.
#include <catch2/catch.hpp>
#include <fstream>

#include "engine/config.h"
#include "engine/run_file_writer.h"
#include "tests/apps/cli_support.h"

using namespace grainflow::cli::test;
namespace fs = std::filesystem;

namespace {

/// A grainflow run file with parameters and observables but no particle snapshots.
fs::path run_without_snapshots() {
  const fs::path path = scratch() / "no_snapshots.h5";
  if (fs::exists(path)) return path;
  const grainflow::RunConfig config = grainflow::parse_config_text("", {"system.particles=4"});
  grainflow::Frame layout;
  layout.dimension = 3;
  layout.positions.assign(12, 0.5);
  layout.velocities.assign(12, 0.0);
  layout.box = {2.0, 2.0, 2.0};
  grainflow::RunFileWriter writer(path.string(), config, layout, {});
  writer.declare_observable("collisions_per_particle", {}, "1");
  writer.declare_observable("temperature", {}, "T_ref");
  for (int k = 0; k < 5; ++k) {
    const double tau = k, temperature = 1.0 / (1.0 + k);
    writer.append_observables(k, k, {{"collisions_per_particle", {tau}}, {"temperature", {temperature}}});
  }
  writer.flush();
  return path;
}

/// One error line on stderr, starting with "grainflow:", and nothing like a crash.
void check_one_clear_line(const Result& r) {
  CHECK(r.err.rfind("grainflow: ", 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}

}  // namespace

TEST_CASE("a missing run file is named", "[unit][cli][bad_input]") {
  for (const std::string& command : with_render({"analyze haff", "analyze clusters", "analyze stress"})) {
    INFO(command);
    const Result r = run_cli(command + " does_not_exist.h5 -o out.png");
    CHECK(r.exit_code == 2);
    CHECK(contains(r.err, "'does_not_exist.h5' does not exist"));
    check_one_clear_line(r);
  }
}

TEST_CASE("a file that is not HDF5 is rejected", "[unit][cli][bad_input]") {
  std::ofstream(scratch() / "notes.h5") << "these are not the particles you are looking for\n";
  for (const std::string& command : with_render({"analyze haff", "analyze fields"})) {
    INFO(command);
    const Result r = run_cli(command + " notes.h5 -o out.png");
    CHECK(r.exit_code == 2);
    CHECK(contains(r.err, "not a readable HDF5 file"));
    check_one_clear_line(r);
  }
}

TEST_CASE("a truncated HDF5 run file is reported as truncated or damaged", "[unit][cli][bad_input]") {
  const fs::path whole = hcs_3d();
  for (const double fraction : {0.9, 0.5, 0.05}) {
    INFO("kept fraction " << fraction);
    const fs::path cut = scratch() / "truncated.h5";
    fs::copy_file(whole, cut, fs::copy_options::overwrite_existing);
    fs::resize_file(cut, static_cast<std::uintmax_t>(fraction * static_cast<double>(fs::file_size(whole))));
    for (const std::string& command : with_render({"analyze haff", "analyze clusters"})) {
      INFO(command);
      const Result r = run_cli(command + " truncated.h5 -o out.png");
      CHECK(r.exit_code == 2);
      CHECK((contains(r.err, "truncated") || contains(r.err, "damaged")));
      check_one_clear_line(r);
    }
  }
}

TEST_CASE("an HDF5 file that is not a run file is rejected", "[unit][cli][bad_input]") {
  {
    grainflow::h5::Handle f = grainflow::h5::create_file((scratch() / "foreign.h5").string());
    grainflow::h5::create_group(f.id(), "/data");
  }
  const Result r = run_cli("analyze haff foreign.h5");
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "not an H5MD run file"));
}

TEST_CASE("a run without snapshots cannot give per-frame analyses", "[unit][cli][bad_input]") {
  run_without_snapshots();
  for (const std::string& command : with_render({"analyze clusters", "analyze fields"})) {
    INFO(command);
    const Result r = run_cli(command + " no_snapshots.h5 -o out.png");
    CHECK(r.exit_code == 2);
    CHECK(contains(r.err, "holds no particle snapshots"));
    check_one_clear_line(r);
  }
}

#ifdef GRAINFLOW_CLI_HAS_RENDER
TEST_CASE("a frame out of range names the frames the file holds", "[unit][cli][bad_input]") {
  const Result r = run_cli("render " + hcs_3d().filename().string() + " --frame 99 -o frame.png");
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "--frame 99 is out of range"));
  CHECK(contains(r.err, "7 frames (0 … 6, or -1 … -7 from the end)"));
  check_one_clear_line(r);
}
#endif

TEST_CASE("an output directory that cannot be made is named", "[unit][cli][bad_input]") {
  const std::string run = hcs_3d().filename().string();
  // A directory below a regular file can never be created (independent of permissions and of root).
  const Result r = run_cli("analyze haff " + run + " -o " + run + "/tables");
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "cannot create output directory"));
  check_one_clear_line(r);
  const Result onset = run_cli("onset --packing-fraction 0.3 --restitution 0.85 --sizes 64 -o " + run + "/onset");
  CHECK(onset.exit_code == 2);
  CHECK(contains(onset.err, "cannot create output directory"));
#ifdef GRAINFLOW_CLI_HAS_RENDER
  const Result render = run_cli("render " + run + " -o " + run + "/frames/last.png");
  CHECK(render.exit_code == 2);
  CHECK(contains(render.err, "cannot create output directory"));
#endif
}

TEST_CASE("unknown subcommands, analyses and options are rejected with exit 2", "[unit][cli][bad_input]") {
  const std::string run = hcs_3d().filename().string();
  const Result command = run_cli("frobnicate " + run);
  CHECK(command.exit_code == 2);
  CHECK(contains(command.err, "unknown command 'frobnicate'"));
  const Result analysis = run_cli("analyze vortices " + run);
  CHECK(analysis.exit_code == 2);
  CHECK(contains(analysis.err, "unknown analysis 'vortices'"));
  const Result option = run_cli("analyze haff " + run + " --fit-minimum 3");
  CHECK(option.exit_code == 2);
  CHECK(contains(option.err, "fit-minimum"));
#ifdef GRAINFLOW_CLI_HAS_RENDER
  const Result colour = run_cli("render " + run + " --color-by temperature -o x.png");
  CHECK(colour.exit_code == 2);
  CHECK(contains(colour.err, "--color-by"));
  const Result size = run_cli("render " + run + " --size 12by10 -o x.png");
  CHECK(size.exit_code == 2);
  CHECK(contains(size.err, "--size"));
  const Result gl = run_cli("render " + run + " --gl vulkan -o x.png");
  CHECK(gl.exit_code == 2);
#endif
  const Result no_run = run_cli("analyze haff");
  CHECK(no_run.exit_code == 2);
  CHECK(contains(no_run.err, "missing the run file"));
}
