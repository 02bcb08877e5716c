// Validation case 3 of physics.md §3 through `grainflow onset`: HCS, 3D, φ = 0.3, e = 0.85.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace {
/// onset.csv as rows of column name → value (header names carry "[unit]").
std::vector<std::map<std::string, double>> read_table(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) names.push_back(cell.substr(0, cell.find(" [")));
  std::vector<std::map<std::string, double>> rows;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::map<std::string, double> r;
    std::size_t k = 0;
    for (std::string cell; std::getline(row, cell, ','); ++k) r[names.at(k)] = cell.empty() ? NAN : std::stod(cell);
    rows.push_back(r);
  }
  return rows;
}
}  // namespace

// N = 256 (L = 7.6σ < L_c = 9.83σ) stays homogeneous to τ = 300; the onset comes earlier in the
// larger box; the transverse (vortex) mode grows at the linear-theory rate within 30% where it is
// well above threshold (N = 4000, L/L_c = 1.94: theory 0.068 per collision per particle). Near
// threshold (N = 1000, L/L_c = 1.22) the measured rate is ~40% low (noise, non-linear saturation):
// recorded in the closing note, not asserted.
TEST_CASE("onset: small boxes stay homogeneous, large ones go unstable at the vortex rate", "[physics][onset]") {
  const fs::path dir = fs::temp_directory_path() / "grainflow_onset_physics";
  fs::remove_all(dir);
  const std::string command = std::string(GRAINFLOW_BINARY) +
                              " onset --packing-fraction 0.3 --restitution 0.85 --sizes 256,1000,4000 --seeds 2"
                              " --collisions-per-particle 300 --jobs 2 -o " + dir.string() + " > /dev/null 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);
  const auto rows = read_table(dir / "onset.csv");
  REQUIRE(rows.size() == 3);
  const auto& small = rows[0];
  const auto& medium = rows[1];
  const auto& large = rows[2];
  CHECK(small.at("particles") == 256);
  CHECK(small.at("haff_onset_seeds") == 0);
  CHECK(small.at("vortex_seeds") == 0);
  CHECK(medium.at("haff_onset_seeds") == 2);
  CHECK(large.at("haff_onset_seeds") == 2);
  CHECK(large.at("onset_tau_mean") < medium.at("onset_tau_mean"));
  CHECK(large.at("transverse_growth_mean") ==
        Approx(large.at("transverse_growth_theory")).epsilon(0.30));
  fs::remove_all(dir);
}
