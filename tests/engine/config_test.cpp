// Configuration: defaults, overrides, and one clear error per bad value naming key and range.
#include <catch2/catch.hpp>

#include "engine/config.h"

using namespace grainflow;

TEST_CASE("INI text and --set overrides resolve, with --set winning", "[unit][config]") {
  const RunConfig c = parse_config_text("[system]\nparticles = 500\nrestitution = 0.9\n",
                                        {"system.restitution=0.7", "run.collisions_per_particle=50"});
  CHECK(c.particles == 500);
  CHECK(c.restitution == 0.7);
  CHECK(c.collisions_per_particle == 50.0);
  CHECK(c.dimension == 3);
  CHECK(c.resolved.at("system.restitution") == "0.7");
  // the resolved INI reads back to the same configuration
  const RunConfig again = parse_config_text(c.to_ini(), {});
  CHECK(again.resolved == c.resolved);
}

TEST_CASE("bad values are rejected with the key and its allowed range", "[unit][config]") {
  struct Case {
    std::string set, fragment;
  };
  const std::vector<Case> cases = {
      {"system.dimension=4", "system.dimension = '4' is not allowed: expected 2 or 3"},
      {"system.particles=1", "system.particles = '1' is not allowed: expected 2 ≤ N"},
      {"system.particles=abc", "system.particles = 'abc' is not allowed: expected an integer"},
      {"system.packing_fraction=0", "system.packing_fraction = '0' is not allowed: expected 0 < φ ≤ 0.45"},
      {"system.packing_fraction=0.5", "system.packing_fraction = '0.5' is not allowed"},
      {"system.restitution=0", "system.restitution = '0' is not allowed: expected 0 < e ≤ 1"},
      {"system.restitution=1.01", "0 < e ≤ 1"},
      {"system.restitution=nan", "a finite number"},
      {"system.geometry=box", "one of hcs, shear, conduction"},
      {"shear.rate=-1", "γ̇ > 0"},
      {"conduction.cold_temperature=0", "T_c > 0"},
      {"output.sample_interval=0", "> 0 collisions per particle"},
      {"collision.tc_time=-1", "t_c ≥ 0"},
      {"system.seed=-3", "an integer ≥ 0"},
  };
  for (const Case& c : cases) {
    INFO(c.set);
    CHECK_THROWS_WITH(parse_config_text("", {c.set}), Catch::Contains(c.fragment));
  }
  // 2D allows denser packings than 3D
  CHECK(parse_config_text("", {"system.dimension=2", "system.packing_fraction=0.55"}).packing_fraction == 0.55);
}

TEST_CASE("unknown keys, malformed overrides and missing files are errors", "[unit][config]") {
  CHECK_THROWS_WITH(parse_config_text("[system]\nparticle = 5\n", {}), Catch::Contains("unknown key 'system.particle'"));
  CHECK_THROWS_WITH(parse_config_text("", {"system.particles"}), Catch::Contains("section.key=value"));
  CHECK_THROWS_WITH(parse_config_text("", {"particles=5"}), Catch::Contains("section.key"));
  CHECK_THROWS_WITH(load_config("/nonexistent/config.ini", {}), Catch::Contains("cannot read configuration file"));
  // a malformed line is named; one that holds boost's own placeholder made boost's message loop for
  // ever (fuzzer finding, fuzz/regressions/config/boost_placeholder_loop)
  CHECK_THROWS_WITH(parse_config_text("[system]\nparticles = 5\nnot a key\n", {}),
                    Catch::Contains("line 3 'not a key' is not of the form key = value"));
  CHECK_THROWS_WITH(parse_config_text("`]%invalid_line%\x01\n", {}),
                    Catch::Contains("line 1 '`]%invalid_line%\\x01'"));
}

TEST_CASE("of two --set for the same key the later wins", "[unit][config]") {
  const RunConfig c = parse_config_text("[system]\nseed = 5\n", {"system.seed=1", "system.seed=2"});
  CHECK(c.seed == 2);
}
