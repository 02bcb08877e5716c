#pragma once
// Writes a run file in H5MD 1.1 (layout in run_file_schema.h): header, parameters, particle
// frames and sampled observables. The file is flushed after every sample so that a run killed at
// any moment leaves a readable file holding every completed sample.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/config.h"
#include "engine/frame.h"
#include "engine/h5_file.h"

namespace grainflow {

class RunFileWriter {
 public:
  /// Creates (truncates) the file and writes /h5md, /parameters and the /particles/all/box group.
  RunFileWriter(const std::string& path, const RunConfig& config, const Frame& layout,
                const std::map<std::string, std::string>& extra_parameters);

  /// Row counts of a run file at a checkpoint (resume).
  struct Rows {
    hsize_t samples = 0;  ///< rows of every observable
    hsize_t frames = 0;   ///< particle frames
  };
  /// Reopens a run file written by this class for a resumed run: every time series is shrunk back
  /// to `rows` (rows written after the checkpoint are discarded), observables are re-declared with
  /// declare_observable, which then opens and shrinks the existing ones. Throws h5::Error if the
  /// file does not have the layout `layout` implies or holds fewer rows.
  RunFileWriter(const std::string& path, const Frame& layout, Rows rows);

  /// Declares an observable (before the first append_observables): `shape` {} scalar, {D} vector, {D, D} tensor.
  void declare_observable(const std::string& name, const std::vector<hsize_t>& shape, const std::string& unit);
  /// Appends one sample of every declared observable (all share one step/time clock).
  void append_observables(std::int64_t step, double time, const std::map<std::string, std::vector<double>>& values);
  /// Appends a particle frame: positions, velocities, box edges (and the Lees–Edwards offset).
  void append_frame(std::int64_t step, const Frame& frame);
  void write_parameter(const std::string& name, const std::string& value);
  void flush();
  hid_t file() const { return file_.id(); }

 private:
  h5::Handle file_;
  int dimension_;
  std::size_t particles_;
  FrameGeometry geometry_;
  std::vector<std::string> order_;
  std::map<std::string, std::unique_ptr<h5::TimeSeries>> observables_;
  std::unique_ptr<h5::TimeSeries> position_, velocity_, edges_, offset_;
  bool resuming_ = false;
  hsize_t resume_samples_ = 0;
};

}  // namespace grainflow
