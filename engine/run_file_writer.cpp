#include "engine/run_file_writer.h"

#include "engine/run_file_schema.h"

namespace grainflow {

RunFileWriter::RunFileWriter(const std::string& path, const RunConfig& config, const Frame& layout,
                             const std::map<std::string, std::string>& extra_parameters)
    : file_(h5::create_file(path)), dimension_(layout.dimension), particles_(layout.size()), geometry_(layout.geometry) {
  {
    h5::Handle h5md = h5::create_group(file_.id(), run_file::h5md_group);
    h5::write_int_array_attribute(h5md.id(), "version", {1, 1});
    h5::Handle author = h5::create_group(h5md.id(), "author");
    h5::write_string_attribute(author.id(), "name", "grainflow user");
    h5::Handle creator = h5::create_group(h5md.id(), "creator");
    h5::write_string_attribute(creator.id(), "name", "grainflow");
    h5::write_string_attribute(creator.id(), "version", GRAINFLOW_VERSION);
  }
  {
    h5::Handle params = h5::create_group(file_.id(), run_file::parameters_group);
    h5::write_string_dataset(file_.id(), run_file::parameters_config, config.to_ini());
    h5::write_string_dataset(file_.id(), run_file::parameters_version, GRAINFLOW_VERSION);
    for (const auto& [key, value] : config.resolved) h5::write_string_attribute(params.id(), key, value);
    for (const auto& [key, value] : extra_parameters) h5::write_string_attribute(params.id(), key, value);
    h5::Handle units = h5::create_group(params.id(), "units");
    const std::string reference = config.geometry == Geometry::conduction
                                      ? "T_ref = conduction.cold_temperature"
                                      : "T_ref = system.initial_temperature";
    h5::write_string_attribute(units.id(), "energy", reference + " (k_B = 1)");
    h5::write_string_attribute(units.id(), "length", "sigma = particle diameter");
    h5::write_string_attribute(units.id(), "mass", "m = particle mass");
    h5::write_string_attribute(units.id(), "time", run_file::time_unit);
  }
  {
    h5::Handle box = h5::create_group(file_.id(), run_file::box_group);
    h5::write_int_attribute(box.id(), "dimension", dimension_);
    std::vector<std::string> boundary(static_cast<std::size_t>(dimension_), "periodic");
    if (geometry_ == FrameGeometry::walls_x) boundary[0] = "none";
    h5::write_string_array_attribute(box.id(), "boundary", boundary);
  }
  h5::create_group(file_.id(), run_file::observables_group);
  const hsize_t n = particles_, d = static_cast<hsize_t>(dimension_);
  position_ = std::make_unique<h5::TimeSeries>(file_.id(), run_file::position, std::vector<hsize_t>{n, d},
                                               run_file::length_unit, true);
  velocity_ = std::make_unique<h5::TimeSeries>(file_.id(), run_file::velocity, std::vector<hsize_t>{n, d},
                                               run_file::velocity_unit, true, position_.get());
  edges_ = std::make_unique<h5::TimeSeries>(file_.id(), run_file::box_edges, std::vector<hsize_t>{d, d},
                                            run_file::length_unit, false, position_.get());
  // The particle elements hold reduced numbers (lengths in σ, times in σ√(m/T_ref)). MDAnalysis's
  // H5MD reader rejects any `unit` string it does not know, even with convert_units=False, so these
  // elements carry their unit as `reduced_unit` (H5MD makes `unit` optional); observables keep `unit`.
  for (const std::string& dataset : {std::string(run_file::position) + "/value", std::string(run_file::position) + "/time",
                                     std::string(run_file::velocity) + "/value", std::string(run_file::box_edges) + "/value"})
    if (H5Arename_by_name(file_.id(), dataset.c_str(), "unit", run_file::particle_unit_attribute, H5P_DEFAULT) < 0)
      throw h5::Error("HDF5: cannot label the unit of " + dataset);
  if (geometry_ == FrameGeometry::lees_edwards) {
    offset_ = std::make_unique<h5::TimeSeries>(file_.id(), std::string(run_file::lees_edwards_group) + "/offset",
                                               std::vector<hsize_t>{}, run_file::length_unit, false, position_.get());
    h5::Handle le = h5::open_group(file_.id(), run_file::lees_edwards_group);
    h5::write_int_attribute(le.id(), "direction", 0);
    h5::write_int_attribute(le.id(), "normal", 1);
    h5::write_double_attribute(le.id(), "shear_rate", layout.shear_rate);
    h5::write_string_attribute(le.id(), "velocity_frame",
                               "lab: u_x = shear_rate * (y - L_y/2); images above y = L_y shifted by +offset along x");
  }
}

RunFileWriter::RunFileWriter(const std::string& path, const Frame& layout, Rows rows)
    : file_(h5::open_file_write(path)), dimension_(layout.dimension), particles_(layout.size()),
      geometry_(layout.geometry), resuming_(true), resume_samples_(rows.samples) {
  const hsize_t n = particles_, d = static_cast<hsize_t>(dimension_);
  auto reopen = [&](const std::string& p, std::vector<hsize_t> shape, bool owns_clock) {
    auto t = std::make_unique<h5::TimeSeries>(h5::TimeSeries::reopen(file_.id(), p, shape, owns_clock));
    t->truncate(rows.frames);
    return t;
  };
  position_ = reopen(run_file::position, {n, d}, true);
  velocity_ = reopen(run_file::velocity, {n, d}, false);
  edges_ = reopen(run_file::box_edges, {d, d}, false);
  if (geometry_ == FrameGeometry::lees_edwards)
    offset_ = reopen(std::string(run_file::lees_edwards_group) + "/offset", {}, false);
}

void RunFileWriter::declare_observable(const std::string& name, const std::vector<hsize_t>& shape,
                                       const std::string& unit) {
  if (resuming_) {
    auto t = std::make_unique<h5::TimeSeries>(
        h5::TimeSeries::reopen(file_.id(), run_file::observable_path(name), shape, order_.empty()));
    t->truncate(resume_samples_);
    observables_[name] = std::move(t);
    order_.push_back(name);
    return;
  }
  const h5::TimeSeries* clock = order_.empty() ? nullptr : observables_.at(order_.front()).get();
  observables_[name] =
      std::make_unique<h5::TimeSeries>(file_.id(), run_file::observable_path(name), shape, unit, false, clock);
  order_.push_back(name);
}

void RunFileWriter::append_observables(std::int64_t step, double time,
                                       const std::map<std::string, std::vector<double>>& values) {
  for (const std::string& name : order_) {  // the clock owner first
    const auto it = values.find(name);
    if (it == values.end()) throw std::logic_error("observable " + name + " missing from a sample");
    observables_.at(name)->append(step, time, it->second.data());
  }
}

void RunFileWriter::append_frame(std::int64_t step, const Frame& frame) {
  position_->append(step, frame.time, frame.positions.data());
  velocity_->append(step, frame.time, frame.velocities.data());
  const std::size_t d = static_cast<std::size_t>(dimension_);
  std::vector<double> edges(d * d, 0.0);
  for (std::size_t k = 0; k < d; ++k) edges[k * d + k] = frame.box[k];
  if (geometry_ == FrameGeometry::lees_edwards) edges[1 * d + 0] = frame.shear_offset;  // edge vector (δ, L_y, 0)
  edges_->append(step, frame.time, edges.data());
  if (offset_) offset_->append(step, frame.time, &frame.shear_offset);
}

void RunFileWriter::write_parameter(const std::string& name, const std::string& value) {
  h5::Handle params = h5::open_group(file_.id(), run_file::parameters_group);
  h5::write_string_attribute(params.id(), name, value);
}

void RunFileWriter::flush() { H5Fflush(file_.id(), H5F_SCOPE_GLOBAL); }

}  // namespace grainflow
