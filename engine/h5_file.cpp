#include "engine/h5_file.h"

#include <algorithm>
#include <cstring>
#include <numeric>

#include "engine/run_file_schema.h"

namespace grainflow::h5 {

namespace {
/// Upper bound on the values one read may return (2^31 doubles = 16 GiB): a damaged header must not
/// make a reader allocate by its word.
constexpr hsize_t max_elements = hsize_t{1} << 31;

/// A stored number type must be one of the standard IEEE floats / two's-complement integers:
/// libhdf5 1.10.8 converts a damaged float layout (say, an exponent field at bit 63) by writing
/// past its buffers, so such a type is refused before any data is read (found by fuzzing).
bool is_standard_number_type(hid_t type) {
  static const hid_t standard[] = {H5T_IEEE_F64LE, H5T_IEEE_F64BE, H5T_IEEE_F32LE, H5T_IEEE_F32BE,
                                   H5T_STD_I64LE,  H5T_STD_I64BE,  H5T_STD_I32LE,  H5T_STD_I32BE,
                                   H5T_STD_U64LE,  H5T_STD_U64BE,  H5T_STD_U32LE,  H5T_STD_U32BE};
  for (hid_t t : standard)
    if (H5Tequal(type, t) > 0) return true;
  return false;
}
}  // namespace

Handle::Handle(hid_t id, Closer closer, const std::string& what) : id_(id), closer_(closer) {
  if (id_ < 0) throw Error("HDF5: cannot " + what);
}

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    if (id_ >= 0 && closer_) closer_(id_);
    id_ = o.id_;
    closer_ = o.closer_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

Handle::~Handle() {
  if (id_ >= 0 && closer_) closer_(id_);
}

QuietErrors::QuietErrors() {
  H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}
QuietErrors::~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

Handle create_file(const std::string& path) {
  QuietErrors quiet;
  return Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                "create '" + path + "' (is the directory writable?)");
}

Handle open_file_read(const std::string& path) {
  QuietErrors quiet;
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw Error("'" + path + "' is not a readable HDF5 file (missing, empty, truncated or another format)");
  // A reader takes no lock, so that a run can be read while its process writes it (the writer
  // flushes after every sample; `analyze` then sees the samples so far). HDF5's lock would refuse it.
  Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "create file access list");
  if (H5Pset_file_locking(access.id(), false, true) < 0) throw Error("cannot switch off file locking");
  return Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.id()), H5Fclose,
                "open '" + path + "' (truncated or damaged, or caught in the middle of a write: try again)");
}

Handle open_file_write(const std::string& path) {
  QuietErrors quiet;
  if (H5Fis_hdf5(path.c_str()) <= 0) throw Error("'" + path + "' is not a readable HDF5 file");
  return Handle(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "open '" + path + "' for writing (is it open in another program? HDF5 locks open files)");
}

Handle create_group(hid_t parent, const std::string& path) {
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "make a property list");
  H5Pset_create_intermediate_group(lcpl.id(), 1);
  return Handle(H5Gcreate2(parent, path.c_str(), lcpl.id(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                "create group " + path);
}

Handle open_group(hid_t parent, const std::string& path) {
  QuietErrors quiet;
  return Handle(H5Gopen2(parent, path.c_str(), H5P_DEFAULT), H5Gclose, "open group " + path);
}

bool exists(hid_t parent, const std::string& path) {
  QuietErrors quiet;
  // Check each component, since H5Lexists fails (rather than answering no) past a missing link.
  std::string partial;
  std::size_t start = path[0] == '/' ? 1 : 0;
  if (start == 1) partial = "/";
  while (start <= path.size()) {
    const std::size_t slash = path.find('/', start);
    const std::string part = path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (!part.empty()) {
      partial += (partial.empty() || partial.back() == '/' ? "" : "/") + part;
      if (H5Lexists(parent, partial.c_str(), H5P_DEFAULT) <= 0) return false;
    }
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return true;
}

namespace {

Handle string_type(std::size_t length) {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose, "copy string type");
  H5Tset_size(t.id(), std::max<std::size_t>(length, 1));
  H5Tset_strpad(t.id(), H5T_STR_NULLTERM);
  H5Tset_cset(t.id(), H5T_CSET_UTF8);
  return t;
}

void replace_attribute(hid_t object, const std::string& name) {
  if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
}

}  // namespace

void write_string_attribute(hid_t object, const std::string& name, const std::string& value) {
  replace_attribute(object, name);
  Handle type = string_type(value.size() + 1);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "make dataspace");
  Handle attr(H5Acreate2(object, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              "create attribute " + name);
  if (H5Awrite(attr.id(), type.id(), value.c_str()) < 0) throw Error("HDF5: cannot write attribute " + name);
}

void write_string_array_attribute(hid_t object, const std::string& name, const std::vector<std::string>& values) {
  replace_attribute(object, name);
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size() + 1);
  std::vector<char> buffer(width * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i) std::copy(values[i].begin(), values[i].end(), buffer.begin() + i * width);
  Handle type = string_type(width);
  const hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "make dataspace");
  Handle attr(H5Acreate2(object, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              "create attribute " + name);
  if (H5Awrite(attr.id(), type.id(), buffer.data()) < 0) throw Error("HDF5: cannot write attribute " + name);
}

void write_int_array_attribute(hid_t object, const std::string& name, const std::vector<int>& values) {
  replace_attribute(object, name);
  const hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "make dataspace");
  Handle attr(H5Acreate2(object, name.c_str(), H5T_STD_I32LE, space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              "create attribute " + name);
  H5Awrite(attr.id(), H5T_NATIVE_INT, values.data());
}

void write_int_attribute(hid_t object, const std::string& name, int value) {
  replace_attribute(object, name);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "make dataspace");
  Handle attr(H5Acreate2(object, name.c_str(), H5T_STD_I32LE, space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              "create attribute " + name);
  H5Awrite(attr.id(), H5T_NATIVE_INT, &value);
}

void write_double_attribute(hid_t object, const std::string& name, double value) {
  replace_attribute(object, name);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "make dataspace");
  Handle attr(H5Acreate2(object, name.c_str(), H5T_IEEE_F64LE, space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              "create attribute " + name);
  H5Awrite(attr.id(), H5T_NATIVE_DOUBLE, &value);
}

void write_int64_attribute(hid_t object, const std::string& name, std::int64_t value) {
  replace_attribute(object, name);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "make dataspace");
  Handle attr(H5Acreate2(object, name.c_str(), H5T_STD_I64LE, space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              "create attribute " + name);
  if (H5Awrite(attr.id(), H5T_NATIVE_INT64, &value) < 0) throw Error("HDF5: cannot write attribute " + name);
}

namespace {
/// Reads a scalar numeric attribute of class `expected`, converted to `memtype`.
template <class T>
T read_scalar_attribute(hid_t object, const std::string& name, hid_t memtype, H5T_class_t expected) {
  QuietErrors quiet;
  if (H5Aexists(object, name.c_str()) <= 0) throw Error("attribute '" + name + "' is missing");
  Handle attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose, "open attribute " + name);
  Handle type(H5Aget_type(attr.id()), H5Tclose, "get type");
  Handle space(H5Aget_space(attr.id()), H5Sclose, "get dataspace");
  if (H5Tget_class(type.id()) != expected || H5Sget_simple_extent_npoints(space.id()) != 1)
    throw Error("attribute '" + name + "' is not a scalar of the expected type");
  T value{};
  if (H5Aread(attr.id(), memtype, &value) < 0) throw Error("cannot read attribute " + name);
  return value;
}
}  // namespace

double read_double_attribute(hid_t object, const std::string& name) {
  return read_scalar_attribute<double>(object, name, H5T_NATIVE_DOUBLE, H5T_FLOAT);
}
std::int64_t read_int64_attribute(hid_t object, const std::string& name) {
  return read_scalar_attribute<std::int64_t>(object, name, H5T_NATIVE_INT64, H5T_INTEGER);
}

std::string read_string_attribute(hid_t object, const std::string& name) {
  QuietErrors quiet;
  if (H5Aexists(object, name.c_str()) <= 0) throw Error("attribute '" + name + "' is missing");
  Handle attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose, "open attribute " + name);
  Handle type(H5Aget_type(attr.id()), H5Tclose, "get type");
  if (H5Tget_class(type.id()) != H5T_STRING || H5Tis_variable_str(type.id()) > 0)
    throw Error("attribute '" + name + "' is not a fixed-length string");
  const std::size_t size = H5Tget_size(type.id());
  std::string out(size, '\0');
  if (H5Aread(attr.id(), type.id(), out.data()) < 0) throw Error("cannot read attribute " + name);
  out.resize(std::strlen(out.c_str()));
  return out;
}

void write_string_dataset(hid_t parent, const std::string& name, const std::string& value) {
  Handle type = string_type(value.size() + 1);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "make dataspace");
  Handle set(H5Dcreate2(parent, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
             "create dataset " + name);
  if (H5Dwrite(set.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, value.c_str()) < 0)
    throw Error("cannot write dataset " + name);
}

std::string read_string_dataset(hid_t parent, const std::string& name) {
  QuietErrors quiet;
  if (!exists(parent, name)) throw Error("dataset '" + name + "' is missing");
  Handle set(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + name);
  Handle type(H5Dget_type(set.id()), H5Tclose, "get type");
  if (H5Tget_class(type.id()) != H5T_STRING || H5Tis_variable_str(type.id()) > 0)
    throw Error("dataset '" + name + "' is not a fixed-length string");
  Handle space(H5Dget_space(set.id()), H5Sclose, "get dataspace");
  if (H5Sget_simple_extent_npoints(space.id()) != 1) throw Error("dataset '" + name + "' is not a scalar string");
  std::string out(H5Tget_size(type.id()), '\0');
  if (H5Dread(set.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    throw Error("cannot read dataset " + name);
  out.resize(std::strlen(out.c_str()));
  return out;
}

void write_double_dataset(hid_t parent, const std::string& name, const std::vector<double>& values,
                          const std::vector<hsize_t>& shape, const std::string& unit) {
  Handle space(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), H5Sclose, "make dataspace");
  Handle set(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose, "create dataset " + name);
  if (H5Dwrite(set.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    throw Error("cannot write dataset " + name);
  if (!unit.empty()) write_string_attribute(set.id(), "unit", unit);
}

void write_int64_dataset(hid_t parent, const std::string& name, const std::vector<std::int64_t>& values,
                         const std::vector<hsize_t>& shape) {
  Handle space(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), H5Sclose, "make dataspace");
  Handle set(H5Dcreate2(parent, name.c_str(), H5T_STD_I64LE, space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose, "create dataset " + name);
  if (H5Dwrite(set.id(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    throw Error("cannot write dataset " + name);
}

std::vector<hsize_t> dataset_shape(hid_t parent, const std::string& name) {
  QuietErrors quiet;
  if (!exists(parent, name)) throw Error("dataset '" + name + "' is missing");
  Handle set(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + name);
  Handle space(H5Dget_space(set.id()), H5Sclose, "get dataspace");
  const int rank = H5Sget_simple_extent_ndims(space.id());
  if (rank < 0) throw Error("dataset '" + name + "' has no simple shape");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  return dims;
}

namespace {
template <class T>
std::vector<T> read_all(hid_t parent, const std::string& name, hid_t memtype, H5T_class_t expected) {
  QuietErrors quiet;
  const auto dims = dataset_shape(parent, name);
  Handle set(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + name);
  Handle type(H5Dget_type(set.id()), H5Tclose, "get type");
  if (H5Tget_class(type.id()) != expected) throw Error("dataset '" + name + "' has the wrong element type");
  if (!is_standard_number_type(type.id()))
    throw Error("dataset '" + name + "' has a non-standard number layout (file damaged?)");
  const hsize_t count = std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<hsize_t>());
  if (count > max_elements) throw Error("dataset '" + name + "' claims " + std::to_string(count) + " values (damaged?)");
  std::vector<T> out(count);
  if (count > 0 && H5Dread(set.id(), memtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    throw Error("cannot read dataset '" + name + "' (file damaged or truncated?)");
  return out;
}
}  // namespace

std::vector<double> read_doubles(hid_t parent, const std::string& name) {
  return read_all<double>(parent, name, H5T_NATIVE_DOUBLE, H5T_FLOAT);
}
std::vector<std::int64_t> read_int64s(hid_t parent, const std::string& name) {
  return read_all<std::int64_t>(parent, name, H5T_NATIVE_INT64, H5T_INTEGER);
}

std::vector<double> read_double_row(hid_t parent, const std::string& name, hsize_t row) {
  QuietErrors quiet;
  auto dims = dataset_shape(parent, name);
  if (dims.empty() || row >= dims[0])
    throw Error("dataset '" + name + "' has no row " + std::to_string(row));
  Handle set(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + name);
  Handle type(H5Dget_type(set.id()), H5Tclose, "get type");
  if (H5Tget_class(type.id()) != H5T_FLOAT) throw Error("dataset '" + name + "' is not floating point");
  if (!is_standard_number_type(type.id()))
    throw Error("dataset '" + name + "' has a non-standard number layout (file damaged?)");
  Handle file_space(H5Dget_space(set.id()), H5Sclose, "get dataspace");
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = row;
  count[0] = 1;
  H5Sselect_hyperslab(file_space.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  const hsize_t n = std::accumulate(count.begin(), count.end(), hsize_t{1}, std::multiplies<hsize_t>());
  if (n > max_elements) throw Error("dataset '" + name + "' claims " + std::to_string(n) + " values per row (damaged?)");
  Handle mem_space(H5Screate_simple(1, &n, nullptr), H5Sclose, "make dataspace");
  std::vector<double> out(n);
  if (H5Dread(set.id(), H5T_NATIVE_DOUBLE, mem_space.id(), file_space.id(), H5P_DEFAULT, out.data()) < 0)
    throw Error("cannot read row " + std::to_string(row) + " of '" + name + "' (file damaged or truncated?)");
  return out;
}

namespace {
Handle extendable(hid_t group, const char* name, hid_t type, const std::vector<hsize_t>& row_shape, bool compress) {
  std::vector<hsize_t> dims{0}, max{H5S_UNLIMITED}, chunk;
  dims.insert(dims.end(), row_shape.begin(), row_shape.end());
  max.insert(max.end(), row_shape.begin(), row_shape.end());
  const hsize_t row = std::accumulate(row_shape.begin(), row_shape.end(), hsize_t{1}, std::multiplies<hsize_t>());
  // One frame per chunk for particle data; many rows per chunk for small time series.
  chunk.push_back(row >= 1024 ? 1 : std::max<hsize_t>(1, 4096 / row));
  chunk.insert(chunk.end(), row_shape.begin(), row_shape.end());
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max.data()), H5Sclose, "make dataspace");
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "make property list");
  H5Pset_chunk(dcpl.id(), static_cast<int>(chunk.size()), chunk.data());
  // Only one-row chunks are compressed. A SIGKILL while a compressed chunk is written leaves it
  // undecodable, and with it the earlier rows it holds, which a resume cannot rewrite (the resume
  // test hit it: "inflate() failed"); an uncompressed chunk is rewritten with the same bytes for
  // its earlier rows, and a frame's chunk holds no earlier rows.
  if (compress && chunk[0] == 1) {
    H5Pset_shuffle(dcpl.id());
    H5Pset_deflate(dcpl.id(), 1);
  }
  return Handle(H5Dcreate2(group, name, type, space.id(), H5P_DEFAULT, dcpl.id(), H5P_DEFAULT), H5Dclose,
                std::string("create dataset ") + name);
}

void append_row(hid_t set, hsize_t row, const std::vector<hsize_t>& row_shape, hid_t memtype, const void* data) {
  std::vector<hsize_t> dims{row + 1};
  dims.insert(dims.end(), row_shape.begin(), row_shape.end());
  if (H5Dset_extent(set, dims.data()) < 0) throw Error("HDF5: cannot extend dataset");
  Handle file_space(H5Dget_space(set), H5Sclose, "get dataspace");
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = row;
  count[0] = 1;
  H5Sselect_hyperslab(file_space.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  const hsize_t n = std::accumulate(row_shape.begin(), row_shape.end(), hsize_t{1}, std::multiplies<hsize_t>());
  Handle mem_space(H5Screate_simple(1, &n, nullptr), H5Sclose, "make dataspace");
  if (H5Dwrite(set, memtype, mem_space.id(), file_space.id(), H5P_DEFAULT, data) < 0)
    throw Error("HDF5: cannot write a row");
}
}  // namespace

TimeSeries::TimeSeries(hid_t file, const std::string& path, const std::vector<hsize_t>& shape, const std::string& unit,
                       bool compress, const TimeSeries* shared)
    : path_(path), shape_(shape) {
  group_ = exists(file, path) ? open_group(file, path) : create_group(file, path);
  if (shared) {
    owns_clock_ = false;
    H5Lcreate_hard(file, (shared->path_ + "/step").c_str(), group_.id(), "step", H5P_DEFAULT, H5P_DEFAULT);
    H5Lcreate_hard(file, (shared->path_ + "/time").c_str(), group_.id(), "time", H5P_DEFAULT, H5P_DEFAULT);
    step_ = Handle(H5Dopen2(group_.id(), "step", H5P_DEFAULT), H5Dclose, "open step");
    time_ = Handle(H5Dopen2(group_.id(), "time", H5P_DEFAULT), H5Dclose, "open time");
  } else {
    step_ = extendable(group_.id(), "step", H5T_STD_I64LE, {}, false);
    time_ = extendable(group_.id(), "time", H5T_IEEE_F64LE, {}, false);
    write_string_attribute(time_.id(), "unit", run_file::time_unit);
  }
  value_ = extendable(group_.id(), "value", H5T_IEEE_F64LE, shape_, compress);
  if (!unit.empty()) write_string_attribute(value_.id(), "unit", unit);
}

TimeSeries TimeSeries::reopen(hid_t file, const std::string& path, const std::vector<hsize_t>& shape, bool owns_clock) {
  QuietErrors quiet;
  for (const char* part : {"/step", "/time", "/value"})
    if (!exists(file, path + part)) throw Error("dataset '" + path + part + "' is missing");
  TimeSeries t;
  t.path_ = path;
  t.shape_ = shape;
  t.owns_clock_ = owns_clock;
  t.group_ = open_group(file, path);
  t.step_ = Handle(H5Dopen2(t.group_.id(), "step", H5P_DEFAULT), H5Dclose, "open " + path + "/step");
  t.time_ = Handle(H5Dopen2(t.group_.id(), "time", H5P_DEFAULT), H5Dclose, "open " + path + "/time");
  t.value_ = Handle(H5Dopen2(t.group_.id(), "value", H5P_DEFAULT), H5Dclose, "open " + path + "/value");
  const std::vector<hsize_t> dims = dataset_shape(file, path + "/value");
  std::vector<hsize_t> expected{dims.empty() ? 0 : dims[0]};
  expected.insert(expected.end(), shape.begin(), shape.end());
  if (dims != expected) throw Error("dataset '" + path + "/value' does not have the shape this run writes");
  t.rows_ = dims[0];
  return t;
}

void TimeSeries::truncate(hsize_t rows) {
  auto shrink = [&](hid_t set, const std::vector<hsize_t>& row_shape, const char* what) {
    Handle space(H5Dget_space(set), H5Sclose, "get dataspace");
    std::vector<hsize_t> dims(row_shape.size() + 1);
    H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
    if (dims[0] < rows)
      throw Error(path_ + "/" + what + " holds " + std::to_string(dims[0]) + " rows, fewer than the " +
                  std::to_string(rows) + " the checkpoint expects");
    dims[0] = rows;
    if (H5Dset_extent(set, dims.data()) < 0) throw Error("HDF5: cannot shrink " + path_ + "/" + what);
  };
  if (owns_clock_) {
    shrink(step_.id(), {}, "step");
    shrink(time_.id(), {}, "time");
  }
  shrink(value_.id(), shape_, "value");
  rows_ = rows;
}

void TimeSeries::append(std::int64_t step, double time, const double* values) {
  if (owns_clock_) {
    append_row(step_.id(), rows_, {}, H5T_NATIVE_INT64, &step);
    append_row(time_.id(), rows_, {}, H5T_NATIVE_DOUBLE, &time);
  }
  append_row(value_.id(), rows_, shape_, H5T_NATIVE_DOUBLE, values);
  ++rows_;
}

}  // namespace grainflow::h5
