// The run file: H5MD 1.1 layout (header, hard-linked clocks, time-dependent box, units),
// read back through RunFileReader, and readers' errors on damaged input.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/h5_file.h"
#include "engine/run_driver.h"
#include "engine/run_file_reader.h"
#include "engine/run_file_schema.h"

using namespace grainflow;
namespace fs = std::filesystem;

namespace {
std::string temp_path(const std::string& name) { return (fs::temp_directory_path() / ("grainflow_" + name)).string(); }

std::string small_run(const std::string& name, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> sets = {"system.particles=108", "run.collisions_per_particle=20",
                                   "output.snapshot_interval=10", "system.seed=3"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  RunOptions opt;
  opt.output = temp_path(name);
  opt.progress = false;
  execute_run(parse_config_text("", sets), opt);
  return opt.output;
}
}  // namespace

TEST_CASE("run file follows H5MD 1.1 with the grainflow datasets", "[unit][runfile]") {
  const std::string path = small_run("layout.h5");
  h5::Handle file = h5::open_file_read(path);
  namespace rf = run_file;
  for (const char* p : {rf::h5md_group, "/h5md/author", "/h5md/creator", rf::box_group, rf::parameters_config,
                        "/particles/all/position/value", "/particles/all/velocity/value", "/particles/all/box/edges/value"})
    CHECK(h5::exists(file.id(), p));
  for (const char* o : {rf::observable::collisions_per_particle, rf::observable::temperature,
                        rf::observable::kinetic_energy, rf::observable::pressure_tensor,
                        rf::observable::velocity_kurtosis, rf::observable::energy_dissipated}) {
    INFO(o);
    CHECK(h5::exists(file.id(), rf::observable_path(o) + "/value"));
    h5::Handle value(H5Dopen2(file.id(), (rf::observable_path(o) + "/value").c_str(), H5P_DEFAULT), H5Dclose, "open");
    CHECK_FALSE(h5::read_string_attribute(value.id(), "unit").empty());
  }
  // pressure tensor is D×D per sample; snapshots at τ = 0, 10, 20
  CHECK(h5::dataset_shape(file.id(), "/observables/pressure_tensor/value") == std::vector<hsize_t>{21, 3, 3});
  CHECK(h5::dataset_shape(file.id(), "/particles/all/position/value") == std::vector<hsize_t>{3, 108, 3});
  // elements sampled together hard-link step and time (one object, same address)
  H5O_info_t a, b;
  H5Oget_info_by_name2(file.id(), "/particles/all/position/time", &a, H5O_INFO_BASIC, H5P_DEFAULT);
  H5Oget_info_by_name2(file.id(), "/particles/all/box/edges/time", &b, H5O_INFO_BASIC, H5P_DEFAULT);
  CHECK(a.addr == b.addr);
  h5::Handle creator = h5::open_group(file.id(), "/h5md/creator");
  CHECK(h5::read_string_attribute(creator.id(), "name") == "grainflow");

  RunFileReader reader(path);
  CHECK(reader.config().particles == 108);
  CHECK(reader.parameter("status") == "complete");
  CHECK(reader.frame_count() == 3);
  const Frame f = reader.frame(2);
  CHECK(f.size() == 108);
  CHECK(f.collisions_per_particle == Approx(20.0).margin(0.02));
  const auto t = reader.observable(rf::observable::temperature);
  CHECK(t.rows() == 21);
  CHECK(t.at(0) == Approx(1.0).epsilon(1e-12));  // T set exactly to T0
  CHECK(t.at(20) < t.at(0));                      // cooling
  CHECK_THROWS_WITH(reader.frame(3), Catch::Contains("out of range"));
  fs::remove(path);
}

TEST_CASE("a 2D run writes D = 2 shapes", "[unit][runfile]") {
  const std::string path = small_run("layout2d.h5", {"system.dimension=2"});
  RunFileReader reader(path);
  CHECK(reader.observable(run_file::observable::pressure_tensor).components == 4);
  CHECK(reader.frame(0).dimension == 2);
  fs::remove(path);
}

TEST_CASE("readers reject missing, empty, foreign and truncated files clearly", "[unit][runfile]") {
  CHECK_THROWS_WITH(RunFileReader(temp_path("does_not_exist.h5")), Catch::Contains("not a readable HDF5 file"));
  const std::string empty = temp_path("empty.h5");
  std::ofstream(empty).close();
  CHECK_THROWS_WITH(RunFileReader(empty), Catch::Contains("not a readable HDF5 file"));
  const std::string text = temp_path("text.h5");
  std::ofstream(text) << "this is not HDF5\n";
  CHECK_THROWS_AS(RunFileReader(text), RunFileError);
  {  // an HDF5 file that is not a run file
    const std::string foreign = temp_path("foreign.h5");
    h5::Handle f = h5::create_file(foreign);
    h5::create_group(f.id(), "/something");
  }
  CHECK_THROWS_WITH(RunFileReader(temp_path("foreign.h5")), Catch::Contains("not an H5MD run file"));
  // truncated: keep the first half of a real run file
  const std::string full = small_run("full.h5");
  const std::string cut = temp_path("truncated.h5");
  fs::copy_file(full, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(full) / 2);
  CHECK_THROWS_AS(RunFileReader(cut), RunFileError);
  for (const auto& p : {empty, text, temp_path("foreign.h5"), full, cut}) fs::remove(p);
}
