#pragma once
// Thin RAII layer over the HDF5 C API: handles, fixed-length string attributes, and extendable
// H5MD time-series elements (step, time, value with one row appended per sample).
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace grainflow::h5 {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Owns one hid_t and closes it with the right H5*close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer, const std::string& what);
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle();
  hid_t id() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

/// Silences HDF5's own error printing for the life of the object (we report errors ourselves).
class QuietErrors {
 public:
  QuietErrors();
  ~QuietErrors();

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

Handle create_file(const std::string& path);
Handle open_file_read(const std::string& path);
Handle open_file_write(const std::string& path);
Handle create_group(hid_t parent, const std::string& path);  ///< creates intermediate groups
Handle open_group(hid_t parent, const std::string& path);
bool exists(hid_t parent, const std::string& path);

void write_string_attribute(hid_t object, const std::string& name, const std::string& value);
void write_string_array_attribute(hid_t object, const std::string& name, const std::vector<std::string>& values);
void write_int_array_attribute(hid_t object, const std::string& name, const std::vector<int>& values);
void write_int_attribute(hid_t object, const std::string& name, int value);
void write_double_attribute(hid_t object, const std::string& name, double value);
void write_int64_attribute(hid_t object, const std::string& name, std::int64_t value);
std::string read_string_attribute(hid_t object, const std::string& name);
double read_double_attribute(hid_t object, const std::string& name);
std::int64_t read_int64_attribute(hid_t object, const std::string& name);

void write_string_dataset(hid_t parent, const std::string& name, const std::string& value);
std::string read_string_dataset(hid_t parent, const std::string& name);
void write_double_dataset(hid_t parent, const std::string& name, const std::vector<double>& values,
                          const std::vector<hsize_t>& shape, const std::string& unit = "");
void write_int64_dataset(hid_t parent, const std::string& name, const std::vector<std::int64_t>& values,
                         const std::vector<hsize_t>& shape);

/// Shape of a dataset; throws if it does not exist.
std::vector<hsize_t> dataset_shape(hid_t parent, const std::string& name);
/// Reads a whole double dataset (row-major).
std::vector<double> read_doubles(hid_t parent, const std::string& name);
std::vector<std::int64_t> read_int64s(hid_t parent, const std::string& name);
/// Reads row `row` of a dataset whose first dimension indexes frames.
std::vector<double> read_double_row(hid_t parent, const std::string& name, hsize_t row);

/// One H5MD time-dependent element: `step` (int64), `time` (double) and `value` (double,
/// frames × shape). Elements sampled together share (hard-link) the step and time datasets.
class TimeSeries {
 public:
  TimeSeries() = default;
  /// Creates the element group at `path`. With `shared` set, its step/time are hard links to those
  /// of `shared`, and append() must then be given the same step/time as `shared` (not re-written).
  TimeSeries(hid_t file, const std::string& path, const std::vector<hsize_t>& shape, const std::string& unit,
             bool compress, const TimeSeries* shared = nullptr);
  /// Reopens the existing element at `path` (written by the constructor above) for appending;
  /// `owns_clock` false when its step/time are hard links to another element's.
  static TimeSeries reopen(hid_t file, const std::string& path, const std::vector<hsize_t>& shape, bool owns_clock);
  /// Appends one row; `values` has the product of `shape` entries.
  void append(std::int64_t step, double time, const double* values);
  /// Shrinks the element to its first `rows` rows (rows written later are discarded; resume).
  /// Throws if it holds fewer.
  void truncate(hsize_t rows);
  hsize_t rows() const { return rows_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<hsize_t> shape_;
  Handle group_, step_, time_, value_;
  bool owns_clock_ = true;
  hsize_t rows_ = 0;
};

}  // namespace grainflow::h5
