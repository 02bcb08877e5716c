// Per-frame cost of particle snapshots: 100,000 random spheres at 1600×1200 rendered several
// times through one SnapshotRenderer (the frame-sequence path), for each impostor mapper.
// Prints the first frame (context, shaders, buffers) and the median of the later frames, the cost
// a movie pays per frame. Target (design): ≤ 0.5 s per frame after the first on llvmpipe.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "render/particle_renderer.h"

namespace {

grainflow::Frame random_frame(int n, double box, unsigned seed) {
  grainflow::Frame f;
  f.dimension = 3;
  f.box = {box, box, box};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> position(0.0, box);
  std::normal_distribution<double> velocity(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) f.positions.push_back(position(rng));
    for (int k = 0; k < 3; ++k) f.velocities.push_back(velocity(rng));
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace grainflow::render;
  const int particles = argc > 1 ? std::atoi(argv[1]) : 100000;
  const int frames = argc > 2 ? std::atoi(argv[2]) : 6;
  const GlBackend backend = argc > 3 ? parse_gl_backend(argv[3]) : GlBackend::osmesa;
  // Volume fraction 0.2: box edge from N π/6 σ³ = 0.2 L³.
  const double box = std::cbrt(particles * 3.14159265358979 / 6.0 / 0.2);
  const grainflow::Frame frame = random_frame(particles, box, 20240601u);
  std::vector<double> speed(frame.size());
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const double* v = &frame.velocities[3 * i];
    speed[i] = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  }
  std::printf("render_snapshot_bench: %d spheres, 1600x1200, %d frames, backend %s\n", particles, frames,
              to_string(backend));
  for (SphereImpostor impostor : {SphereImpostor::sphere_mapper, SphereImpostor::point_gaussian}) {
    const char* name = impostor == SphereImpostor::sphere_mapper ? "vtkOpenGLSphereMapper" : "vtkPointGaussianMapper";
    ParticleScene scene;
    scene.frame = &frame;
    scene.scalars = speed;
    scene.scalar_name = "speed |v|";
    scene.title = "benchmark";
    scene.impostor = impostor;
    SnapshotOutput output;
    output.width = 1600;
    output.height = 1200;
    output.backend = backend;
    std::vector<double> seconds;
    const auto start = std::chrono::steady_clock::now();
    SnapshotRenderer renderer(output);
    for (int i = 0; i < frames; ++i) {
      const auto t0 = i == 0 ? start : std::chrono::steady_clock::now();
      renderer.render(scene, std::string("render_bench_") + name + ".png");
      seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::vector<double> later(seconds.begin() + 1, seconds.end());
    std::sort(later.begin(), later.end());
    const double median = later.empty() ? 0.0 : later[later.size() / 2];
    std::printf("%-24s first frame %.3f s (incl. context), median after first %.3f s\n", name, seconds[0], median);
  }
  return 0;
}
