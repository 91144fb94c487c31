// Helpers of the reliability suites: running a stage binary as a child process (with
// an optional file-size limit and a signal after a delay; tests/support/stage_runner.h), snapshots
// of folder trees (every file's path, kind and contents) to prove that a failing stage created or
// changed nothing, and small HDF5 edits (delete an object, overwrite an attribute or one element)
// to corrupt copies.
#pragma once
#include <fcntl.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "files.h"
#include "stage_runner.h"

namespace reliability {

namespace fs = std::filesystem;

// The runner and the file helpers every suite shares (tests/support).
using test_support::launch;
using test_support::Launch;
using test_support::Outcome;
using test_support::slurp;
using test_support::split_args;
using test_support::write_file;

// A folder tree: relative path -> kind and contents ("d" for a folder, "f:" + bytes for a file,
// "l:" + target for a symlink).
using Tree = std::map<std::string, std::string>;

inline Tree snapshot(const fs::path& root) {
  Tree t;
  if (!fs::exists(fs::symlink_status(root))) return t;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const auto rel = fs::relative(it->path(), root).string();
    const auto st = fs::symlink_status(it->path());
    if (fs::is_symlink(st))
      t[rel] = "l:" + fs::read_symlink(it->path()).string();
    else if (fs::is_directory(st))
      t[rel] = "d";
    else
      t[rel] = "f:" + slurp(it->path());
  }
  return t;
}

// A cheaper snapshot for large input trees: every entry's inode, size and modification and
// change times (a write, a rename over it or a removal changes one of them).
inline Tree stat_snapshot(const fs::path& root) {
  Tree t;
  if (!fs::exists(fs::symlink_status(root))) return t;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    struct stat st {};
    if (::lstat(it->path().c_str(), &st) != 0) continue;
    t[fs::relative(it->path(), root).string()] =
        std::to_string(st.st_ino) + " " + std::to_string(st.st_size) + " " +
        std::to_string(st.st_mtim.tv_sec) + "." + std::to_string(st.st_mtim.tv_nsec) + " " +
        std::to_string(st.st_ctim.tv_sec) + "." + std::to_string(st.st_ctim.tv_nsec);
  }
  return t;
}

// What differs between two snapshots, one line per path ("" when identical).
inline std::string tree_diff(const Tree& before, const Tree& after) {
  std::string d;
  for (const auto& [p, v] : after) {
    const auto it = before.find(p);
    if (it == before.end())
      d += "  created: " + p + "\n";
    else if (it->second != v)
      d += "  changed: " + p + "\n";
  }
  for (const auto& [p, v] : before)
    if (!after.count(p)) d += "  removed: " + p + "\n";
  return d;
}

// An exclusive lock on a file, held while the object lives (fixtures shared by test processes).
class FileLock {
 public:
  explicit FileLock(const fs::path& p) : fd_(::open(p.c_str(), O_RDWR | O_CREAT, 0644)) {
    if (fd_ < 0 || ::flock(fd_, LOCK_EX) != 0)
      throw std::runtime_error("cannot lock " + p.string());
  }
  ~FileLock() {
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

// ---- HDF5 edits on copies (the HDF5 C library directly, not io::H5Writer) ---------------------

class H5Edit {
 public:
  explicit H5Edit(const fs::path& file) : file_(file) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    id_ = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (id_ < 0) {
      H5Eprint2(H5E_DEFAULT, stderr);
      throw std::runtime_error("H5Edit: cannot open " + file.string());
    }
  }
  ~H5Edit() { H5Fclose(id_); }
  H5Edit(const H5Edit&) = delete;
  H5Edit& operator=(const H5Edit&) = delete;

  void remove(const std::string& object) {
    if (H5Ldelete(id_, object.c_str(), H5P_DEFAULT) < 0) fail("delete " + object);
  }
  void remove_attr(const std::string& object, const std::string& name) {
    if (H5Adelete_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT) < 0)
      fail("delete attribute " + object + " " + name);
  }
  void set_attr(const std::string& object, const std::string& name, double v) {
    const hid_t a = H5Aopen_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0 || H5Awrite(a, H5T_NATIVE_DOUBLE, &v) < 0) fail("write attribute " + name);
    H5Aclose(a);
  }
  // Replaces an attribute by a scalar fixed-length UTF-8 string (as the stages write them).
  void set_attr(const std::string& object, const std::string& name, const std::string& v) {
    put_string_attr(object, name, v, false);
  }
  // Replaces an attribute by a scalar variable-length string (which the readers refuse).
  void set_attr_variable_length(const std::string& object, const std::string& name,
                                const std::string& v) {
    put_string_attr(object, name, v, true);
  }
  // Sets element `index` (flat) of a double dataset (to the next double up with nudge).
  void nudge_element(const std::string& dataset, std::size_t index) {
    set_element(dataset, index, 0, true);
  }
  void set_element(const std::string& dataset, std::size_t index, double v, bool nudge = false) {
    const hid_t d = H5Dopen2(id_, dataset.c_str(), H5P_DEFAULT);
    if (d < 0) fail("open " + dataset);
    const hid_t sp = H5Dget_space(d);
    const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp));
    std::vector<double> buf(n);
    bool ok =
        index < n && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) >= 0;
    if (ok) {
      buf[index] = nudge ? std::nextafter(buf[index], 1e300) : v;
      ok = H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) >= 0;
    }
    H5Sclose(sp);
    H5Dclose(d);
    if (!ok) fail("write " + dataset);
  }
  // Replaces a dataset by a 1-D double dataset of other contents (e.g. another length).
  void replace(const std::string& dataset, const std::vector<double>& v) {
    remove(dataset);
    const hsize_t n = v.size();
    const hid_t s = H5Screate_simple(1, &n, nullptr);
    const hid_t d =
        H5Dcreate2(id_, dataset.c_str(), H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const bool ok =
        d >= 0 && H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0;
    if (d >= 0) H5Dclose(d);
    H5Sclose(s);
    if (!ok) fail("replace " + dataset);
  }

 private:
  void put_string_attr(const std::string& object, const std::string& name, const std::string& v,
                       bool variable) {
    H5Adelete_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT);
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, variable ? H5T_VARIABLE : std::max<std::size_t>(v.size(), 1));
    H5Tset_cset(t, H5T_CSET_UTF8);
    const hid_t s = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate_by_name(id_, object.c_str(), name.c_str(), t, s, H5P_DEFAULT,
                                      H5P_DEFAULT, H5P_DEFAULT);
    const char* p = v.c_str();
    std::string padded = v;
    padded.resize(std::max<std::size_t>(v.size(), 1), '\0');
    const bool ok = a >= 0 && H5Awrite(a, t,
                                       variable ? static_cast<const void*>(&p)
                                                : static_cast<const void*>(padded.data())) >= 0;
    if (a >= 0) H5Aclose(a);
    H5Sclose(s);
    H5Tclose(t);
    if (!ok) fail("write attribute " + name);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("H5Edit " + file_.string() + ": cannot " + what);
  }
  fs::path file_;
  hid_t id_ = -1;
};

}  // namespace reliability

namespace reliability {

// ---- bit-for-bit comparison of two HDF5 files ------------------------------------------------

namespace detail {

struct H5Contents {
  std::map<std::string, std::string>
      items;  // "dataset /a/b" or "attr /a/b@name" -> type|shape|bytes
};

inline std::string read_values(hid_t obj, bool is_attr, hid_t type, hid_t space) {
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
  std::string shape;
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  for (auto d : dims) shape += std::to_string(d) + ",";
  if (H5Tis_variable_str(type) > 0) {
    std::vector<char*> p(n, nullptr);
    const hid_t mem = H5Tcopy(H5T_C_S1);
    H5Tset_size(mem, H5T_VARIABLE);
    H5Tset_cset(mem, H5Tget_cset(type));
    const herr_t ok = is_attr ? H5Aread(obj, mem, p.data())
                              : H5Dread(obj, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data());
    std::string s = "vstr|" + shape + "|";
    for (auto* c : p) s += std::string(c ? c : "") + '\0';
    if (ok >= 0) H5Dvlen_reclaim(mem, space, H5P_DEFAULT, p.data());
    H5Tclose(mem);
    return ok >= 0 ? s : "unreadable";
  }
  const hid_t native = H5Tget_native_type(type, H5T_DIR_ASCEND);
  const std::size_t size = H5Tget_size(native);
  std::string bytes(n * size, '\0');
  const herr_t ok = is_attr ? H5Aread(obj, native, bytes.data())
                            : H5Dread(obj, native, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
  const std::string cls =
      std::to_string(static_cast<int>(H5Tget_class(native))) + ":" + std::to_string(size);
  H5Tclose(native);
  return ok >= 0 ? cls + "|" + shape + "|" + bytes : "unreadable";
}

struct AttrCtx {
  H5Contents* c;
  std::string path;
};

inline herr_t attr_cb(hid_t obj, const char* name, const H5A_info_t*, void* data) {
  auto* ctx = static_cast<AttrCtx*>(data);
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a), s = H5Aget_space(a);
  ctx->c->items["attr " + ctx->path + "@" + name] = read_values(a, true, t, s);
  H5Sclose(s);
  H5Tclose(t);
  H5Aclose(a);
  return 0;
}

inline void attrs(hid_t obj, const std::string& path, H5Contents& c) {
  AttrCtx ctx{&c, path};
  hsize_t idx = 0;
  H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_NATIVE, &idx, attr_cb, &ctx);
}

inline herr_t link_cb(hid_t g, const char* name, const H5L_info_t*, void* data) {
  auto* c = static_cast<H5Contents*>(data);
  const std::string path = std::string("/") + name;
  const hid_t d = H5Dopen2(g, name, H5P_DEFAULT);
  if (d >= 0) {
    const hid_t t = H5Dget_type(d), s = H5Dget_space(d);
    c->items["dataset " + path] = read_values(d, false, t, s);
    attrs(d, path, *c);
    H5Sclose(s);
    H5Tclose(t);
    H5Dclose(d);
    return 0;
  }
  const hid_t gr = H5Gopen2(g, name, H5P_DEFAULT);
  if (gr >= 0) {
    c->items["group " + path] = "";
    attrs(gr, path, *c);
    H5Gclose(gr);
  }
  return 0;
}

}  // namespace detail

// Every dataset (type class, shape and bytes), group and attribute of two HDF5 files; root
// attributes named in `ignore_root` (e.g. wall_s) are skipped. Returns "" when identical, or
// the differing items (at most 10).
inline std::string h5_compare(const fs::path& a, const fs::path& b,
                              const std::vector<std::string>& ignore_root) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  detail::H5Contents ca, cb;
  for (auto [file, c] : {std::pair{&a, &ca}, std::pair{&b, &cb}}) {
    const hid_t f = H5Fopen(file->c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return "cannot open " + file->string();
    detail::attrs(f, "", *c);
    H5Lvisit(f, H5_INDEX_NAME, H5_ITER_NATIVE, detail::link_cb, c);
    H5Fclose(f);
    for (const auto& n : ignore_root) c->items.erase("attr @" + n);
  }
  std::string d;
  int shown = 0;
  for (const auto& [k, v] : ca.items) {
    const auto it = cb.items.find(k);
    if (it == cb.items.end() || it->second != v)
      if (shown++ < 10)
        d += "  " + k + (it == cb.items.end() ? " missing in B" : " differs") + "\n";
  }
  for (const auto& [k, v] : cb.items)
    if (!ca.items.count(k) && shown++ < 10) d += "  " + k + " missing in A\n";
  return d;
}

inline std::size_t h5_item_count(const fs::path& a) {
  detail::H5Contents c;
  const hid_t f = H5Fopen(a.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return 0;
  detail::attrs(f, "", c);
  H5Lvisit(f, H5_INDEX_NAME, H5_ITER_NATIVE, detail::link_cb, &c);
  H5Fclose(f);
  return c.items.size();
}

}  // namespace reliability
