// Small HDF5 writer and reader over the HDF5 C API: 1-D or N-D datasets of double, int64 and
// strings, and attributes on groups or datasets. Object paths are like "fields/phi" or
// "/particles/all/box"; "/" is the root group.
//
// H5Writer writes to io::temporary_path(path); commit() flushes, closes, fsyncs and renames the
// file into place, and a writer destroyed without commit() removes its temporary, so a target
// is never seen half written. Object time tracking is off, so the same data written twice gives
// byte-identical datasets. Datasets larger than 64 KiB are chunked (along the first axis) and
// gzip-compressed (level 4). Writer failures throw io::RunError.
//
// Every string, dataset or attribute, is written fixed-length (null-padded UTF-8, as wide as the
// longest string), so that no string lives in HDF5's global heap, the one piece of metadata
// without a checksum; H5Reader refuses variable-length strings (which live there) from their
// type, before libhdf5 reads the heap (docs/RELIABILITY.md).
//
// H5Reader turns every HDF5 failure (missing, truncated or corrupt file, missing dataset or
// attribute, wrong type or shape) into an io::InputError naming the file and the object.
// HDF5's own error printing is switched off for the whole process.
//
// The HDF5 library used here is not thread safe: use these classes from one thread at a time.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace io {

class H5Writer {
 public:
  explicit H5Writer(const std::string& path);
  ~H5Writer();
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  // Writes a dataset; intermediate groups are created. `shape` empty means 1-D of data.size();
  // otherwise the product of `shape` must equal data.size() (row-major). Writing an existing
  // dataset is an error.
  void write(const std::string& dataset, const std::vector<double>& data,
             const std::vector<std::uint64_t>& shape = {});
  void write(const std::string& dataset, const std::vector<std::int64_t>& data,
             const std::vector<std::uint64_t>& shape = {});
  // 1-D dataset of fixed-length UTF-8 strings (null-padded to the longest).
  void write_strings(const std::string& dataset, const std::vector<std::string>& data);
  // A virtual dataset (HDF5 1.10 VDS) that shows row `index` of the first axis of the double
  // dataset `source`, of shape `source_shape`, in the file `source_file` (a name relative to
  // this file's folder, opened only when the view is read): shape = source_shape without its
  // first axis, no data copied. For readers that address whole datasets only (XDMF without
  // hyperslabs). The mapping lives in HDF5's global heap, which has no checksum
  // (docs/RELIABILITY.md): only the view files of RUN.xdmf hold views.
  void write_view(const std::string& dataset, const std::string& source_file,
                  const std::string& source, const std::vector<std::uint64_t>& source_shape,
                  std::uint64_t index);
  // A second name `link` for the existing dataset or group `target` (an HDF5 hard link: one
  // object, two paths; H5MD's way of sharing step and time between elements sampled together).
  // Intermediate groups of `link` are created; an existing `link` is an error.
  void hard_link(const std::string& target, const std::string& link);

  // Attributes on `object` ("/" = root). A missing group is created; an existing attribute of
  // the same name is replaced. Strings are fixed-length UTF-8 scalars; vectors are 1-D.
  void attr(const std::string& object, const std::string& name, double value);
  void attr(const std::string& object, const std::string& name, std::int64_t value);
  void attr(const std::string& object, const std::string& name, const std::string& value);
  void attr(const std::string& object, const std::string& name, const std::vector<double>& value);
  void attr(const std::string& object, const std::string& name,
            const std::vector<std::string>& value);
  // Conveniences: `int` (avoids the double/int64 ambiguity), C strings, unsigned 64-bit
  // integers (stored as uint64, e.g. a seed), and 1-D int64 vectors (e.g. H5MD's version).
  void attr(const std::string& object, const std::string& name, int value) {
    attr(object, name, static_cast<std::int64_t>(value));
  }
  void attr(const std::string& object, const std::string& name, const char* value) {
    attr(object, name, std::string(value));
  }
  void attr(const std::string& object, const std::string& name, std::uint64_t value);
  void attr_ints(const std::string& object, const std::string& name,
                 const std::vector<std::int64_t>& value);

  // Closes, fsyncs and renames the temporary file into place. The writer is unusable after.
  void commit();

  const std::string& path() const { return path_; }

 private:
  std::int64_t group(const std::string& path);  // opens or creates a group, returns hid_t
  void write_any(const std::string& dataset, const void* data, std::int64_t file_type,
                 std::int64_t mem_type, std::size_t element_size, std::size_t count,
                 const std::vector<std::uint64_t>& shape);
  void put_attr(const std::string& object, const std::string& name, std::int64_t file_type,
                std::int64_t mem_type, const void* data, const std::vector<std::uint64_t>& dims);
  void require_open() const;
  [[noreturn]] void fail(const std::string& what) const;

  std::string path_;
  std::string temporary_;
  std::int64_t file_ = -1;  // hid_t
  bool committed_ = false;
};

class H5Reader {
 public:
  explicit H5Reader(const std::string& path);  // missing, truncated or not HDF5 -> InputError
  ~H5Reader();
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;

  // True when the group, dataset or attribute-holding object exists (every path component).
  bool exists(const std::string& object) const;
  bool has_attr(const std::string& object, const std::string& name) const;

  // Reads a numeric dataset (row-major); `shape` receives its dimensions. doubles() needs a
  // floating-point dataset, int64s() an integer one.
  std::vector<double> doubles(const std::string& dataset,
                              std::vector<std::uint64_t>* shape = nullptr) const;
  std::vector<std::int64_t> int64s(const std::string& dataset,
                                   std::vector<std::uint64_t>* shape = nullptr) const;
  // The dimensions of a dataset, without reading its values.
  std::vector<std::uint64_t> shape(const std::string& dataset) const;
  // A 1-D dataset of fixed-length strings (variable-length ones are refused).
  std::vector<std::string> strings(const std::string& dataset) const;

  // Scalar (or one-element) attributes.
  double attr_double(const std::string& object, const std::string& name) const;
  std::int64_t attr_int(const std::string& object, const std::string& name) const;
  std::string attr_string(const std::string& object, const std::string& name) const;
  // An unsigned 64-bit attribute (non-negative integers of any width), and 1-D vectors.
  std::uint64_t attr_uint64(const std::string& object, const std::string& name) const;
  std::vector<double> attr_doubles(const std::string& object, const std::string& name) const;
  std::vector<std::int64_t> attr_ints(const std::string& object, const std::string& name) const;
  std::vector<std::string> attr_strings(const std::string& object, const std::string& name) const;
  // Names of the attributes of `object` and of the members of group `object`, sorted.
  std::vector<std::string> attr_names(const std::string& object) const;
  std::vector<std::string> members(const std::string& group) const;

  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(const std::string& object, const std::string& what) const;
  std::int64_t open_attr(const std::string& object, const std::string& name) const;

  std::string path_;
  std::int64_t file_ = -1;  // hid_t
};

// Checked reads: an InputError naming the file, the object and the value when an attribute is
// not finite (or not > 0), or a dataset holds a value that is not finite or not n values (n = 0:
// any length).
double finite_attr(const H5Reader& h, const std::string& object, const std::string& name);
double positive_attr(const H5Reader& h, const std::string& object, const std::string& name);
std::vector<double> finite_column(const H5Reader& h, const std::string& dataset, std::size_t n);

}  // namespace io
