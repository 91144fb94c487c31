// H5Writer / H5Reader: round trips of every type, chunking and compression, determinism,
// atomicity (nothing left behind on failure) and InputError for every kind of bad file.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "files.h"
#include "io/errors.h"
#include "io/h5_file.h"

namespace fs = std::filesystem;
using test_support::ScratchDir;
using test_support::slurp;

namespace {

// Expects `body` to throw InputError whose message contains every one of `parts`.
template <class F>
void expect_input_error(F body, const std::vector<std::string>& parts) {
  try {
    body();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const io::InputError& e) {
    for (const auto& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
          << "message '" << e.what() << "' lacks '" << p << "'";
  }
}

void write_sample(const fs::path& path) {
  io::H5Writer w(path.string());
  w.write("a/b/matrix", std::vector<double>{1.5, -2.25, 0.1, 1e-310, -0.0, 3e300}, {2, 3});
  w.write("ints", std::vector<std::int64_t>{-1, 0, std::numeric_limits<std::int64_t>::max()});
  w.write("empty", std::vector<double>{});
  w.write_strings("names", {"pair", "floor", "", "ünïcode"});
  w.attr("/", "pi", 3.141592653589793);
  w.attr("/", "n", std::int64_t{-42});
  w.attr("/", "small", 7);
  w.attr("/", "seed", std::uint64_t{18446744073709551615ull});
  w.attr("/", "text", std::string("line one\nline two"));
  w.attr("a/b/matrix", "unit", "d_1");
  w.attr("/new/group", "edges", std::vector<double>{2.0, 3.0, 4.5});
  w.attr("/new/group", "boundary", std::vector<std::string>{"periodic", "periodic", "none"});
  w.attr_ints("/h5md", "version", {1, 1});
  w.attr("/", "pi", 3.0);  // replaces
  w.commit();
}

}  // namespace

// Runs `expect_input_error` with the statement's text in the failure trace.
#define EXPECT_INPUT_ERROR(statement, ...)                 \
  do {                                                     \
    SCOPED_TRACE(#statement);                              \
    expect_input_error([&] { statement; }, {__VA_ARGS__}); \
  } while (false)

TEST(H5File, RoundTripsEveryType) {
  const ScratchDir dir("h5_file");
  const auto path = dir / "x.h5";
  write_sample(path);
  ASSERT_TRUE(fs::exists(path));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);

  io::H5Reader r(path.string());
  std::vector<std::uint64_t> shape;
  const auto m = r.doubles("a/b/matrix", &shape);
  EXPECT_EQ(shape, (std::vector<std::uint64_t>{2, 3}));
  const std::vector<double> want{1.5, -2.25, 0.1, 1e-310, -0.0, 3e300};
  ASSERT_EQ(m.size(), want.size());
  for (std::size_t i = 0; i < m.size(); ++i)
    EXPECT_EQ(std::memcmp(&m[i], &want[i], sizeof(double)), 0) << i;
  EXPECT_TRUE(std::signbit(m[4]));
  EXPECT_EQ(r.int64s("/ints", &shape),
            (std::vector<std::int64_t>{-1, 0, std::numeric_limits<std::int64_t>::max()}));
  EXPECT_EQ(shape, (std::vector<std::uint64_t>{3}));
  EXPECT_TRUE(r.doubles("empty", &shape).empty());
  EXPECT_EQ(shape, (std::vector<std::uint64_t>{0}));
  EXPECT_EQ(r.strings("names"), (std::vector<std::string>{"pair", "floor", "", "ünïcode"}));
  EXPECT_EQ(r.attr_double("/", "pi"), 3.0);
  EXPECT_EQ(r.attr_int("/", "n"), -42);
  EXPECT_EQ(r.attr_int("/", "small"), 7);
  EXPECT_EQ(r.attr_uint64("/", "seed"), 18446744073709551615ull);
  EXPECT_EQ(r.attr_string("/", "text"), "line one\nline two");
  EXPECT_EQ(r.attr_string("/a/b/matrix", "unit"), "d_1");
  EXPECT_EQ(r.attr_doubles("new/group", "edges"), (std::vector<double>{2.0, 3.0, 4.5}));
  EXPECT_EQ(r.attr_strings("new/group", "boundary"),
            (std::vector<std::string>{"periodic", "periodic", "none"}));
  EXPECT_EQ(r.attr_ints("h5md", "version"), (std::vector<std::int64_t>{1, 1}));
  EXPECT_TRUE(r.exists("/a/b"));
  EXPECT_TRUE(r.exists("a/b/matrix"));
  EXPECT_FALSE(r.exists("a/c/matrix"));
  EXPECT_FALSE(r.exists("nothing/at/all"));
  EXPECT_TRUE(r.has_attr("/", "seed"));
  EXPECT_FALSE(r.has_attr("/", "nope"));
  EXPECT_EQ(r.members("/"),
            (std::vector<std::string>{"a", "empty", "h5md", "ints", "names", "new"}));
  EXPECT_EQ(r.attr_names("/"), (std::vector<std::string>{"n", "pi", "seed", "small", "text"}));
}

// Whether `type` is a fixed-length string type; closes it.
static bool fixed_length_string(hid_t type) {
  const bool fixed = H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) == 0;
  H5Tclose(type);
  return fixed;
}

TEST(H5File, StringsAreWrittenFixedLength) {
  // Variable-length strings would live in the unchecksummed global heap (see h5_file.cpp).
  const ScratchDir dir("h5_file");
  const auto path = dir / "x.h5";
  write_sample(path);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, "/names", H5P_DEFAULT);
  EXPECT_TRUE(fixed_length_string(H5Dget_type(d)));
  H5Dclose(d);
  for (const auto& [obj, name] :
       {std::pair{"/", "text"}, {"/new/group", "boundary"}, {"/a/b/matrix", "unit"}}) {
    const hid_t a = H5Aopen_by_name(f, obj, name, H5P_DEFAULT, H5P_DEFAULT);
    EXPECT_TRUE(fixed_length_string(H5Aget_type(a))) << obj << " " << name;
    H5Aclose(a);
  }
  H5Fclose(f);
}

TEST(H5File, VariableLengthStringsAreRefusedNamingTheObject) {
  const ScratchDir dir("h5_file");
  const auto path = dir / "x.h5";
  write_sample(path);
  {  // Add a variable-length string attribute and dataset, as h5py writes them by default.
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    const hid_t scalar = H5Screate(H5S_SCALAR);
    const char* text = "written by someone else";
    const hid_t a = H5Acreate2(f, "vlen", t, scalar, H5P_DEFAULT, H5P_DEFAULT);
    EXPECT_GE(H5Awrite(a, t, &text), 0);
    H5Aclose(a);
    const hid_t ds = H5Dcreate2(f, "vlen_names", t, scalar, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    EXPECT_GE(H5Dwrite(ds, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text), 0);
    H5Dclose(ds);
    H5Sclose(scalar);
    H5Tclose(t);
    H5Fclose(f);
  }
  io::H5Reader r(path.string());
  EXPECT_INPUT_ERROR(r.attr_string("/", "vlen"), path.string(), "attribute vlen",
                     "variable-length string", "fixed-length");
  EXPECT_INPUT_ERROR(r.strings("vlen_names"), path.string(), "/vlen_names",
                     "variable-length string");
  EXPECT_EQ(r.attr_string("/", "text"), "line one\nline two");  // the file's own strings still read
}

TEST(H5File, LargeDatasetsAreChunkedAndCompressedSmallOnesNot) {
  const ScratchDir dir("h5_file");
  const auto path = dir / "x.h5";
  std::vector<double> big(20000 * 3);  // 480 KB
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<double>(i / 64);
  {
    io::H5Writer w(path.string());
    w.write("big", big, {20000, 3});
    w.write("small", std::vector<double>(8000, 1.0));  // exactly 64000 B: contiguous
    w.commit();
  }
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const auto& [name, chunked] : {std::pair{"big", true}, std::pair{"small", false}}) {
    const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    const hid_t dcpl = H5Dget_create_plist(d);
    EXPECT_EQ(H5Pget_layout(dcpl) == H5D_CHUNKED, chunked) << name;
    if (chunked) {
      ASSERT_EQ(H5Pget_nfilters(dcpl), 1);
      unsigned flags = 0, level = 0;
      std::size_t n = 1;
      EXPECT_EQ(H5Pget_filter2(dcpl, 0, &flags, &n, &level, 0, nullptr, nullptr),
                H5Z_FILTER_DEFLATE);
      EXPECT_EQ(level, 4u);
    }
    H5Pclose(dcpl);
    H5Dclose(d);
  }
  H5Fclose(f);
  io::H5Reader r(path.string());
  EXPECT_EQ(r.doubles("big"), big);
  EXPECT_LT(fs::file_size(path), big.size() * sizeof(double) / 4);  // compression did something
}

TEST(H5File, SameDataGivesIdenticalFiles) {
  const ScratchDir dir("h5_file");
  write_sample(dir / "one.h5");
  write_sample(dir / "two.h5");
  const auto a = slurp(dir / "one.h5"), b = slurp(dir / "two.h5");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "files differ although the data are the same";
}

TEST(H5File, WriterWithoutCommitLeavesNothing) {
  const ScratchDir dir("h5_file");
  {
    io::H5Writer w((dir / "x.h5").string());
    w.write("v", std::vector<double>{1, 2, 3});
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(H5File, UnwritablePathThrowsAndLeavesNothing) {
  const ScratchDir dir("h5_file");
  std::ofstream(dir / "file") << "x";
  // The parent "directory" is a regular file, so nothing can be created below it.
  EXPECT_THROW(io::H5Writer((dir / "file" / "x.h5").string()), io::RunError);
  EXPECT_THROW(io::H5Writer((dir / "missing_dir" / "x.h5").string()), io::RunError);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(H5File, WriterRejectsShapeMismatchAndDuplicates) {
  const ScratchDir dir("h5_file");
  io::H5Writer w((dir / "x.h5").string());
  EXPECT_THROW(w.write("v", std::vector<double>{1, 2, 3}, {2, 2}), io::RunError);
  w.write("v", std::vector<double>{1, 2, 3, 4}, {2, 2});
  EXPECT_THROW(w.write("v", std::vector<double>{1}), io::RunError);
  w.commit();
  EXPECT_THROW(w.write("w", std::vector<double>{1}), io::RunError);
}

TEST(H5File, ReaderErrorsNameTheFileAndTheObject) {
  const ScratchDir dir("h5_file");
  const auto path = (dir / "x.h5").string();
  write_sample(path);
  io::H5Reader r(path);
  EXPECT_INPUT_ERROR(r.doubles("a/b/nothing"), path, "/a/b/nothing", "missing");
  EXPECT_INPUT_ERROR(r.doubles("ints"), path, "/ints", "floating-point");
  EXPECT_INPUT_ERROR(r.int64s("a/b/matrix"), path, "/a/b/matrix", "integer");
  EXPECT_INPUT_ERROR(r.strings("ints"), path, "/ints", "string");
  EXPECT_INPUT_ERROR(r.doubles("a/b"), path, "/a/b", "dataset");
  EXPECT_INPUT_ERROR(r.attr_double("/", "missing_attr"), path, "missing_attr");
  EXPECT_INPUT_ERROR(r.attr_double("/nope", "pi"), path, "/nope");
  EXPECT_INPUT_ERROR(r.attr_int("/", "pi"), path, "pi", "integer");
  EXPECT_INPUT_ERROR(r.attr_string("/", "pi"), path, "pi", "string");
  EXPECT_INPUT_ERROR(r.attr_double("/", "text"), path, "text", "numeric");
  EXPECT_INPUT_ERROR(r.attr_double("/new/group", "edges"), path, "edges", "3 values");
  EXPECT_INPUT_ERROR(r.attr_uint64("/", "n"), path, "n", "negative");
  EXPECT_INPUT_ERROR(r.attr_int("/", "seed"), path, "seed", "int64 range");
}

TEST(H5File, MissingTruncatedAndForeignFilesAreInputErrors) {
  const ScratchDir dir("h5_file");
  const auto good = dir / "good.h5";
  {
    io::H5Writer w(good.string());
    std::vector<double> v(40000);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<double>(i);
    w.write("v", v);
    w.commit();
  }
  EXPECT_INPUT_ERROR(io::H5Reader r((dir / "absent.h5").string()), (dir / "absent.h5").string(),
                     "not found");
  std::ofstream(dir / "text.h5") << "this is not HDF5\n";
  EXPECT_INPUT_ERROR(io::H5Reader r((dir / "text.h5").string()), (dir / "text.h5").string(),
                     "not an HDF5");
  fs::copy_file(good, dir / "truncated.h5");
  fs::resize_file(dir / "truncated.h5", fs::file_size(good) / 2);
  expect_input_error(
      [&] {
        io::H5Reader r((dir / "truncated.h5").string());
        r.doubles("v");
      },
      {(dir / "truncated.h5").string()});
}

TEST(H5File, CorruptCompressedChunkIsAnInputErrorNamingTheDataset) {
  const ScratchDir dir("h5_file");
  const auto path = dir / "x.h5";
  {
    io::H5Writer w(path.string());
    std::vector<double> v(40000);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = std::cos(static_cast<double>(i));
    w.write("grp/v", v);
    w.commit();
  }
  // Finds the first chunk's bytes in the file and overwrites them with garbage.
  haddr_t address = 0;
  hsize_t size = 0;
  {
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, "grp/v", H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    hsize_t offset[1];
    unsigned mask = 0;
    ASSERT_GE(H5Dget_chunk_info(d, space, 0, offset, &mask, &address, &size), 0);
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
  }
  ASSERT_GT(size, 64u);
  {
    std::fstream io(path, std::ios::in | std::ios::out | std::ios::binary);
    io.seekp(static_cast<std::streamoff>(address));
    const std::string garbage(64, '\xA5');
    io.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  {
    io::H5Reader r(path.string());
    EXPECT_INPUT_ERROR(r.doubles("grp/v"), path.string(), "/grp/v", "corrupt");
  }
  // (The reader is closed first: HDF5 would reuse a file that is still open.)
  // A corrupt signature makes the whole file unreadable.
  {
    std::fstream io(path, std::ios::in | std::ios::out | std::ios::binary);
    io.write("XXXXXXXX", 8);
  }
  EXPECT_INPUT_ERROR(io::H5Reader bad(path.string()), path.string());
}
