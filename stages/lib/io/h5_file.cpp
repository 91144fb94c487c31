#include "io/h5_file.h"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <type_traits>

#include "core/number_text.h"
#include "io/atomic_file.h"
#include "io/csv.h"
#include "io/errors.h"

static_assert(std::is_same_v<hid_t, std::int64_t>, "h5_file.h stores hid_t as int64");

namespace io {
namespace {

// Switches off HDF5's automatic printing of its error stack (once, for the process).
void silence_hdf5() {
  static const bool done = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

// The most specific (innermost) message of HDF5's current error stack, then clears the stack.
std::string hdf5_detail() {
  std::string detail;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* err, void* out) -> herr_t {
        if (n == 0 && err->desc != nullptr) *static_cast<std::string*>(out) = err->desc;
        return 0;
      },
      &detail);
  H5Eclear2(H5E_DEFAULT);
  return detail.empty() ? std::string() : " (HDF5: " + detail + ")";
}

// Closes an HDF5 identifier when it goes out of scope.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Handle() {
    if (id_ >= 0) closer_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  Closer closer_;
};

// "a/b/c" or "/a/b/c" -> {"a", "b", "c"}; "/" -> {}.
std::vector<std::string> split_path(const std::string& path) {
  return split(path, '/', true);
}

std::string absolute(const std::string& path) {
  std::string out;
  for (const auto& p : split_path(path)) out += "/" + p;
  return out.empty() ? "/" : out;
}

std::string shape_text(const std::vector<std::uint64_t>& shape) {
  std::string s = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

// Strings are written fixed-length (null-padded to the longest, at least one byte): a
// variable-length string lives in the global heap, the one piece of HDF5 metadata without a
// checksum, and libhdf5 1.10 can spin forever reading a damaged one (a fuzz finding,
// docs/RELIABILITY.md). A fixed-length string lives in the checksummed object header.
hid_t fixed_string_type(std::size_t size) {
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, std::max<std::size_t>(size, 1));
  H5Tset_strpad(t, H5T_STR_NULLPAD);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

// The strings back to back, each null-padded to the longest; `size` receives that width.
std::vector<char> pack_strings(const std::vector<std::string>& strings, std::size_t& size) {
  size = 1;
  for (const auto& s : strings) size = std::max(size, s.size());
  std::vector<char> buffer(size * strings.size(), '\0');
  for (std::size_t i = 0; i < strings.size(); ++i)
    std::copy(strings[i].begin(), strings[i].end(), buffer.begin() + static_cast<long>(i * size));
  return buffer;
}

// Reads `count` integers of file type `type` as int64 through `read(mem_type, buffer)`.
// HDF5 clips out-of-range values silently, so unsigned 64-bit data are read as such and
// checked. Returns an empty string or the reason of failure.
template <class Read>
std::string read_int64(hid_t type, std::size_t count, std::int64_t* out, Read read) {
  if (count == 0) return {};
  if (H5Tget_sign(type) == H5T_SGN_NONE && H5Tget_size(type) >= sizeof(std::uint64_t)) {
    std::vector<std::uint64_t> raw(count);
    if (read(H5T_NATIVE_UINT64, raw.data()) < 0) return "cannot read (corrupt or truncated data)";
    for (std::size_t i = 0; i < count; ++i) {
      if (raw[i] > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
        return "value " + std::to_string(raw[i]) + " exceeds the int64 range";
      out[i] = static_cast<std::int64_t>(raw[i]);
    }
    return {};
  }
  if (read(H5T_NATIVE_INT64, out) < 0) return "cannot read (corrupt or truncated data)";
  return {};
}

// The oldest file format written (H5Writer) and the oldest superblock and object header
// versions read (H5Reader): superblock versions 2 and 3 and version-2 object headers are
// checksummed.
constexpr H5F_libver_t kFormat = H5F_LIBVER_V110;
constexpr unsigned kMinSuperblockVersion = 2;
constexpr unsigned kMinObjectHeaderVersion = 2;

// Bob Jenkins' lookup3 hash (hashlittle, byte-wise), HDF5's metadata checksum
// (H5_checksum_metadata with initval 0, which libhdf5 does not declare publicly).
std::uint32_t lookup3(const unsigned char* k, std::size_t length) {
  const auto rot = [](std::uint32_t x, int n) { return (x << n) | (x >> (32 - n)); };
  const auto word = [](const unsigned char* p, std::size_t n) {
    std::uint32_t w = 0;
    for (std::size_t i = 0; i < n; ++i) w |= static_cast<std::uint32_t>(p[i]) << (8 * i);
    return w;
  };
  std::uint32_t a = 0xdeadbeefu + static_cast<std::uint32_t>(length), b = a, c = a;
  while (length > 12) {
    a += word(k, 4);
    b += word(k + 4, 4);
    c += word(k + 8, 4);
    a -= c, a ^= rot(c, 4), c += b;
    b -= a, b ^= rot(a, 6), a += c;
    c -= b, c ^= rot(b, 8), b += a;
    a -= c, a ^= rot(c, 16), c += b;
    b -= a, b ^= rot(a, 19), a += c;
    c -= b, c ^= rot(b, 4), b += a;
    length -= 12;
    k += 12;
  }
  if (length == 0) return c;
  a += word(k, std::min<std::size_t>(length, 4));
  if (length > 4) b += word(k + 4, std::min<std::size_t>(length - 4, 4));
  if (length > 8) c += word(k + 8, length - 8);
  c ^= b, c -= rot(b, 14);
  a ^= c, a -= rot(c, 11);
  b ^= a, b -= rot(a, 25);
  c ^= b, c -= rot(b, 16);
  a ^= c, a -= rot(c, 4);
  b ^= a, b -= rot(a, 14);
  c ^= b, c -= rot(b, 24);
  return c;
}

// H5Fget_file_image (libhdf5 1.10.8) clears the status flags of a version 2 or 3 superblock in
// the image (an open file has its write-access flag set) but keeps the checksum computed with
// the flag: the image would fail its superblock checksum. Recomputes that checksum.
void fix_superblock_checksum(std::vector<char>& image) {
  static constexpr unsigned char kSignature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  auto* u = reinterpret_cast<unsigned char*>(image.data());
  if (image.size() < 12 || std::memcmp(u, kSignature, 8) != 0 || (u[8] != 2 && u[8] != 3)) return;
  // signature, version, sizes of offsets and lengths, flags, then four addresses
  const std::size_t n = 12 + 4 * static_cast<std::size_t>(u[9]);
  if (image.size() < n + 4) return;
  const std::uint32_t sum = lookup3(u, n);
  for (std::size_t i = 0; i < 4; ++i) u[n + i] = static_cast<unsigned char>(sum >> (8 * i));
}

constexpr std::size_t kChunkThresholdBytes = 64 * 1024;
constexpr std::size_t kChunkTargetBytes = 256 * 1024;

}  // namespace

// ---------------------------------------------------------------------------------------------
// H5Writer

H5Writer::H5Writer(const std::string& path) : path_(path) {
  silence_hdf5();
  temporary_ = temporary_path(path).string();
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  H5Pset_obj_track_times(fcpl.get(), 0);  // the root group has no time stamps either
  // The file is built in memory (core driver, no backing store) and written by commit() with
  // checked POSIX writes: a full disk is then one clear error, never a half-flushed HDF5 file
  // (HDF5 1.10 can crash at exit after a failed flush of a file on disk).
  // The temporary is created now (empty), so an output that cannot be written fails here.
  const int fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0)
    throw RunError("cannot create HDF5 file " + path_ + " (temporary " + temporary_ +
                   "): " + std::strerror(errno));
  ::close(fd);
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_core(fapl.get(), 1 << 20, 0);
  // The HDF5 1.10 file format: the superblock (version 3), every object header (version 2,
  // with its attributes and links), the dense link and attribute indexes and the chunk indexes
  // carry checksums, so damaged metadata fails a checksum before libhdf5 parses it (H5Reader
  // refuses files without them; docs/RELIABILITY.md, section 5). Readable by HDF5 >= 1.10
  // (h5py and MDAnalysis with Debian's HDF5 1.10.8).
  if (H5Pset_libver_bounds(fapl.get(), kFormat, kFormat) < 0) {
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
    throw RunError("cannot create HDF5 file " + path_ + ": cannot select the file format" +
                   hdf5_detail());
  }
  file_ = H5Fcreate(temporary_.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get());
  if (file_ < 0) {
    const std::string detail = hdf5_detail();
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
    throw RunError("cannot create HDF5 file " + path_ + " (temporary " + temporary_ + ")" + detail);
  }
}

H5Writer::~H5Writer() {
  if (file_ >= 0) H5Fclose(file_);
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
  }
}

void H5Writer::fail(const std::string& what) const {
  throw RunError("cannot write " + path_ + ": " + what + hdf5_detail());
}

void H5Writer::require_open() const {
  if (file_ < 0) throw RunError("H5Writer for " + path_ + " used after commit()");
}

std::int64_t H5Writer::group(const std::string& path) {
  require_open();
  hid_t current = H5Gopen2(file_, "/", H5P_DEFAULT);
  if (current < 0) fail("cannot open root group");
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  H5Pset_obj_track_times(gcpl.get(), 0);
  for (const auto& part : split_path(path)) {
    hid_t next = -1;
    const htri_t there = H5Lexists(current, part.c_str(), H5P_DEFAULT);
    if (there > 0) {
      next = H5Gopen2(current, part.c_str(), H5P_DEFAULT);
    } else if (there == 0) {
      next = H5Gcreate2(current, part.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT);
    }
    H5Gclose(current);
    if (next < 0) fail("cannot create or open group " + absolute(path) + " (at '" + part + "')");
    current = next;
  }
  return current;
}

void H5Writer::write_any(const std::string& dataset, const void* data, std::int64_t file_type,
                         std::int64_t mem_type, std::size_t element_size, std::size_t count,
                         const std::vector<std::uint64_t>& shape_in) {
  require_open();
  const std::string name = absolute(dataset);
  const auto parts = split_path(dataset);
  if (parts.empty()) fail("empty dataset name");
  std::vector<std::uint64_t> shape =
      shape_in.empty() ? std::vector<std::uint64_t>{count} : shape_in;
  std::uint64_t product = 1;
  for (auto s : shape) product *= s;
  if (product != count)
    throw RunError("cannot write " + path_ + ": dataset " + name + " has " + std::to_string(count) +
                   " values but shape " + shape_text(shape));

  std::string parent;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) parent += "/" + parts[i];
  Handle grp(group(parent.empty() ? "/" : parent), H5Gclose);
  if (H5Lexists(grp.get(), parts.back().c_str(), H5P_DEFAULT) > 0)
    fail("dataset " + name + " already exists");

  std::vector<hsize_t> dims(shape.begin(), shape.end());
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  if (!space.ok()) fail("cannot create dataspace for " + name);

  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(dcpl.get(), 0);
  if (count * element_size > kChunkThresholdBytes && dims[0] > 0) {
    // Chunks span whole rows of the first axis, about kChunkTargetBytes each.
    std::vector<hsize_t> chunk = dims;
    const std::size_t row_bytes = (count / dims[0]) * element_size;
    chunk[0] =
        std::clamp<hsize_t>(kChunkTargetBytes / std::max<std::size_t>(row_bytes, 1), 1, dims[0]);
    if (H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()) < 0 ||
        H5Pset_deflate(dcpl.get(), 4) < 0)
      fail("cannot set chunking and compression for " + name);
  }
  Handle dset(H5Dcreate2(grp.get(), parts.back().c_str(), file_type, space.get(), H5P_DEFAULT,
                         dcpl.get(), H5P_DEFAULT),
              H5Dclose);
  if (!dset.ok()) fail("cannot create dataset " + name);
  if (count > 0 && H5Dwrite(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail("cannot write dataset " + name + " (disk full?)");
}

void H5Writer::write(const std::string& dataset, const std::vector<double>& data,
                     const std::vector<std::uint64_t>& shape) {
  write_any(dataset, data.data(), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, sizeof(double), data.size(),
            shape);
}

void H5Writer::write(const std::string& dataset, const std::vector<std::int64_t>& data,
                     const std::vector<std::uint64_t>& shape) {
  write_any(dataset, data.data(), H5T_STD_I64LE, H5T_NATIVE_INT64, sizeof(std::int64_t),
            data.size(), shape);
}

void H5Writer::write_strings(const std::string& dataset, const std::vector<std::string>& data) {
  std::size_t size = 0;
  const auto buffer = pack_strings(data, size);
  Handle type(fixed_string_type(size), H5Tclose);
  write_any(dataset, buffer.data(), type.get(), type.get(), size, data.size(), {});
}

void H5Writer::write_view(const std::string& dataset, const std::string& source_file,
                          const std::string& source, const std::vector<std::uint64_t>& source_shape,
                          std::uint64_t index) {
  require_open();
  const std::string name = absolute(dataset);
  if (source_shape.size() < 2 || index >= source_shape[0])
    fail("view " + name + ": row " + std::to_string(index) + " of a source of shape " +
         shape_text(source_shape));
  const std::vector<hsize_t> dims(source_shape.begin(), source_shape.end());
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = index;
  count[0] = 1;
  const std::vector<hsize_t> row(dims.begin() + 1, dims.end());
  Handle src_space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  Handle space(H5Screate_simple(static_cast<int>(row.size()), row.data(), nullptr), H5Sclose);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(dcpl.get(), 0);
  if (H5Sselect_hyperslab(src_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(),
                          nullptr) < 0 ||
      H5Pset_virtual(dcpl.get(), space.get(), source_file.c_str(), absolute(source).c_str(),
                     src_space.get()) < 0)
    fail("cannot map view " + name);
  const auto parts = split_path(dataset);
  std::string parent;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) parent += "/" + parts[i];
  Handle grp(group(parent.empty() ? "/" : parent), H5Gclose);
  Handle dset(H5Dcreate2(grp.get(), parts.back().c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                         dcpl.get(), H5P_DEFAULT),
              H5Dclose);
  if (!dset.ok()) fail("cannot create view " + name);
}

void H5Writer::hard_link(const std::string& target, const std::string& link) {
  require_open();
  const std::string name = absolute(link);
  const auto parts = split_path(link);
  if (parts.empty()) fail("empty link name");
  std::string parent;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) parent += "/" + parts[i];
  Handle grp(group(parent.empty() ? "/" : parent), H5Gclose);
  if (H5Lexists(grp.get(), parts.back().c_str(), H5P_DEFAULT) > 0)
    fail("link " + name + " already exists");
  if (H5Lcreate_hard(file_, absolute(target).c_str(), grp.get(), parts.back().c_str(), H5P_DEFAULT,
                     H5P_DEFAULT) < 0)
    fail("cannot link " + name + " to " + absolute(target));
}

void H5Writer::put_attr(const std::string& object, const std::string& name, std::int64_t file_type,
                        std::int64_t mem_type, const void* data,
                        const std::vector<std::uint64_t>& dims_in) {
  require_open();
  const std::string where = absolute(object) + " attribute " + name;
  hid_t obj = -1;
  if (H5Oexists_by_name(file_, absolute(object).c_str(), H5P_DEFAULT) > 0) {
    obj = H5Oopen(file_, absolute(object).c_str(), H5P_DEFAULT);
  } else {
    H5Eclear2(H5E_DEFAULT);
    obj = group(object);
  }
  if (obj < 0) fail("cannot open " + absolute(object));
  Handle o(obj, H5Oclose);
  if (H5Aexists(obj, name.c_str()) > 0 && H5Adelete(obj, name.c_str()) < 0)
    fail("cannot replace " + where);
  std::vector<hsize_t> dims(dims_in.begin(), dims_in.end());
  Handle space(dims.empty() ? H5Screate(H5S_SCALAR)
                            : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
               H5Sclose);
  Handle a(H5Acreate2(obj, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
           H5Aclose);
  if (!a.ok()) fail("cannot create " + where);
  const bool empty = !dims.empty() && dims[0] == 0;
  if (!empty && H5Awrite(a.get(), mem_type, data) < 0) fail("cannot write " + where);
}

void H5Writer::attr(const std::string& object, const std::string& name, double value) {
  put_attr(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, {});
}

void H5Writer::attr(const std::string& object, const std::string& name, std::int64_t value) {
  put_attr(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value, {});
}

void H5Writer::attr(const std::string& object, const std::string& name, std::uint64_t value) {
  put_attr(object, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &value, {});
}

void H5Writer::attr(const std::string& object, const std::string& name, const std::string& value) {
  std::size_t size = 0;
  const auto buffer = pack_strings({value}, size);
  Handle type(fixed_string_type(size), H5Tclose);
  put_attr(object, name, type.get(), type.get(), buffer.data(), {});
}

void H5Writer::attr(const std::string& object, const std::string& name,
                    const std::vector<double>& value) {
  put_attr(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, value.data(), {value.size()});
}

void H5Writer::attr_ints(const std::string& object, const std::string& name,
                         const std::vector<std::int64_t>& value) {
  put_attr(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, value.data(), {value.size()});
}

void H5Writer::attr(const std::string& object, const std::string& name,
                    const std::vector<std::string>& value) {
  std::size_t size = 0;
  const auto buffer = pack_strings(value, size);
  Handle type(fixed_string_type(size), H5Tclose);
  put_attr(object, name, type.get(), type.get(), buffer.data(), {value.size()});
}

void H5Writer::commit() {
  require_open();
  bool ok = H5Fflush(file_, H5F_SCOPE_GLOBAL) >= 0;
  const ssize_t size = ok ? H5Fget_file_image(file_, nullptr, 0) : -1;
  std::vector<char> image(size > 0 ? static_cast<std::size_t>(size) : 0);
  ok = size > 0 && H5Fget_file_image(file_, image.data(), image.size()) == size;
  const std::string detail = ok ? std::string() : hdf5_detail();
  ok = H5Fclose(file_) >= 0 && ok;
  file_ = -1;
  if (!ok) throw RunError("cannot write " + path_ + ": cannot build the file image" + detail);
  fix_superblock_checksum(image);
  // Write the image to the temporary with checked writes; remove it on any failure.
  const int fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::size_t done = 0;
  int err = fd < 0 ? errno : 0;
  while (fd >= 0 && done < image.size()) {
    const ssize_t n = ::write(fd, image.data() + done, image.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      err = n < 0 ? errno : EIO;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (fd >= 0 && ::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) {
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
    throw RunError("cannot write " + path_ + " (disk full or not writable): " + std::strerror(err) +
                   " after " + std::to_string(done) + " of " + std::to_string(image.size()) +
                   " bytes");
  }
  commit_file(temporary_, path_);  // fsync + rename; removes the temporary on failure
  committed_ = true;
}

// ---------------------------------------------------------------------------------------------
// H5Reader

H5Reader::H5Reader(const std::string& path) : path_(path) {
  silence_hdf5();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": no such file (not found; expected an HDF5 file)");
  const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
  if (is_hdf5 <= 0) {
    const std::string detail = hdf5_detail();
    throw InputError(path + ": not an HDF5 file (no valid signature)" + detail);
  }
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) {
    const std::string detail = hdf5_detail();
    throw InputError(path + ": cannot open as HDF5 (truncated or corrupt)" + detail);
  }
  // Only checksummed files are read: libhdf5 1.10 can crash on damaged metadata it cannot
  // check (a damaged attribute message of a version-1 object header crashes H5Aiterate2).
  H5F_info2_t info{};
  if (H5Fget_info2(file_, &info) < 0 || info.super.version < kMinSuperblockVersion) {
    const unsigned version = info.super.version;
    H5Fclose(file_);
    file_ = -1;
    H5Eclear2(H5E_DEFAULT);
    throw InputError(
        path + ": HDF5 superblock version " + std::to_string(version) +
        " has no metadata checksums (need version >= " + std::to_string(kMinSuperblockVersion) +
        ", the HDF5 1.10 format this pipeline writes; a file written by an older "
        "version of the pipeline or by another program: rerun the stage that "
        "makes it)");
  }
}

H5Reader::~H5Reader() {
  if (file_ >= 0) H5Fclose(file_);
}

void H5Reader::fail(const std::string& object, const std::string& what) const {
  const std::string detail = hdf5_detail();
  throw InputError(path_ + ": " + object + ": " + what + detail);
}

bool H5Reader::exists(const std::string& object) const {
  std::string prefix;
  for (const auto& part : split_path(object)) {
    prefix += "/" + part;
    const htri_t there = H5Lexists(file_, prefix.c_str(), H5P_DEFAULT);
    if (there < 0) fail(absolute(object), "cannot look up (corrupt file?)");
    if (there == 0) return false;
  }
  const htri_t obj = H5Oexists_by_name(file_, absolute(object).c_str(), H5P_DEFAULT);
  if (obj < 0) fail(absolute(object), "cannot look up (corrupt file?)");
  return obj > 0;
}

bool H5Reader::has_attr(const std::string& object, const std::string& name) const {
  if (!exists(object)) return false;
  const htri_t there =
      H5Aexists_by_name(file_, absolute(object).c_str(), name.c_str(), H5P_DEFAULT);
  if (there < 0) fail(absolute(object), "cannot look up attribute " + name);
  return there > 0;
}

namespace {

// Reads a whole numeric dataset `name` of type class `want` as `mem_type` into a vector of T.
// `fail(what)` throws.
template <class T, class Fail>
std::vector<T> read_numeric(hid_t file, const std::string& name, H5T_class_t want, hid_t mem_type,
                            const char* kind, std::vector<std::uint64_t>* shape, Fail fail) {
  Handle d(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.ok()) fail("cannot open as a dataset");
  Handle type(H5Dget_type(d.get()), H5Tclose);
  if (H5Tget_class(type.get()) != want) fail(std::string("expected ") + kind + " dataset");
  Handle space(H5Dget_space(d.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail("cannot read the dataspace");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  hsize_t count = 1;
  for (auto v : dims) count *= v;
  std::vector<T> out(count);
  if constexpr (std::is_same_v<T, std::int64_t>) {
    (void)mem_type;
    const std::string why = read_int64(type.get(), count, out.data(), [&](hid_t mem, void* buf) {
      return H5Dread(d.get(), mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
    });
    if (!why.empty()) fail(why);
  } else if (count > 0 &&
             H5Dread(d.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) {
    fail("cannot read dataset (corrupt or truncated data)");
  }
  if (shape) shape->assign(dims.begin(), dims.end());
  return out;
}

}  // namespace

std::vector<std::uint64_t> H5Reader::shape(const std::string& dataset) const {
  const std::string name = absolute(dataset);
  if (!exists(name)) fail(name, "dataset missing");
  Handle d(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.ok()) fail(name, "cannot open as a dataset");
  Handle space(H5Dget_space(d.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail(name, "cannot read the dataspace");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return {dims.begin(), dims.end()};
}

std::vector<double> H5Reader::doubles(const std::string& dataset,
                                      std::vector<std::uint64_t>* shape) const {
  const std::string name = absolute(dataset);
  if (!exists(name)) fail(name, "dataset missing");
  return read_numeric<double>(file_, name, H5T_FLOAT, H5T_NATIVE_DOUBLE, "a floating-point", shape,
                              [&](const std::string& what) { fail(name, what); });
}

std::vector<std::int64_t> H5Reader::int64s(const std::string& dataset,
                                           std::vector<std::uint64_t>* shape) const {
  const std::string name = absolute(dataset);
  if (!exists(name)) fail(name, "dataset missing");
  return read_numeric<std::int64_t>(file_, name, H5T_INTEGER, H5T_NATIVE_INT64, "an integer", shape,
                                    [&](const std::string& what) { fail(name, what); });
}

namespace {

// Why variable-length strings are refused (see fixed_string_type): the type is read from the
// checksummed header, so the refusal comes before libhdf5 touches the global heap.
constexpr const char* kVariableStringRefusal =
    "is a variable-length string; only fixed-length strings are accepted (variable-length ones "
    "live in HDF5's unchecksummed global heap, and the stages write fixed-length strings: "
    "regenerate this file with the stage that makes it)";

// Reads fixed-length strings from a dataset or attribute whose type is `type` and extent
// `count`. `read(mem_type, buffer)` performs the H5Dread / H5Aread. Returns false on failure.
template <class Read>
bool read_strings(hid_t type, std::size_t count, std::vector<std::string>& out, Read read) {
  out.clear();
  const std::size_t size = H5Tget_size(type);
  if (size == 0 || H5Tis_variable_str(type) != 0) return false;
  Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mem.get(), size);
  H5Tset_strpad(mem.get(), H5T_STR_NULLPAD);
  H5Tset_cset(mem.get(), H5Tget_cset(type));  // HDF5 converts no string between character sets
  std::vector<char> buffer(size * count);
  if (count > 0 && read(mem.get(), buffer.data()) < 0) return false;
  for (std::size_t i = 0; i < count; ++i) {
    const char* s = buffer.data() + i * size;
    std::size_t n = 0;
    while (n < size && s[n] != '\0') ++n;
    out.emplace_back(s, n);
  }
  return true;
}

}  // namespace

std::vector<std::string> H5Reader::strings(const std::string& dataset) const {
  const std::string name = absolute(dataset);
  if (!exists(name)) fail(name, "dataset missing");
  Handle d(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.ok()) fail(name, "cannot open as a dataset");
  Handle type(H5Dget_type(d.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING) fail(name, "expected a string dataset");
  if (H5Tis_variable_str(type.get()) > 0) fail(name, kVariableStringRefusal);
  Handle space(H5Dget_space(d.get()), H5Sclose);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  if (count < 0) fail(name, "cannot read the dataspace");
  std::vector<std::string> out;
  if (!read_strings(type.get(), static_cast<std::size_t>(count), out, [&](hid_t mem, void* buf) {
        return H5Dread(d.get(), mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
      }))
    fail(name, "cannot read strings");
  return out;
}

std::int64_t H5Reader::open_attr(const std::string& object, const std::string& name) const {
  const std::string obj = absolute(object);
  if (!exists(obj)) fail(obj, "object missing (looking for attribute " + name + ")");
  const htri_t there = H5Aexists_by_name(file_, obj.c_str(), name.c_str(), H5P_DEFAULT);
  if (there <= 0) fail(obj, "attribute " + name + " missing");
  const hid_t a = H5Aopen_by_name(file_, obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) fail(obj, "cannot open attribute " + name);
  return a;
}

namespace {

// Element count of an attribute's dataspace, or -1.
hssize_t attr_count(hid_t a) {
  Handle space(H5Aget_space(a), H5Sclose);
  return space.ok() ? H5Sget_simple_extent_npoints(space.get()) : -1;
}

}  // namespace

std::vector<double> H5Reader::attr_doubles(const std::string& object,
                                           const std::string& name) const {
  Handle a(open_attr(object, name), H5Aclose);
  Handle type(H5Aget_type(a.get()), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER)
    fail(absolute(object), "attribute " + name + " is not numeric");
  const hssize_t n = attr_count(a.get());
  if (n < 0) fail(absolute(object), "attribute " + name + ": cannot read the dataspace");
  std::vector<double> out(static_cast<std::size_t>(n));
  if (n > 0 && H5Aread(a.get(), H5T_NATIVE_DOUBLE, out.data()) < 0)
    fail(absolute(object), "cannot read attribute " + name);
  return out;
}

std::vector<std::int64_t> H5Reader::attr_ints(const std::string& object,
                                              const std::string& name) const {
  Handle a(open_attr(object, name), H5Aclose);
  Handle type(H5Aget_type(a.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_INTEGER)
    fail(absolute(object), "attribute " + name + " is not an integer");
  const hssize_t n = attr_count(a.get());
  if (n < 0) fail(absolute(object), "attribute " + name + ": cannot read the dataspace");
  std::vector<std::int64_t> out(static_cast<std::size_t>(n));
  const std::string why = read_int64(type.get(), out.size(), out.data(), [&](hid_t mem, void* buf) {
    return H5Aread(a.get(), mem, buf);
  });
  if (!why.empty()) fail(absolute(object), "attribute " + name + ": " + why);
  return out;
}

std::vector<std::string> H5Reader::attr_strings(const std::string& object,
                                                const std::string& name) const {
  Handle a(open_attr(object, name), H5Aclose);
  Handle type(H5Aget_type(a.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING)
    fail(absolute(object), "attribute " + name + " is not a string");
  if (H5Tis_variable_str(type.get()) > 0)
    fail(absolute(object), "attribute " + name + " " + kVariableStringRefusal);
  const hssize_t n = attr_count(a.get());
  if (n < 0) fail(absolute(object), "attribute " + name + ": cannot read the dataspace");
  std::vector<std::string> out;
  if (!read_strings(type.get(), static_cast<std::size_t>(n), out,
                    [&](hid_t mem, void* buf) { return H5Aread(a.get(), mem, buf); }))
    fail(absolute(object), "cannot read attribute " + name);
  return out;
}

double H5Reader::attr_double(const std::string& object, const std::string& name) const {
  const auto v = attr_doubles(object, name);
  if (v.size() != 1)
    fail(absolute(object),
         "attribute " + name + " has " + std::to_string(v.size()) + " values, expected one");
  return v[0];
}

std::int64_t H5Reader::attr_int(const std::string& object, const std::string& name) const {
  const auto v = attr_ints(object, name);
  if (v.size() != 1)
    fail(absolute(object),
         "attribute " + name + " has " + std::to_string(v.size()) + " values, expected one");
  return v[0];
}

std::uint64_t H5Reader::attr_uint64(const std::string& object, const std::string& name) const {
  Handle a(open_attr(object, name), H5Aclose);
  Handle type(H5Aget_type(a.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_INTEGER)
    fail(absolute(object), "attribute " + name + " is not an integer");
  if (attr_count(a.get()) != 1) fail(absolute(object), "attribute " + name + " is not a scalar");
  if (H5Tget_sign(type.get()) != H5T_SGN_NONE) {
    std::int64_t v = 0;
    if (H5Aread(a.get(), H5T_NATIVE_INT64, &v) < 0)
      fail(absolute(object), "cannot read attribute " + name);
    if (v < 0)
      fail(absolute(object), "attribute " + name + " = " + std::to_string(v) +
                                 " is negative, expected an unsigned integer");
    return static_cast<std::uint64_t>(v);
  }
  std::uint64_t v = 0;
  if (H5Aread(a.get(), H5T_NATIVE_UINT64, &v) < 0)
    fail(absolute(object), "cannot read attribute " + name);
  return v;
}

std::string H5Reader::attr_string(const std::string& object, const std::string& name) const {
  const auto v = attr_strings(object, name);
  if (v.size() != 1)
    fail(absolute(object),
         "attribute " + name + " has " + std::to_string(v.size()) + " strings, expected one");
  return v[0];
}

std::vector<std::string> H5Reader::attr_names(const std::string& object) const {
  const std::string obj = absolute(object);
  if (!exists(obj)) fail(obj, "object missing");
  Handle o(H5Oopen(file_, obj.c_str(), H5P_DEFAULT), H5Oclose);
  if (!o.ok()) fail(obj, "cannot open");
  // H5Aiterate2 decodes every attribute message; only a checksummed (version 2) header is
  // known to be undamaged (an object added to the file by another program may have version 1).
  H5O_info_t info{};
  if (H5Oget_info2(o.get(), &info, H5O_INFO_HDR) < 0) fail(obj, "cannot read the object header");
  if (info.hdr.version < kMinObjectHeaderVersion)
    fail(obj, "object header version " + std::to_string(info.hdr.version) +
                  " has no checksum (need version >= " + std::to_string(kMinObjectHeaderVersion) +
                  "); cannot list its attributes safely");
  std::vector<std::string> names;
  if (H5Aiterate2(
          o.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr,
          [](hid_t, const char* n, const H5A_info_t*, void* out) -> herr_t {
            static_cast<std::vector<std::string>*>(out)->emplace_back(n);
            return 0;
          },
          &names) < 0)
    fail(obj, "cannot list attributes");
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> H5Reader::members(const std::string& group) const {
  const std::string obj = absolute(group);
  if (!exists(obj)) fail(obj, "group missing");
  Handle g(H5Gopen2(file_, obj.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.ok()) fail(obj, "cannot open as a group");
  std::vector<std::string> names;
  if (H5Literate(
          g.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr,
          [](hid_t, const char* n, const H5L_info_t*, void* out) -> herr_t {
            static_cast<std::vector<std::string>*>(out)->emplace_back(n);
            return 0;
          },
          &names) < 0)
    fail(obj, "cannot list members");
  std::sort(names.begin(), names.end());
  return names;
}

// ---- checked reads

namespace {

std::string attr_label(const std::string& object, const std::string& name) {
  return (object == "/" ? "attribute " : object + " attribute ") + name;
}

}  // namespace

double finite_attr(const H5Reader& h, const std::string& object, const std::string& name) {
  const double v = h.attr_double(object, name);
  if (!std::isfinite(v))
    throw InputError(h.path() + ": " + attr_label(object, name) + " = " + core::number_text(v, 6) +
                     ": must be a finite number");
  return v;
}

double positive_attr(const H5Reader& h, const std::string& object, const std::string& name) {
  const double v = h.attr_double(object, name);
  if (!(v > 0) || !std::isfinite(v))
    throw InputError(h.path() + ": " + attr_label(object, name) + " = " + core::number_text(v, 6) +
                     ": need > 0");
  return v;
}

std::vector<double> finite_column(const H5Reader& h, const std::string& dataset, std::size_t n) {
  auto v = h.doubles(dataset);
  if (n != 0 && v.size() != n)
    throw InputError(h.path() + ": " + dataset + ": " + std::to_string(v.size()) +
                     " values, expected " + std::to_string(n));
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw InputError(h.path() + ": " + dataset + "[" + std::to_string(i) +
                       "] = " + core::number_text(v[i], 6) + ": must be a finite number");
  return v;
}

}  // namespace io
