// Hostile input: configuration values that are NaN, infinite, huge or of the wrong type, and run
// files that are empty, foreign, truncated, bit-flipped or hold non-finite data, must end in the
// documented error (ConfigError / RunFileError naming what is wrong), never in a crash, a hang or
// another exception. Every committed fuzz seed and regression input is replayed through the
// fuzz targets' own entry points (fuzz/fuzz_entries.h).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "engine/h5_file.h"
#include "engine/run_driver.h"
#include "engine/run_file_reader.h"
#include "engine/run_file_schema.h"
#include "fuzz/fuzz_entries.h"
#include "tests/engine/reliability_support.h"

using namespace grainflow;
namespace fs = std::filesystem;

namespace {

std::string bytes_of(const fs::path& p) { return reliability::read_text(p); }

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
}

fs::path small_run(const fs::path& dir) {
  RunOptions opt;
  opt.progress = false;
  opt.output = (dir / "small.h5").string();
  execute_run(parse_config_text("", {"system.particles=64", "run.collisions_per_particle=6",
                                     "output.snapshot_interval=3"}),
              opt);
  return opt.output;
}

/// Opens `path` and reads everything a reader reads; returns the RunFileError message ("" if none).
std::string read_everything(const fs::path& path) {
  try {
    RunFileReader r(path.string());
    for (std::size_t k = 0; k < r.frame_count(); ++k) (void)r.frame(k);
    (void)r.observable(run_file::observable::temperature);
    (void)r.observable(run_file::observable::pressure_tensor);
    return "";
  } catch (const RunFileError& e) {
    return e.what();
  }
}

}  // namespace

TEST_CASE("NaN, infinite, huge and malformed configuration values are rejected with the key named",
          "[unit][reliability]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"system.particles=1e300", "system.particles"},
      {"system.particles=99999999999999999999999", "system.particles"},
      {"system.particles=-5", "system.particles"},
      {"system.packing_fraction=inf", "system.packing_fraction"},
      {"system.packing_fraction=nan", "system.packing_fraction"},
      {"system.packing_fraction=1e-400", "system.packing_fraction"},
      {"system.restitution=-inf", "system.restitution"},
      {"system.initial_temperature=1e300", "system.initial_temperature"},
      {"system.seed=1.5", "system.seed"},
      {"run.collisions_per_particle=1e300", "run.collisions_per_particle"},
      {"run.time=nan", "run.time"},
      {"run.time=1e200", "run.time"},
      {"run.checkpoint_interval=-1", "run.checkpoint_interval"},
      {"run.checkpoint_interval=1e-300", "run.checkpoint_interval"},
      {"run.checkpoint_wall_seconds=inf", "run.checkpoint_wall_seconds"},
      {"run.check_event_order=maybe", "run.check_event_order"},
      {"output.sample_interval=1e-300", "output.sample_interval"},
      {"output.snapshot_interval=1e-12", "output.snapshot_interval"},
      {"shear.rate=1e300", "shear.rate"},
      {"conduction.external_force=-1e300", "conduction.external_force"},
      {"collision.tc_time=inf", "collision.tc_time"},
  };
  for (const auto& [set, key] : cases) {
    INFO(set);
    try {
      parse_config_text("", {set});
      FAIL("accepted");
    } catch (const ConfigError& e) {
      CHECK_THAT(e.what(), Catch::Contains(key) && Catch::Contains("expected"));
    }
  }
  CHECK_THROWS_AS(parse_config_text("[system]\nparticles = 1e300\n", {}), ConfigError);
  CHECK_THROWS_AS(parse_config_text("[system\nparticles", {}), ConfigError);
  CHECK_THROWS_AS(parse_config_text(std::string("[system]\nparticles=1\0\n", 21), {}), ConfigError);
  // the new keys round-trip through the stored INI text
  const RunConfig c = parse_config_text("", {"run.checkpoint_interval=20", "run.check_event_order=true"});
  const RunConfig again = parse_config_text(c.to_ini(), {});
  CHECK(again.checkpoint_interval == 20.0);
  CHECK(again.check_event_order);
}

TEST_CASE("empty, foreign, truncated and bit-flipped run files give a RunFileError", "[unit][reliability]") {
  const fs::path dir = reliability::scratch("hostile");
  const fs::path good = small_run(dir);
  CHECK(read_everything(good).empty());

  write_bytes(dir / "empty.h5", "");
  CHECK_THAT(read_everything(dir / "empty.h5"), Catch::Contains("not a readable HDF5 file"));
  write_bytes(dir / "text.h5", "[system]\nparticles = 10\n");
  CHECK_THAT(read_everything(dir / "text.h5"), Catch::Contains("not a readable HDF5 file"));
  CHECK_THAT(read_everything(dir / "missing.h5"), Catch::Contains("not a readable HDF5 file"));
  {  // a foreign HDF5 file, and an H5MD file from another program
    h5::Handle f = h5::create_file((dir / "foreign.h5").string());
    h5::create_group(f.id(), "/data");
    h5::Handle g = h5::create_file((dir / "other_h5md.h5").string());
    h5::create_group(g.id(), "/h5md");
  }
  CHECK_THAT(read_everything(dir / "foreign.h5"), Catch::Contains("not an H5MD run file"));
  CHECK_THAT(read_everything(dir / "other_h5md.h5"), Catch::Contains("not a grainflow run file"));

  // every truncation length class: header, metadata, raw data, the last bytes
  const std::string bytes = bytes_of(good);
  int refused = 0;
  for (std::size_t cut : {std::size_t{0}, std::size_t{8}, std::size_t{96}, std::size_t{512}, std::size_t{2048},
                          bytes.size() / 4, bytes.size() / 2, 3 * bytes.size() / 4, bytes.size() - 100,
                          bytes.size() - 1}) {
    INFO("cut at " << cut << " of " << bytes.size());
    write_bytes(dir / "cut.h5", bytes.substr(0, cut));
    const std::string error = read_everything(dir / "cut.h5");  // must not throw anything else
    if (!error.empty()) ++refused;
  }
  CHECK(refused >= 5);
  // flipped bytes in several places
  for (std::size_t at : {std::size_t{40}, bytes.size() / 3, bytes.size() / 2, bytes.size() - 200}) {
    std::string flipped = bytes;
    for (std::size_t i = at; i < std::min(at + 32, flipped.size()); ++i) flipped[i] = static_cast<char>(~flipped[i]);
    write_bytes(dir / "flipped.h5", flipped);
    (void)read_everything(dir / "flipped.h5");
  }

  // non-finite particle data is reported, not passed on
  fs::copy_file(good, dir / "nan.h5");
  {
    h5::Handle f = h5::open_file_write((dir / "nan.h5").string());
    h5::Handle set(H5Dopen2(f.id(), "/particles/all/position/value", H5P_DEFAULT), H5Dclose, "open");
    h5::Handle space(H5Dget_space(set.id()), H5Sclose, "space");
    const hsize_t start[3] = {0, 5, 1}, count[3] = {1, 1, 1};
    H5Sselect_hyperslab(space.id(), H5S_SELECT_SET, start, nullptr, count, nullptr);
    const hsize_t one = 1;
    h5::Handle mem(H5Screate_simple(1, &one, nullptr), H5Sclose, "mem");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    H5Dwrite(set.id(), H5T_NATIVE_DOUBLE, mem.id(), space.id(), H5P_DEFAULT, &nan);
  }
  CHECK_THAT(read_everything(dir / "nan.h5"), Catch::Contains("non-finite"));
  fs::remove_all(dir);
}

TEST_CASE("every committed fuzz seed and regression input runs cleanly through the fuzz entries",
          "[unit][reliability]") {
  int inputs = 0;
  for (const char* target : {"config", "run_file"})
    for (const char* kind : {"corpus", "regressions"}) {
      const fs::path dir = fs::path(GRAINFLOW_SOURCE_DIR) / "fuzz" / kind / target;
      if (!fs::exists(dir)) continue;
      for (const auto& entry : fs::directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        INFO(entry.path().string());
        const std::string bytes = bytes_of(entry.path());
        const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
        if (std::string(target) == "config")
          CHECK_NOTHROW(fuzz::config_input(data, bytes.size()));
        else
          CHECK_NOTHROW(fuzz::run_file_input(data, bytes.size()));
        ++inputs;
      }
    }
  CHECK(inputs >= 10);
}

#if !defined(__SANITIZE_ADDRESS__)
TEST_CASE("inputs that trip libhdf5's own decoder do not crash an ordinary build", "[unit][reliability]") {
  // fuzz/known_hdf5/: AddressSanitizer reports reads past a buffer inside libhdf5 1.10.8 on these
  // (not in grainflow's code, see fuzz/asan_suppressions.txt); without ASan they must still end in
  // a RunFileError or a clean read.
  const fs::path dir = fs::path(GRAINFLOW_SOURCE_DIR) / "fuzz" / "known_hdf5" / "run_file";
  for (const auto& entry : fs::directory_iterator(dir)) {
    INFO(entry.path().string());
    const std::string bytes = bytes_of(entry.path());
    CHECK_NOTHROW(fuzz::run_file_input(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  }
}
#endif
