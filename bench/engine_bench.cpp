// Engine benchmark (issue 3): collisions per second on one core for the systems of the issue's
// table, with wall time, peak memory and bytes per particle, and a mode that runs one independent
// simulation per core to measure the throughput of the whole machine.
//
// Every measurement runs in a fresh child process (fork), so that peak memory (VmHWM) belongs to
// one system only and no run warms the caches of the next. Prepared states (Lubachevsky–Stillinger
// growth + relaxation, exactly as `grainflow run` prepares them) are cached on disk, because at
// N = 10^6 preparing costs more than measuring; only the event loop is timed, and the set-up that
// precedes it (building the Simulation: cells, first predictions) is reported so that it can be
// checked to stay below 10% of the run.
//
// Elastic runs must conserve kinetic energy to a relative 1e-9, inelastic periodic runs must
// balance kinetic energy against the dissipated energy to the same bar; the program fails (exit
// status 1) otherwise.
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "bench/memory_latency.h"
#include "engine/boundary_lees_edwards.h"
#include "engine/boundary_periodic.h"
#include "engine/kinematics.h"
#include "engine/prepare_state.h"
#include "engine/simulation.h"

namespace {

using namespace grainflow;
constexpr int D = 3;

enum class Kind { elastic, hcs, shear };

bool sort_spatially = true;  ///< --unsorted: keep the preparation's labels
/// --relabel-every: collisions per particle between relabellings (0: only at t = 0). A relabelling
/// moves every per-slot array and predicts nothing anew: every 20 against only at t = 0 measured
/// 1.179 / 1.175 against 1.172 / 1.170 M/s at N = 10^4 (interleaved, session 6).
double relabel_every = 20.0;

struct System {
  const char* name;
  Kind kind;
  std::size_t n;
  double phi;
  double restitution;
  double collisions_full;   ///< collisions per measured run (full mode)
  double collisions_quick;  ///< ... quick mode (0: skipped)
  const char* target;       ///< issue 3 target
  const char* smallenburg;  ///< public codes, issue 3 table (collisions/s on this machine class)
  const char* dynamo;
};

// Run lengths: long enough that building the Simulation is < 10% of the timed loop and the whole
// benchmark stays under ~12 minutes (about 5 since session 4); N = 10^6 runs to τ = 22, past one
// relabelling (τ = 20), so that its peak memory includes the relabelling's.
const System systems[] = {
    {"elastic N=1e3 phi=0.3", Kind::elastic, 1000, 0.3, 1.0, 3e6, 4e5, ">= 1.2 M", "0.68 M", "0.13 M"},
    {"elastic N=1e4 phi=0.3", Kind::elastic, 10000, 0.3, 1.0, 3e6, 4e5, ">= 1.2 M", "0.61 M", "0.13 M"},
    {"elastic N=1e5 phi=0.3", Kind::elastic, 100000, 0.3, 1.0, 3e6, 6e5, ">= 0.8 M", "0.28 M", "0.080 M"},
    {"elastic N=1e6 phi=0.3", Kind::elastic, 1000000, 0.3, 1.0, 1.1e7, 0, ">= 0.6 M", "0.17 M", "0.047 M"},
    {"elastic N=1e5 phi=0.5", Kind::elastic, 100000, 0.5, 1.0, 3e6, 6e5, "-", "-", "-"},
    {"HCS e=0.85 N=1e3", Kind::hcs, 1000, 0.3, 0.85, 3e6, 4e5, "within 20% of elastic", "(none)", "0.11 M"},
    {"shear e=0.85 N=1e3", Kind::shear, 1000, 0.3, 0.85, 3e6, 4e5, "within 20% of elastic", "(none)", "0.058 M"},
    {"shear e=0.85 N=1e4", Kind::shear, 10000, 0.3, 0.85, 3e6, 4e5, "within 20% of elastic", "(none)", "0.064 M"},
};

/// What a child reports back through its pipe.
struct Measurement {
  int ok = 0;
  double collisions = 0, events = 0, seconds = 0, setup_seconds = 0;
  double start_clock = 0, end_clock = 0;  ///< CLOCK_MONOTONIC, shared by all processes
  double peak_kib = 0, base_kib = 0;      ///< VmHWM of the child; VmRSS before the state was loaded
  double energy_error = 0;                ///< relative; elastic: ΔK/K, HCS: (ΔK + dissipated)/K
  PhaseTally phases;                      ///< the event loop's phases (-DGRAINFLOW_PHASE_CLOCK=ON only)
  char message[200] = {};
};

double monotonic_seconds() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double status_kib(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t len = std::strlen(field);
  while (std::getline(in, line))
    if (line.compare(0, len, field) == 0) return std::atof(line.c_str() + len + 1);
  return 0.0;
}

Vec<D> box_for(const System& s) {
  return Vec<D>::Constant(std::cbrt(static_cast<double>(s.n) * particle_volume<D>(1.0) / s.phi));
}

std::string cache_dir() {
  const char* env = std::getenv("GRAINFLOW_BENCH_CACHE");
  return env ? env : "/tmp/grainflow_bench_cache";
}

std::string cache_file(const System& s) {
  char name[128];
  std::snprintf(name, sizeof name, "/state_3d_n%zu_phi%.3f_seed7.bin", s.n, s.phi);
  return cache_dir() + name;
}

bool load_state(const System& s, ParticleStore<D>& p) {
  std::ifstream in(cache_file(s), std::ios::binary);
  if (!in) return false;
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!in || n != s.n) return false;
  p.resize(s.n);
  for (std::size_t i = 0; i < s.n; ++i) {
    in.read(reinterpret_cast<char*>(p.position(i).data()), sizeof(double) * D);
    in.read(reinterpret_cast<char*>(p.velocity(i).data()), sizeof(double) * D);
  }
  return static_cast<bool>(in);
}

/// Prepares (in a child: the preparation's memory must not count for the parent) and caches.
/// Whether the cache holds s's state, judged by the file's size: loading it here would leave its
/// freed pages in this process, which every forked child inherits, and the children's memory
/// measurement (VmHWM − VmRSS at start) would miss that much.
bool state_cached(const System& s) {
  struct stat st;
  return stat(cache_file(s).c_str(), &st) == 0 &&
         static_cast<std::uint64_t>(st.st_size) == sizeof(std::uint64_t) + s.n * 2 * D * sizeof(double);
}

bool ensure_state(const System& s) {
  if (state_cached(s)) return true;
  mkdir(cache_dir().c_str(), 0755);
  std::fprintf(stderr, "  preparing N=%zu phi=%.2f (cached in %s) ...\n", s.n, s.phi, cache_dir().c_str());
  const pid_t pid = fork();
  if (pid == 0) {
    const Vec<D> box = box_for(s);
    Rng rng(7);
    PreparationReport report;
    ParticleStore<D> p = prepare_particles<D, PeriodicBoundary<D>>(
        s.n, box, 1.0, {}, 1.0, rng, [&] { return PeriodicBoundary<D>(box); }, report);
    const std::string tmp = cache_file(s) + ".tmp." + std::to_string(getpid());
    std::ofstream out(tmp, std::ios::binary);
    const std::uint64_t n = s.n;
    out.write(reinterpret_cast<const char*>(&n), sizeof n);
    for (std::size_t i = 0; i < s.n; ++i) {
      out.write(reinterpret_cast<const char*>(p.position(i).data()), sizeof(double) * D);
      out.write(reinterpret_cast<const char*>(p.velocity(i).data()), sizeof(double) * D);
    }
    out.close();
    _exit(out && std::rename(tmp.c_str(), cache_file(s).c_str()) == 0 ? 0 : 1);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 && state_cached(s);
}

double kinetic_energy(const ParticleStore<D>& p) {
  double k = 0.0;
  for (const auto& rec : p.records) k += 0.5 * rec.velocity.squaredNorm();
  return k;
}

/// Runs sim until `target` binary collisions, relabelling the slots along a Morton curve every
/// relabel_every collisions per particle as `grainflow run` does with run.relabel_interval
/// (inside the timed loop; not with --unsorted).
template <class Sim>
void run_until(Sim& sim, std::uint64_t target, std::size_t n) {
  const auto every = static_cast<std::uint64_t>(0.5 * relabel_every * static_cast<double>(n));  // binary collisions
  auto next = [&] {
    return sort_spatially && every > 0 ? std::min<std::uint64_t>(target, sim.collisions() + every) : target;
  };
  sim.set_collision_trigger(next());
  sim.run([&](auto& s) {
    if (s.collisions() >= target) return false;
    s.relabel_spatially();
    s.set_collision_trigger(next());
    return true;
  });
}

/// How many phases the clock tells apart (pop, scan, queue update).
constexpr std::size_t phase_count = std::size(PhaseTally{}.phase);

/// run_until, adding the phase clock's tally of this run to `phases` (all zero unless the build has
/// -DGRAINFLOW_PHASE_CLOCK=ON; the HCS measurement adds several Simulations' runs).
template <class Sim>
void run_until_tallied(Sim& sim, std::uint64_t target, std::size_t n, PhaseTally& phases) {
  phase_tally() = PhaseTally{};
  run_until(sim, target, n);
  const PhaseTally& run = phase_tally();
  for (std::size_t k = 0; k < phase_count; ++k) phases.phase[k] += run.phase[k];
  phases.loop += run.loop;
  phases.events += run.events;
}

/// Builds a Simulation with `build` (timed as set-up), runs it to `target` collisions (the timed
/// loop) and records both in m; returns the Simulation for checks after the run.
template <class Build>
auto timed_run(Measurement& m, const System& s, std::uint64_t target, Build&& build) {
  const double t0 = monotonic_seconds();
  auto sim = build();
  const double t1 = monotonic_seconds();
  run_until_tallied(sim, target, s.n, m.phases);
  m.end_clock = monotonic_seconds();
  m.start_clock = t1;
  m.setup_seconds = t1 - t0;
  m.collisions = static_cast<double>(sim.collisions());
  m.events = static_cast<double>(sim.events());
  return sim;
}

/// Runs `collisions` collisions of s after `ready` (the concurrent mode's start barrier).
Measurement measure(const System& s, double collisions, const std::function<void()>& ready) {
  Measurement m;
  m.base_kib = status_kib("VmRSS:");
  ParticleStore<D> p;
  if (!load_state(s, p)) {
    std::snprintf(m.message, sizeof m.message, "cannot read %s", cache_file(s).c_str());
    return m;
  }
  const Vec<D> box = box_for(s);
  // The prepared labels are random; relabel along a space-filling curve as a run would at t = 0.
  if (sort_spatially) p.permute(spatial_order<D>(p.positions(), box, 1.0));
  const auto target = static_cast<std::uint64_t>(collisions);
  SimulationSettings<D> settings;
  settings.rule.restitution = s.restitution;
  try {
    if (s.kind == Kind::shear) {
      // As `grainflow run` builds a shear system: lab velocities = streaming + peculiar, γ̇ = 1.
      Kinematics<D> kin;
      kin.shear_rate = 1.0;
      kin.shear_centre = 0.5 * box[1];
      for (std::size_t i = 0; i < p.size(); ++i) p.velocity(i) += kin.streaming_velocity(p.position(i));
      ready();
      timed_run(m, s, target, [&] {
        return Simulation<D, LeesEdwardsBoundary<D>>(LeesEdwardsBoundary<D>(box, kin.shear_rate), std::move(p), settings);
      });
    } else if (s.kind == Kind::elastic) {
      const double k0 = kinetic_energy(p);
      ready();
      auto sim = timed_run(m, s, target, [&] {
        return Simulation<D, PeriodicBoundary<D>>(PeriodicBoundary<D>(box), std::move(p), settings);
      });
      sim.synchronize();
      m.energy_error = std::abs(kinetic_energy(sim.particles()) - k0) / k0;
    } else {
      // HCS: the temperature falls by ~e^-5 over 100 collisions per particle; restarting from the
      // state rescaled to T = 1 every 100 keeps the clock's resolution far below the event spacing
      // (time grows like 1/√T). Each restart costs one Simulation build: < 1% at N = 1000.
      const auto segment = static_cast<std::uint64_t>(50 * s.n);
      double setup = 0.0, loop = 0.0, worst = 0.0, done = 0.0;
      ready();
      m.start_clock = monotonic_seconds();
      while (done < collisions) {
        for (std::size_t i = 0; i < p.size(); ++i) p.local_time(i) = 0.0;
        set_temperature<D>(p, 1.0, 1.0, [](const Vec<D>&) { return Vec<D>::Zero().eval(); });
        const double k0 = kinetic_energy(p);
        const double t0 = monotonic_seconds();
        Simulation<D, PeriodicBoundary<D>> sim(PeriodicBoundary<D>(box), std::move(p), settings);
        const double t1 = monotonic_seconds();
        run_until_tallied(sim, std::min<std::uint64_t>(segment, target - static_cast<std::uint64_t>(done)), s.n,
                          m.phases);
        loop += monotonic_seconds() - t1;
        setup += t1 - t0;
        done += static_cast<double>(sim.collisions());
        m.events += static_cast<double>(sim.events());
        sim.synchronize();
        worst = std::max(worst, std::abs(kinetic_energy(sim.particles()) + sim.energy_dissipated() - k0) / k0);
        p = sim.particles();
      }
      m.end_clock = monotonic_seconds();
      m.setup_seconds = setup;
      m.collisions = done;
      m.energy_error = worst;
      m.start_clock = m.end_clock - loop;
    }
  } catch (const std::exception& e) {
    std::snprintf(m.message, sizeof m.message, "%s", e.what());
    return m;
  }
  m.seconds = m.end_clock - m.start_clock;
  m.peak_kib = status_kib("VmHWM:");
  m.ok = 1;
  return m;
}

/// The machine's memory latency (bench/memory_latency.h), measured in a child so that its 256 MiB
/// block stays out of this process (whose pages every measurement child inherits).
std::string memory_latency_line() {
  const std::vector<std::size_t> sizes = {1, 8, 16, 64, 256};
  int results[2];
  if (pipe(results) != 0) return "(not measured: pipe failed)";
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    close(results[0]);
    const std::vector<bench::LatencyPoint> points = bench::measure_memory_latency(sizes, 2000000);
    const ssize_t bytes = static_cast<ssize_t>(points.size() * sizeof(bench::LatencyPoint));
    _exit(write(results[1], points.data(), static_cast<std::size_t>(bytes)) == bytes ? 0 : 3);
  }
  close(results[1]);
  std::vector<bench::LatencyPoint> points(sizes.size());
  const ssize_t bytes = static_cast<ssize_t>(points.size() * sizeof(bench::LatencyPoint));
  const bool ok = pid > 0 && read(results[0], points.data(), static_cast<std::size_t>(bytes)) == bytes;
  close(results[0]);
  if (pid > 0) waitpid(pid, nullptr, 0);
  return ok ? bench::format_latency(points) : "(not measured: the child failed)";
}

/// Runs `copies` simultaneous children of s; they start the timed loop together.
std::vector<Measurement> run_children(const System& s, double collisions, int copies) {
  int results[2], go[2];
  if (pipe(results) != 0 || pipe(go) != 0) throw std::runtime_error("pipe failed");
  std::vector<pid_t> pids;
  for (int c = 0; c < copies; ++c) {
    const pid_t pid = fork();
    if (pid == 0) {
      close(results[0]);
      close(go[1]);
      auto ready = [&] {
        char byte;
        if (read(go[0], &byte, 1) != 1) _exit(2);
      };
      const Measurement m = measure(s, collisions, ready);
      if (write(results[1], &m, sizeof m) != static_cast<ssize_t>(sizeof m)) _exit(3);
      _exit(0);
    }
    pids.push_back(pid);
  }
  close(results[1]);
  close(go[0]);
  const std::string bytes(static_cast<std::size_t>(copies), 'g');
  if (write(go[1], bytes.data(), bytes.size()) != static_cast<ssize_t>(bytes.size()))
    throw std::runtime_error("pipe write failed");
  close(go[1]);
  std::vector<Measurement> out;
  for (int c = 0; c < copies; ++c) {
    Measurement m;
    if (read(results[0], &m, sizeof m) == static_cast<ssize_t>(sizeof m)) out.push_back(m);
  }
  close(results[0]);
  for (pid_t pid : pids) waitpid(pid, nullptr, 0);
  if (static_cast<int>(out.size()) != copies) {
    Measurement failed;
    std::snprintf(failed.message, sizeof failed.message, "a child process died");
    out.assign(1, failed);
  }
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

/// A row of the phase table: ticks per event and each phase's share of the loop, medians over the
/// repeats.
std::string phase_row(const char* name, const std::vector<PhaseTally>& tallies) {
  std::vector<double> per_event, share[phase_count + 1];  // + 1: the rest of the loop
  for (const PhaseTally& t : tallies) {
    if (t.events == 0 || t.loop == 0) continue;
    per_event.push_back(static_cast<double>(t.loop) / static_cast<double>(t.events));
    double timed = 0.0;
    for (std::size_t k = 0; k < phase_count; ++k) {
      share[k].push_back(100.0 * static_cast<double>(t.phase[k]) / static_cast<double>(t.loop));
      timed += share[k].back();
    }
    share[phase_count].push_back(100.0 - timed);
  }
  if (per_event.empty()) return "";
  char row[256];
  static_assert(phase_count == 3, "the table's columns: pop, scan, queue update, rest");
  std::snprintf(row, sizeof row, "| %s | %.0f | %.1f%% | %.1f%% | %.1f%% | %.1f%% |\n", name, median(per_event),
                median(share[0]), median(share[1]), median(share[2]), median(share[3]));
  return row;
}

std::string shell(const char* command) {
  std::string out;
  if (FILE* f = popen(command, "r")) {
    char buffer[256];
    while (std::fgets(buffer, sizeof buffer, f)) out += buffer;
    pclose(f);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

void usage() {
  std::puts(
      "grainflow_bench [--quick] [--repeats R] [--only SUBSTRING] [--concurrent K]\n"
      "  (default) full benchmark, ~5 min: every system of issue 3, median of R = 3 runs,\n"
      "                then the HCS and shear targets as interleaved pairs with elastic\n"
      "  --quick       shorter runs, N = 1e6 skipped (~20 s)\n"
      "  --only S      only the systems whose name contains S\n"
      "  --unsorted    keep the prepared labels (default: relabel along a Morton curve first)\n"
      "  --relabel-every TAU  relabel every TAU collisions per particle (default 20; 0: only at t = 0)\n"
      "  --concurrent K  K independent simulations at once (one per core) against one alone:\n"
      "                whole-machine throughput and its ratio to one run\n"
      "  Prepared states are cached in $GRAINFLOW_BENCH_CACHE (default /tmp/grainflow_bench_cache).");
}

/// Collisions per measured run of s (0: skipped in this mode).
double collisions_per_run(const System& s, bool quick) { return quick ? s.collisions_quick : s.collisions_full; }

/// The elastic system at the same N and φ that an inelastic or sheared system is compared with.
const System* elastic_reference(const System& s) {
  for (const System& e : systems)
    if (e.kind == Kind::elastic && e.n == s.n && e.phi == s.phi) return &e;
  return nullptr;
}

/// The "within 20% of elastic at the same N" as a ratio measured in pairs: each repeat runs
/// the elastic reference and then the system, back to back, so that the machine's drift (up to 30%
/// within half an hour on this VM) cancels in each pair's ratio instead of entering the ratio of two
/// rows measured minutes apart. Prints the median ratio; false if a run failed.
bool print_interleaved_ratios(const std::string& only, bool quick, int repeats) {
  bool header = false, ok = true;
  for (const System& s : systems) {
    if (s.kind == Kind::elastic) continue;
    if (!only.empty() && std::string(s.name).find(only) == std::string::npos) continue;
    const System* e = elastic_reference(s);
    const double collisions = collisions_per_run(s, quick);
    if (e == nullptr || collisions <= 0 || !ensure_state(s) || !ensure_state(*e)) continue;
    if (!header) {
      std::printf("\nInterleaved against elastic at the same N (each repeat: elastic, then the system):\n\n");
      std::printf("| system | elastic collisions/s | system collisions/s | ratio (median of %d pairs) | "
                  "pairs min–max |\n",
                  repeats);
      std::printf("|---|---|---|---|---|\n");
      header = true;
    }
    std::vector<double> elastic, system, ratio;
    for (int r = 0; r < repeats; ++r) {
      const Measurement a = run_children(*e, collisions_per_run(*e, quick), 1).front();
      const Measurement b = run_children(s, collisions, 1).front();
      if (!a.ok || !b.ok) {
        std::printf("| %s | FAILED: %s |\n", s.name, a.ok ? b.message : a.message);
        ok = false;
        break;
      }
      elastic.push_back(a.collisions / a.seconds);
      system.push_back(b.collisions / b.seconds);
      ratio.push_back(system.back() / elastic.back());
    }
    if (ratio.size() != static_cast<std::size_t>(repeats)) continue;
    std::printf("| %s | %.3f M | %.3f M | **%+.1f%%** | %+.1f%% … %+.1f%% |\n", s.name, median(elastic) / 1e6,
                median(system) / 1e6, 100.0 * (median(ratio) - 1.0),
                100.0 * (*std::min_element(ratio.begin(), ratio.end()) - 1.0),
                100.0 * (*std::max_element(ratio.begin(), ratio.end()) - 1.0));
    std::fflush(stdout);
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int repeats = 3, concurrent = 0;
  std::string only;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--quick") quick = true;
    else if (arg == "--repeats" && a + 1 < argc) repeats = std::max(1, std::atoi(argv[++a]));
    else if (arg == "--only" && a + 1 < argc) only = argv[++a];
    else if (arg == "--unsorted") sort_spatially = false;
    else if (arg == "--relabel-every" && a + 1 < argc) {
      char* end = nullptr;
      relabel_every = std::strtod(argv[++a], &end);
      if (end == argv[a] || *end != '\0' || !(relabel_every >= 0.0) || relabel_every > 1e6) {
        std::fprintf(stderr, "grainflow_bench: --relabel-every takes collisions per particle in [0, 1e6] (0: only at t = 0), not '%s'\n", argv[a]);
        return 2;
      }
    } else if (arg == "--concurrent" && a + 1 < argc) concurrent = std::max(2, std::atoi(argv[++a]));
    else {
      usage();
      return arg == "--help" || arg == "-h" ? 0 : 2;
    }
  }
  std::printf("# grainflow engine benchmark (%s)\n\n", quick ? "quick" : "full");
  std::printf("- machine: %s, %s logical CPUs\n", shell("lscpu | sed -n 's/^Model name: *//p'").c_str(),
              shell("nproc").c_str());
  // "AMD EPYC" names several generations: this VM class has run on Zen 4 (family 25 model 17) and
  // Zen 3 (model 1), and the full runs of sessions 6 and 7 on them differed by 1.8× at N = 10^3 and
  // 3.2× at N = 10^5 (bench/RESULTS.md): a rate means little without the CPU it was measured on
  std::printf("- cpu: family %s model %s, %s MHz, L2 %s, L3 %s\n",
              shell("sed -n 's/^cpu family[[:space:]]*: //p' /proc/cpuinfo | head -1").c_str(),
              shell("sed -n 's/^model[[:space:]]*: //p' /proc/cpuinfo | head -1").c_str(),
              shell("sed -n 's/^cpu MHz[[:space:]]*: //p' /proc/cpuinfo | head -1").c_str(),
              shell("lscpu | sed -n 's/^L2 cache: *//p'").c_str(), shell("lscpu | sed -n 's/^L3 cache: *//p'").c_str());
  std::printf("- date: %s\n", shell("date -u '+%Y-%m-%d %H:%M UTC'").c_str());
  std::printf("- commit: %s%s\n", shell("git -C " GRAINFLOW_SOURCE_DIR " rev-parse --short HEAD 2>/dev/null").c_str(),
              shell("git -C " GRAINFLOW_SOURCE_DIR " status --porcelain --untracked-files=no 2>/dev/null").empty()
                  ? ""
                  : " (with uncommitted changes)");
  if (!sort_spatially)
    std::printf("- labels: as prepared (random), never relabelled\n");
  else if (relabel_every > 0.0)
    std::printf("- labels: Morton-sorted at t = 0 and every %g collisions per particle "
                "(spatial_order, Simulation::relabel_spatially)\n", relabel_every);
  else
    std::printf("- labels: Morton-sorted at t = 0 only (spatial_order)\n");
  std::printf("- build: %s\n", *GRAINFLOW_MARCH ? "-O3 -march=" GRAINFLOW_MARCH : "-O3, portable x86-64 (GRAINFLOW_ARCH=portable)");
  std::printf("- load average before the run: %s\n", shell("cut -d' ' -f1-3 /proc/loadavg").c_str());
  std::printf("- memory latency before the run (one dependent load in a block of): %s\n\n",
              memory_latency_line().c_str());
  std::fflush(stdout);

  bool failed = false;
  std::string phase_rows;  // -DGRAINFLOW_PHASE_CLOCK=ON: where each system's event loop spends its time
  if (concurrent == 0) {
    std::printf("| system | collisions/s (median of %d) | min–max | wall s (run) | set-up %% | peak RSS MiB | "
                "bytes/particle | events/collision | energy error | target | Smallenburg | DynamO |\n",
                repeats);
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  } else {
    std::printf("| system | one run: collisions/s | %d at once: machine collisions/s | ratio |\n", concurrent);
    std::printf("|---|---|---|---|\n");
  }
  std::fflush(stdout);
  for (const System& s : systems) {
    if (!only.empty() && std::string(s.name).find(only) == std::string::npos) continue;
    const double collisions = collisions_per_run(s, quick);
    if (collisions <= 0) continue;
    if (concurrent && s.n > 100000) continue;  // two N = 1e6 runs together exceed the time budget
    if (!ensure_state(s)) {
      std::printf("| %s | FAILED: could not prepare the state |\n", s.name);
      failed = true;
      continue;
    }
    if (concurrent == 0) {
      std::vector<double> rate, wall, setup, peak, bpp, events;
      std::vector<PhaseTally> tallies;
      double worst_energy = 0.0;
      std::string error;
      for (int r = 0; r < repeats; ++r) {
        const Measurement m = run_children(s, collisions, 1).front();
        if (!m.ok) {
          error = m.message;
          break;
        }
        rate.push_back(m.collisions / m.seconds);
        wall.push_back(m.seconds);
        setup.push_back(m.setup_seconds / m.seconds);
        peak.push_back(m.peak_kib / 1024.0);
        bpp.push_back((m.peak_kib - m.base_kib) * 1024.0 / static_cast<double>(s.n));
        events.push_back(m.events / m.collisions);
        tallies.push_back(m.phases);
        worst_energy = std::max(worst_energy, m.energy_error);
      }
      if (!error.empty()) {
        std::printf("| %s | FAILED: %s |\n", s.name, error.c_str());
        failed = true;
        continue;
      }
      const bool energy_checked = s.kind != Kind::shear;
      const bool energy_ok = !energy_checked || worst_energy < 1e-9;
      failed |= !energy_ok;
      char energy[64];
      if (energy_checked)
        std::snprintf(energy, sizeof energy, "%.1e%s", worst_energy, energy_ok ? "" : " FAIL (> 1e-9)");
      else
        std::snprintf(energy, sizeof energy, "(driven)");
      std::printf("| %s | **%.3f M** | %.3f–%.3f | %.2f | %.1f | %.0f | %.0f | %.2f | %s | %s | %s | %s |\n", s.name,
                  median(rate) / 1e6, *std::min_element(rate.begin(), rate.end()) / 1e6,
                  *std::max_element(rate.begin(), rate.end()) / 1e6, median(wall), 100.0 * median(setup),
                  median(peak), median(bpp), median(events), energy, s.target, s.smallenburg, s.dynamo);
      phase_rows += phase_row(s.name, tallies);
    } else {
      std::vector<double> one, machine;
      std::string error;
      for (int r = 0; r < repeats && error.empty(); ++r) {
        const Measurement a = run_children(s, collisions, 1).front();
        const std::vector<Measurement> many = run_children(s, collisions, concurrent);
        if (!a.ok || !many.front().ok) {
          error = a.ok ? many.front().message : a.message;
          break;
        }
        one.push_back(a.collisions / a.seconds);
        double first = many.front().start_clock, last = many.front().end_clock, total = 0.0;
        for (const Measurement& m : many) {
          first = std::min(first, m.start_clock);
          last = std::max(last, m.end_clock);
          total += m.collisions;
        }
        machine.push_back(total / (last - first));
      }
      if (!error.empty()) {
        std::printf("| %s | FAILED: %s |\n", s.name, error.c_str());
        failed = true;
        continue;
      }
      std::printf("| %s | %.3f M | %.3f M | **%.2f×** |\n", s.name, median(one) / 1e6, median(machine) / 1e6,
                  median(machine) / median(one));
    }
    std::fflush(stdout);
  }
  if (!phase_rows.empty()) {
    std::printf("\nPhases of the event loop (GRAINFLOW_PHASE_CLOCK; time-stamp-counter ticks, medians):\n\n"
                "| system | ticks/event | pop | scan | queue update | rest |\n|---|---|---|---|---|---|\n%s",
                phase_rows.c_str());
  }
  if (concurrent == 0) failed |= !print_interleaved_ratios(only, quick, repeats);
  std::printf("\n- load average after the run: %s\n", shell("cut -d' ' -f1-3 /proc/loadavg").c_str());
  std::printf("- memory latency after the run: %s\n", memory_latency_line().c_str());
  if (failed) {
    std::fprintf(stderr, "grainflow_bench: FAILED (see the table)\n");
    return 1;
  }
  return 0;
}
