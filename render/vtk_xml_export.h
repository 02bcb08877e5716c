#pragma once
// Snapshots for ParaView and OVITO: VTK XML PolyData (.vtp) files tied into a time series by a
// .pvd collection. (VTKHDF would need VTK 9.3; Debian 12 ships 9.1.)
#include <string>
#include <utility>
#include <vector>

#include "engine/frame.h"

namespace grainflow::render {

/// A named per-particle scalar, e.g. {"density", values}.
struct NamedScalars {
  std::string name;
  std::vector<double> values;  ///< one per particle
};

/// Writes frame as PolyData: points (z = 0 in 2D), one vertex cell per particle, and point
/// arrays "velocity" (3 components, lab frame), "radius" (σ/2) and every scalar. Field data
/// carries time, collisions_per_particle, the box and the Lees–Edwards offset. Binary, appended,
/// zlib-compressed. Throws std::invalid_argument for an empty frame or a mismatched array and
/// std::runtime_error when the file cannot be written.
void write_vtp(const Frame& frame, const std::vector<NamedScalars>& scalars, const std::string& path);

/// Writes a ParaView collection listing (time, .vtp file name) pairs in order; file names are
/// written as given (relative to the .pvd's folder is what ParaView expects).
void write_pvd(const std::vector<std::pair<double, std::string>>& datasets, const std::string& path);

}  // namespace grainflow::render
