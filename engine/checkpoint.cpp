#include "engine/checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "engine/h5_file.h"

namespace grainflow {
namespace {

constexpr const char* group_name = "/checkpoint";
constexpr int format_version = 2;

/// fsync on a path (a file, or a directory to make a rename durable).
void sync_path(const std::string& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) {
    if (directory) return;  // some file systems refuse to open directories: the rename still happened
    throw CheckpointError("cannot reopen '" + path + "' to sync it: " + std::strerror(errno));
  }
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0 && !directory) throw CheckpointError("cannot sync '" + path + "': " + std::strerror(err));
}

void write_u64(hid_t g, const char* name, std::uint64_t v) { h5::write_int64_attribute(g, name, static_cast<std::int64_t>(v)); }

std::uint64_t read_u64(hid_t g, const char* name) {
  const std::int64_t v = h5::read_int64_attribute(g, name);
  if (v < 0) throw CheckpointError(std::string("attribute '") + name + "' is negative");
  return static_cast<std::uint64_t>(v);
}

}  // namespace

std::string checkpoint_path(const std::string& run_file) { return run_file + ".checkpoint"; }

void write_checkpoint(const std::string& path, const CheckpointState& s) {
  const std::string temporary = path + ".tmp";
  const std::size_t n = s.particles();
  const hsize_t d = static_cast<hsize_t>(s.dimension);
  try {
    h5::Handle file = h5::create_file(temporary);
    h5::Handle g = h5::create_group(file.id(), group_name);
    h5::write_int_attribute(g.id(), "format_version", format_version);
    h5::write_string_attribute(g.id(), "run_id", s.run_id);
    h5::write_int_attribute(g.id(), "dimension", s.dimension);
    h5::write_double_attribute(g.id(), "time", s.time);
    write_u64(g.id(), "collisions", s.counters.collisions);
    write_u64(g.id(), "events", s.counters.events);
    write_u64(g.id(), "elastic_by_tc", s.counters.elastic_by_tc);
    write_u64(g.id(), "wall_hits", s.counters.wall_hits);
    h5::write_double_attribute(g.id(), "energy_dissipated", s.counters.energy_dissipated);
    h5::write_double_attribute(g.id(), "shear_start_time", s.shear_start_time);
    h5::write_double_attribute(g.id(), "shear_start_offset", s.shear_start_offset);
    h5::write_double_attribute(g.id(), "shear_offset", s.shear_offset);
    write_u64(g.id(), "sample_index", s.sample_index);
    write_u64(g.id(), "snapshot_index", s.snapshot_index);
    write_u64(g.id(), "checkpoint_index", s.checkpoint_index);
    write_u64(g.id(), "rebuild_index", s.rebuild_index);
    write_u64(g.id(), "relabel_index", s.relabel_index);
    write_u64(g.id(), "last_sample_elastic_by_tc", s.last_sample_elastic_by_tc);
    write_u64(g.id(), "last_sample_collisions", s.last_sample_collisions);
    write_u64(g.id(), "samples_written", s.samples_written);
    write_u64(g.id(), "frames_written", s.frames_written);
    h5::write_string_dataset(g.id(), "config", s.config_ini);
    h5::write_string_dataset(g.id(), "wall_rng", s.wall_rng);
    h5::write_double_dataset(g.id(), "position", s.position, {n, d});
    h5::write_double_dataset(g.id(), "velocity", s.velocity, {n, d});
    h5::write_double_dataset(g.id(), "last_collision", s.last_collision, {n});
    std::vector<std::int64_t> counter(s.counter.begin(), s.counter.end());
    h5::write_int64_dataset(g.id(), "counter", counter, {n});
    const std::vector<std::int64_t> label(s.label.begin(), s.label.end());
    h5::write_int64_dataset(g.id(), "label", label, {n});
    if (H5Fflush(file.id(), H5F_SCOPE_GLOBAL) < 0) throw h5::Error("cannot flush '" + temporary + "'");
  } catch (const h5::Error& e) {
    std::remove(temporary.c_str());
    throw CheckpointError("cannot write checkpoint '" + temporary + "': " + e.what());
  }
  sync_path(temporary, false);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(temporary.c_str());
    throw CheckpointError("cannot rename '" + temporary + "' to '" + path + "': " + std::strerror(err));
  }
  const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
  sync_path(parent.string(), true);
}

CheckpointState read_checkpoint(const std::string& path) {
  CheckpointState s;
  try {
    h5::Handle file = h5::open_file_read(path);
    if (!h5::exists(file.id(), group_name))
      throw CheckpointError("'" + path + "' is an HDF5 file but not a grainflow checkpoint (no /checkpoint group)");
    h5::Handle g = h5::open_group(file.id(), group_name);
    const std::int64_t version = h5::read_int64_attribute(g.id(), "format_version");
    if (version != format_version)
      throw CheckpointError("'" + path + "' has checkpoint format " + std::to_string(version) + ", this grainflow reads " +
                            std::to_string(format_version));
    s.run_id = h5::read_string_attribute(g.id(), "run_id");
    const std::int64_t dim = h5::read_int64_attribute(g.id(), "dimension");
    if (dim != 2 && dim != 3) throw CheckpointError("'" + path + "': dimension " + std::to_string(dim) + " is not 2 or 3");
    s.dimension = static_cast<int>(dim);
    s.time = h5::read_double_attribute(g.id(), "time");
    s.counters.collisions = read_u64(g.id(), "collisions");
    s.counters.events = read_u64(g.id(), "events");
    s.counters.elastic_by_tc = read_u64(g.id(), "elastic_by_tc");
    s.counters.wall_hits = read_u64(g.id(), "wall_hits");
    s.counters.energy_dissipated = h5::read_double_attribute(g.id(), "energy_dissipated");
    s.shear_start_time = h5::read_double_attribute(g.id(), "shear_start_time");
    s.shear_start_offset = h5::read_double_attribute(g.id(), "shear_start_offset");
    s.shear_offset = h5::read_double_attribute(g.id(), "shear_offset");
    s.sample_index = read_u64(g.id(), "sample_index");
    s.snapshot_index = read_u64(g.id(), "snapshot_index");
    s.checkpoint_index = read_u64(g.id(), "checkpoint_index");
    s.rebuild_index = read_u64(g.id(), "rebuild_index");
    s.relabel_index = read_u64(g.id(), "relabel_index");
    s.last_sample_elastic_by_tc = read_u64(g.id(), "last_sample_elastic_by_tc");
    s.last_sample_collisions = read_u64(g.id(), "last_sample_collisions");
    s.samples_written = read_u64(g.id(), "samples_written");
    s.frames_written = read_u64(g.id(), "frames_written");
    s.config_ini = h5::read_string_dataset(g.id(), "config");
    s.wall_rng = h5::read_string_dataset(g.id(), "wall_rng");
    const auto shape = h5::dataset_shape(g.id(), "position");
    if (shape.size() != 2 || shape[1] != static_cast<hsize_t>(s.dimension) || shape[0] < 2)
      throw CheckpointError("'" + path + "': positions do not have the shape N × D");
    const std::size_t n = shape[0];
    s.position = h5::read_doubles(g.id(), "position");
    s.velocity = h5::read_doubles(g.id(), "velocity");
    s.last_collision = h5::read_doubles(g.id(), "last_collision");
    const auto counter = h5::read_int64s(g.id(), "counter");
    const auto label = h5::read_int64s(g.id(), "label");
    const std::size_t nd = n * static_cast<std::size_t>(s.dimension);
    if (s.velocity.size() != nd || s.last_collision.size() != n || counter.size() != n || label.size() != n)
      throw CheckpointError("'" + path + "': the particle datasets disagree on N");
    std::vector<bool> seen(n, false);
    s.label.reserve(n);
    for (std::int64_t l : label) {
      if (l < 0 || static_cast<std::size_t>(l) >= n || seen[static_cast<std::size_t>(l)])
        throw CheckpointError("'" + path + "': the particle labels are not a permutation of 0 … N − 1");
      seen[static_cast<std::size_t>(l)] = true;
      s.label.push_back(static_cast<std::uint32_t>(l));
    }
    s.counter.reserve(n);
    for (std::int64_t c : counter) {
      if (c < 0 || c > static_cast<std::int64_t>(UINT32_MAX)) throw CheckpointError("'" + path + "': a collision counter is out of range");
      s.counter.push_back(static_cast<std::uint32_t>(c));
    }
    for (double x : s.position)
      if (!std::isfinite(x)) throw CheckpointError("'" + path + "': a position is not finite");
    for (double x : s.velocity)
      if (!std::isfinite(x)) throw CheckpointError("'" + path + "': a velocity is not finite");
    if (!std::isfinite(s.time) || s.time < 0.0) throw CheckpointError("'" + path + "': the time is not finite and ≥ 0");
  } catch (const h5::Error& e) {
    throw CheckpointError("cannot read checkpoint '" + path + "': " + e.what());
  }
  return s;
}

}  // namespace grainflow
