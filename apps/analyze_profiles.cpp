#include "apps/analyze_profiles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/profiles.h"
#include "analysis/statistics.h"
#include "engine/h5_file.h"
#include "engine/run_file_schema.h"

namespace grainflow::cli {
namespace {

/// Names of the links directly under `group`.
std::vector<std::string> children(hid_t group) {
  H5G_info_t info;
  if (H5Gget_info(group, &info) < 0) throw h5::Error("cannot list " + std::string(strips_group));
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t size = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (size <= 0) continue;
    std::string name(static_cast<std::size_t>(size) + 1, '\0');
    H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(size));
    names.push_back(name);
  }
  return names;
}

/// Steady-part start of a series by MSER-5, leaving at least 2 × blocks samples.
std::size_t steady_start(const std::vector<double>& series, std::size_t blocks) {
  if (series.size() < 2 * blocks) throw std::invalid_argument("too few samples for " + std::to_string(blocks) + " blocks");
  std::size_t start = series.size() >= 2 * analysis::mser_batch_size ? analysis::mser_transient_end(series).truncation_index : 0;
  return std::min(start, series.size() - 2 * blocks);
}

}  // namespace

ProfileAnalysis analyze_profiles(const RunFileReader& run, std::size_t block_count) {
  const RunConfig& c = run.config();
  if (c.geometry != Geometry::conduction)
    throw std::invalid_argument("profiles needs a conduction run; '" + run.path() + "' is a " + to_string(c.geometry) +
                                " run");
  ProfileAnalysis a;
  Summary& s = a.summary;
  s.add("dimension", c.dimension, "1", "D");
  s.add("packing_fraction", c.packing_fraction, "1", "mean phi");
  s.add("cold_temperature", c.cold_temperature, run_file::energy_unit, "T_c at x = 0");
  s.add("hot_temperature", c.hot_temperature, run_file::energy_unit, "T_h at x = L_x");
  s.add("external_force", c.external_force, "T_ref/sigma", "F_x per particle");

  if (run.has_observable("wall_heat_flux")) {
    const ObservableSeries q = run.observable("wall_heat_flux");
    if (q.components == 2 && q.rows() > 2 * block_count + 1) {
      std::vector<double> cold, hot;
      for (std::size_t r = 1; r < q.rows(); ++r) {  // row 0 closes an empty interval
        cold.push_back(q.at(r, 0));
        hot.push_back(q.at(r, 1));
      }
      const std::size_t start = steady_start(cold, block_count);
      const auto avg = [&](const std::vector<double>& v) {
        return analysis::block_average(std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(start), v.end()),
                                       block_count);
      };
      const auto bc = avg(cold), bh = avg(hot);
      const std::string unit = "T_ref/(sigma^(D-1)*sigma*sqrt(m/T_ref))";
      s.add("wall_heat_flux_cold_mean", bc.mean, unit, "heat flux through the wall at x = 0, steady block average");
      s.add("wall_heat_flux_cold_error", bc.standard_error, unit, "");
      s.add("wall_heat_flux_hot_mean", bh.mean, unit, "heat flux through the wall at x = L_x");
      s.add("wall_heat_flux_hot_error", bh.standard_error, unit, "");
      s.add("wall_flux_steady_from_row", static_cast<double>(start + 1), "1", "first sample averaged (MSER-5)");
    }
  }

  h5::QuietErrors quiet;
  h5::Handle file;
  try {
    file = h5::open_file_read(run.path());
  } catch (const h5::Error& e) {
    throw RunFileError(e.what());
  }
  a.has_strips = h5::exists(file.id(), strips_group);
  s.add("has_strip_profiles", a.has_strips ? 1.0 : 0.0, "1", std::string("1 if the run file has ") + strips_group);
  if (!a.has_strips) {
    a.notes.push_back("this run file has no strip profiles (" + std::string(strips_group) +
                      " is missing): only the wall heat fluxes are reported");
    return a;
  }
  try {
    h5::Handle group = h5::open_group(file.id(), strips_group);
    std::size_t strips = 0;
    struct Element {
      std::string name;
      std::size_t components;
      std::vector<double> mean, error;  // strip-major × components
      std::string unit;
    };
    std::vector<Element> elements;
    for (const std::string& name : children(group.id())) {
      const std::string value = std::string(strips_group) + "/" + name + "/value";
      if (!h5::exists(file.id(), value)) continue;
      const auto shape = h5::dataset_shape(file.id(), value);
      if (shape.size() < 2 || shape[0] < 1) continue;
      const std::size_t rows = shape[0], count = shape[1];
      const std::size_t comps = shape.size() > 2 ? shape[2] : 1;
      if (strips == 0) strips = count;
      if (count != strips) {
        a.notes.push_back("strip element " + name + " has " + std::to_string(count) + " strips, not " +
                          std::to_string(strips) + ": skipped");
        continue;
      }
      const std::vector<double> v = h5::read_doubles(file.id(), value);
      std::vector<double> strip_mean(rows, 0.0);
      for (std::size_t r = 0; r < rows; ++r)
        for (std::size_t k = 0; k < count; ++k) strip_mean[r] += v[(r * count + k) * comps] / static_cast<double>(count);
      const std::size_t start = steady_start(strip_mean, block_count);
      Element e{name, comps, std::vector<double>(count * comps), std::vector<double>(count * comps), ""};
      for (std::size_t k = 0; k < count; ++k)
        for (std::size_t m = 0; m < comps; ++m) {
          std::vector<double> series;
          for (std::size_t r = start; r < rows; ++r) series.push_back(v[(r * count + k) * comps + m]);
          const auto b = analysis::block_average(series, block_count);
          e.mean[k * comps + m] = b.mean;
          e.error[k * comps + m] = b.standard_error;
        }
      h5::Handle set(H5Dopen2(file.id(), value.c_str(), H5P_DEFAULT), H5Dclose, "open " + value);
      if (H5Aexists(set.id(), "unit") > 0) e.unit = h5::read_string_attribute(set.id(), "unit");
      elements.push_back(std::move(e));
    }
    if (elements.empty() || strips == 0) {
      a.has_strips = false;
      a.notes.push_back(std::string(strips_group) + " holds no readable strip elements");
      return a;
    }
    double length = 0.0;
    try {
      length = std::stod(run.parameter("box.x"));
    } catch (const std::exception&) {
      length = static_cast<double>(strips);  // no box recorded: strip index as position
    }
    Table& t = a.profiles;
    t.add_column("strip", "1", "strip index from the cold wall");
    t.add_column("x", "sigma", "strip centre");
    for (const Element& e : elements)
      for (std::size_t m = 0; m < e.components; ++m) {
        const std::string base = e.components > 1 ? e.name + "_" + std::to_string(m) : e.name;
        t.add_column(base, e.unit.empty() ? "see run file" : e.unit, "time average over the steady part");
        t.add_column(base + "_error", e.unit.empty() ? "see run file" : e.unit, "block-average standard error");
      }
    const Element* density = nullptr;
    for (const Element& e : elements)
      if (e.name == "number_density" || e.name == "density") density = &e;
    std::vector<double> x(strips);
    for (std::size_t k = 0; k < strips; ++k) x[k] = (static_cast<double>(k) + 0.5) * length / static_cast<double>(strips);
    std::vector<bool> bulk;
    if (density) {
      t.add_column("bulk", "1", "1 outside the Knudsen layers (2.5 local mean free paths from each wall)");
      bool positive = true;
      for (std::size_t k = 0; k < strips; ++k) positive = positive && density->mean[k * density->components] > 0.0;
      if (positive) {
        std::vector<double> nd(strips);
        for (std::size_t k = 0; k < strips; ++k) nd[k] = density->mean[k * density->components];
        bulk = analysis::knudsen_bulk_mask(x, analysis::local_mean_free_path(c.dimension, nd), 0.0, length);
      }
    }
    for (std::size_t k = 0; k < strips; ++k) {
      std::vector<double> row{static_cast<double>(k), x[k]};
      for (const Element& e : elements)
        for (std::size_t m = 0; m < e.components; ++m) {
          row.push_back(e.mean[k * e.components + m]);
          row.push_back(e.error[k * e.components + m]);
        }
      if (density) row.push_back(bulk.empty() ? std::numeric_limits<double>::quiet_NaN() : (bulk[k] ? 1.0 : 0.0));
      t.add_row(row);
    }
    s.add("strips", static_cast<double>(strips), "1", "strips between the walls");
  } catch (const h5::Error& e) {
    throw RunFileError("'" + run.path() + "': " + strips_group + ": " + e.what());
  }
  return a;
}

}  // namespace grainflow::cli
