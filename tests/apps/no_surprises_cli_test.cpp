// The command line loses nothing and ignores no mistake: no command writes over an existing file
// without --overwrite or over its own input, the output is checked before any preparation, a run
// needs a CONFIG (or --defaults), keys without effect are reported, unknown keys get a suggestion
// and their INI line, and a run file that is not complete is named as such when it is read.
#include <catch2/catch.hpp>

#include <chrono>
#include <fstream>

#include "engine/h5_file.h"
#include "tests/apps/cli_support.h"

using namespace grainflow::cli::test;
namespace fs = std::filesystem;

namespace {

const std::string small = "--set system.particles=100 --set run.collisions_per_particle=5";

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST_CASE("run refuses to write over an existing file or its configuration, and says how", "[unit][cli]") {
  const fs::path dir = scratch() / "overwrite";
  fs::create_directories(dir);
  write_text(dir / "c.ini", "[system]\nparticles = 100\n[run]\ncollisions_per_particle = 5\n");
  REQUIRE(run_cli("run overwrite/c.ini -q -o overwrite/a.h5").exit_code == 0);
  const std::string before = read_file(dir / "a.h5");
  const Result again = run_cli("run overwrite/c.ini -q -o overwrite/a.h5");
  CHECK(again.exit_code == 2);
  CHECK_THAT(again.err, Catch::Contains("exists") && Catch::Contains("--overwrite"));
  CHECK(read_file(dir / "a.h5") == before);  // untouched
  const Result onto_config = run_cli("run overwrite/c.ini -q -o overwrite/c.ini --overwrite");
  CHECK(onto_config.exit_code == 2);
  CHECK_THAT(onto_config.err, Catch::Contains("is the input"));
  CHECK(read_file(dir / "c.ini").rfind("[system]", 0) == 0);
  const Result replaced = run_cli("run overwrite/c.ini -q -o overwrite/a.h5 --overwrite --set system.seed=7");
  CHECK(replaced.exit_code == 0);
  CHECK(read_file(dir / "a.h5") != before);
  // the parent folders of -o are made, as analyze and render make theirs
  CHECK(run_cli("run overwrite/c.ini -q -o overwrite/new/deeper/b.h5").exit_code == 0);
  CHECK(fs::exists(dir / "new" / "deeper" / "b.h5"));
}

TEST_CASE("run checks its output before preparing the state", "[unit][cli]") {
  // N = 10^6 takes about 30 s to prepare; the refusal must come first (3 s: > 10× the start-up
  // of the binary on a loaded CI machine, 10× less than the preparation)
  write_text(scratch() / "taken.h5", "not a run");
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = run_cli("run --defaults -q --set system.particles=1000000 -o taken.h5");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(r.exit_code == 2);
  CHECK(seconds < 3.0);
  CHECK(read_file(scratch() / "taken.h5") == "not a run");
}

TEST_CASE("run needs a CONFIG or --defaults", "[unit][cli]") {
  const Result bare = run_cli("run -q -o bare.h5");
  CHECK(bare.exit_code == 2);
  CHECK_THAT(bare.err, Catch::Contains("--defaults"));
  CHECK_FALSE(fs::exists(scratch() / "bare.h5"));
  CHECK(run_cli("run --defaults -q " + small + " -o defaults.h5").exit_code == 0);
}

TEST_CASE("keys without effect are reported, and refused with --strict", "[unit][cli]") {
  const Result warned = run_cli("run --defaults -q " + small + " --set shear.rate=2 -o ignored.h5");
  CHECK(warned.exit_code == 0);
  CHECK_THAT(warned.err, Catch::Contains("warning: shear.rate has no effect") && Catch::Contains("hcs"));
  const Result strict = run_cli("run --defaults -q " + small + " --set conduction.hot_temperature=3 --strict -o s.h5");
  CHECK(strict.exit_code == 2);
  CHECK_THAT(strict.err, Catch::Contains("conduction.hot_temperature has no effect"));
  CHECK_FALSE(fs::exists(scratch() / "s.h5"));
}

TEST_CASE("an unknown key gets a suggestion, and its line in an INI file", "[unit][cli]") {
  const Result set = run_cli("run --defaults -q --set system.particle=100 -o typo.h5");
  CHECK(set.exit_code == 2);
  CHECK_THAT(set.err, Catch::Contains("did you mean 'system.particles'"));
  write_text(scratch() / "typo.ini", "# a comment\n[system]\nparticles = 100\nrestitutoin = 0.9\n");
  const Result ini = run_cli("run typo.ini -q -o typo.h5");
  CHECK(ini.exit_code == 2);
  CHECK_THAT(ini.err, Catch::Contains("line 4") && Catch::Contains("did you mean 'system.restitution'"));
  const Result far = run_cli("run --defaults -q --set system.colour=red -o typo.h5");
  CHECK(far.exit_code == 2);
  CHECK_THAT(far.err, !Catch::Contains("did you mean") && Catch::Contains("grainflow run --help"));
}

#ifdef GRAINFLOW_CLI_HAS_RENDER  // a binary without the renderer refuses every render first
TEST_CASE("render protects its input and refuses names it would not honour", "[unit][cli]") {
  const std::string run = hcs_3d().filename().string();
  const std::string before = read_file(hcs_3d());
  const Result onto_input = run_cli("render " + run + " -o " + run);
  CHECK(onto_input.exit_code == 2);
  CHECK_THAT(onto_input.err, Catch::Contains("is the input"));
  CHECK(read_file(hcs_3d()) == before);
  const Result jpeg = run_cli("render " + run + " -o out.jpg");
  CHECK(jpeg.exit_code == 2);
  CHECK_THAT(jpeg.err, Catch::Contains(".png"));
  write_text(scratch() / "taken.png", "mine");
  const Result taken = run_cli("render " + run + " -o taken.png");
  CHECK(taken.exit_code == 2);
  CHECK_THAT(taken.err, Catch::Contains("--overwrite"));
  CHECK(read_file(scratch() / "taken.png") == "mine");
  const Result far = run_cli("render " + run + " --frame -99 -o f.png");
  CHECK(far.exit_code == 2);
  CHECK_THAT(far.err, Catch::Contains("out of range") && Catch::Contains("-1"));
}
#endif

TEST_CASE("analyze names a run file that is not complete and how to continue it", "[unit][cli]") {
  const fs::path copy = scratch() / "interrupted.h5";
  fs::copy_file(hcs_3d(), copy, fs::copy_options::overwrite_existing);
  {
    grainflow::h5::Handle file = grainflow::h5::open_file_write(copy.string());
    grainflow::h5::Handle parameters = grainflow::h5::open_group(file.id(), "/parameters");
    grainflow::h5::write_string_attribute(parameters.id(), "status", "interrupted");
  }
  const Result r = run_cli("analyze haff interrupted.h5 -o interrupted_out");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("warning") && Catch::Contains("interrupted") &&
                        Catch::Contains("grainflow run --resume interrupted.h5"));
  const Result complete = run_cli("analyze haff " + hcs_3d().filename().string() + " -o complete_out");
  CHECK(complete.exit_code == 0);
  CHECK_THAT(complete.err, !Catch::Contains("warning"));
}
