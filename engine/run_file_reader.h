#pragma once
// Reads run files written by RunFileWriter (layout in run_file_schema.h): parameters, sampled
// observables and particle frames. Every failure (missing file, foreign or truncated HDF5, missing
// dataset, wrong shape, non-finite values) is a RunFileError with a message that says what is wrong.
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/config.h"
#include "engine/frame.h"
#include "engine/h5_file.h"

namespace grainflow {

class RunFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One sampled observable: time, step and the flattened values (rows × components).
struct ObservableSeries {
  std::vector<std::int64_t> step;
  std::vector<double> time;
  std::vector<double> value;
  std::size_t components = 1;
  std::size_t rows() const { return time.size(); }
  double at(std::size_t row, std::size_t component = 0) const { return value[row * components + component]; }
};

class RunFileReader {
 public:
  explicit RunFileReader(const std::string& path);

  const RunConfig& config() const { return config_; }
  const std::string& path() const { return path_; }
  std::string parameter(const std::string& name) const;
  bool has_observable(const std::string& name) const;
  ObservableSeries observable(const std::string& name) const;
  std::size_t frame_count() const { return frames_; }
  /// Particle frame k (0-based); throws RunFileError when k is out of range.
  Frame frame(std::size_t k) const;

 private:
  std::string path_;
  h5::Handle file_;
  RunConfig config_;
  std::size_t frames_ = 0;
  int dimension_ = 3;
  std::size_t particles_ = 0;
};

}  // namespace grainflow
