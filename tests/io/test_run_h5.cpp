// RUN.h5: bit-exact round trip of a synthetic RunRecord, deterministic bytes, the H5MD layout,
// and an InputError naming the file and the dataset for every kind of damage.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>

#include "files.h"
#include "io/errors.h"
#include "io/h5_file.h"
#include "io/run_h5.h"
#include "synthetic_record.h"

namespace fs = std::filesystem;
using h5test::synthetic_record;
using test_support::ScratchDir;
using test_support::slurp;

namespace {

// Bitwise equality of two double vectors (so -0.0 != 0.0 and subnormals count).
void expect_bits(const std::vector<double>& a, const std::vector<double>& b,
                 const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_TRUE(a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0)
      << what << " differs";
}

void expect_bits(double a, double b, const std::string& what) {
  EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << what << ": " << a << " vs " << b;
}

void expect_same_record(const core::RunRecord& a, const core::RunRecord& b, bool snapshots) {
  EXPECT_EQ(a.run_json, b.run_json);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.code_version, b.code_version);
  EXPECT_EQ(a.scene, b.scene);
  expect_bits(a.d, b.d, "d");
  expect_bits(a.l, b.l, "l");
  expect_bits(a.L, b.L, "L");
  expect_bits(a.z_top, b.z_top, "z_top");
  expect_bits(a.mass, b.mass, "mass");
  expect_bits(a.g, b.g, "g");
  EXPECT_EQ(a.N, b.N);
  expect_bits(a.t_eq, b.t_eq, "t_eq");
  expect_bits(a.t_meas, b.t_meas, "t_meas");
  expect_bits(a.t_end, b.t_end, "t_end");
  expect_bits(a.wall_s, b.wall_s, "wall_s");
  expect_bits(a.energy_balance_rel_err, b.energy_balance_rel_err, "energy_balance_rel_err");
  EXPECT_EQ(a.events, b.events);
  expect_bits(a.series.time, b.series.time, "series.time");
  EXPECT_EQ(a.series.step, b.series.step);
  expect_bits(a.series.z_cm, b.series.z_cm, "z_cm");
  expect_bits(a.series.kinetic_energy, b.series.kinetic_energy, "kinetic_energy");
  expect_bits(a.series.potential_energy, b.series.potential_energy, "potential_energy");
  expect_bits(a.series.dissipated_energy, b.series.dissipated_energy, "dissipated_energy");
  expect_bits(a.series.floor_work, b.series.floor_work, "floor_work");
  expect_bits(a.series.floor_z, b.series.floor_z, "floor_z");
  if (snapshots) {
    ASSERT_EQ(a.snapshots.size(), b.snapshots.size());
    for (std::size_t t = 0; t < a.snapshots.size(); ++t) {
      expect_bits(a.snapshots[t].time, b.snapshots[t].time, "snapshot time");
      EXPECT_EQ(a.snapshots[t].step, b.snapshots[t].step);
      expect_bits(a.snapshots[t].position, b.snapshots[t].position, "position");
      expect_bits(a.snapshots[t].velocity, b.snapshots[t].velocity, "velocity");
      EXPECT_EQ(a.snapshots[t].image, b.snapshots[t].image) << "image of snapshot " << t;
    }
  }
  const auto &p = a.profiles, &q = b.profiles;
  expect_bits(p.z_lo, q.z_lo, "z_lo");
  expect_bits(p.dz, q.dz, "dz");
  EXPECT_EQ(p.n_slabs, q.n_slabs);
  expect_bits(p.block_t0, q.block_t0, "block_t0");
  expect_bits(p.block_duration, q.block_duration, "block_duration");
  EXPECT_EQ(p.block_samples, q.block_samples);
  expect_bits(p.volume, q.volume, "volume");
  expect_bits(p.volume_v, q.volume_v, "volume_v");
  expect_bits(p.volume_v2, q.volume_v2, "volume_v2");
  expect_bits(p.centre_mass, q.centre_mass, "centre_mass");
  expect_bits(p.kinetic_flux, q.kinetic_flux, "kinetic_flux");
  expect_bits(p.collision_flux, q.collision_flux, "collision_flux");
  EXPECT_EQ(p.samples_above_top, q.samples_above_top);
}

// Every dataset below `group`, recursively.
void datasets(const io::H5Reader& r, const std::string& group, std::vector<std::string>& out) {
  for (const auto& m : r.members(group)) {
    const std::string path = (group == "/" ? "" : group) + "/" + m;
    hid_t f = H5Fopen(r.path().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    H5O_info_t info;
    H5Oget_info_by_name(f, path.c_str(), &info, H5P_DEFAULT);
    H5Fclose(f);
    if (info.type == H5O_TYPE_GROUP)
      datasets(r, path, out);
    else
      out.push_back(path);
  }
}

// The number of names (hard links) of the object at `path`.
unsigned links_to(const std::string& file, const std::string& path) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  H5O_info_t info;
  const herr_t got = H5Oget_info_by_name(f, path.c_str(), &info, H5P_DEFAULT);
  H5Fclose(f);
  return got < 0 ? 0 : info.rc;
}

// Opens `path` read-write and hands the file to `edit`.
void edit_file(const fs::path& path, const std::function<void(hid_t)>& edit) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  edit(f);
  H5Fclose(f);
}

template <class T>
void replace_dataset(hid_t f, const std::string& name, const std::vector<T>& v,
                     const std::vector<hsize_t>& dims, hid_t file_type, hid_t memory_type) {
  H5Ldelete(f, name.c_str(), H5P_DEFAULT);
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t d =
      H5Dcreate2(f, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(d);
  H5Sclose(space);
}

void replace_doubles(hid_t f, const std::string& name, const std::vector<double>& v,
                     const std::vector<hsize_t>& dims) {
  replace_dataset(f, name, v, dims, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
}

void replace_int64s(hid_t f, const std::string& name, const std::vector<std::int64_t>& v,
                    const std::vector<hsize_t>& dims) {
  replace_dataset(f, name, v, dims, H5T_STD_I64LE, H5T_NATIVE_INT64);
}

// Expects read_run_h5 (and read_run_h5_series) of `path` to throw InputError naming `path`
// and `object`.
void expect_rejected(const fs::path& path, const std::string& object, bool series_too = true) {
  for (int series = 0; series < (series_too ? 2 : 1); ++series) {
    try {
      if (series)
        io::read_run_h5_series(path.string());
      else
        io::read_run_h5(path.string());
      ADD_FAILURE() << "no InputError for damaged " << object << (series ? " (series)" : "");
    } catch (const io::InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path.string()), std::string::npos) << m;
      EXPECT_NE(m.find(object), std::string::npos) << "message '" << m << "' lacks " << object;
    }
  }
}

}  // namespace

TEST(RunH5, RoundTripIsBitForBit) {
  const ScratchDir dir("run_h5");
  for (const std::string scene : {"leidenfrost", "box", "ball"}) {
    SCOPED_TRACE(scene);
    const auto rec = synthetic_record(scene, 5, 4, 13, 3, 7);
    const auto path = dir / (scene + ".h5");
    io::write_run_h5(path.string(), rec);
    expect_same_record(io::read_run_h5(path.string()), rec, true);
    const auto series = io::read_run_h5_series(path.string());
    EXPECT_TRUE(series.snapshots.empty());
    expect_same_record(series, rec, false);
  }
  // Nothing but the three files (no temporaries).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 3);
}

TEST(RunH5, EmptySeriesAndSnapshotsRoundTrip) {
  const ScratchDir dir("run_h5");
  const auto rec = synthetic_record("leidenfrost", 3, 0, 0, 0, 4);
  io::write_run_h5((dir / "RUN.h5").string(), rec);
  expect_same_record(io::read_run_h5((dir / "RUN.h5").string()), rec, true);
}

TEST(RunH5, H5mdLayout) {
  const ScratchDir dir("run_h5");
  const auto path = (dir / "RUN.h5").string();
  const auto rec = synthetic_record("leidenfrost", 5, 4, 13, 3, 7);
  io::write_run_h5(path, rec);
  io::H5Reader r(path);
  EXPECT_EQ(r.attr_ints("/h5md", "version"), (std::vector<std::int64_t>{1, 1}));
  EXPECT_EQ(r.attr_string("/h5md/creator", "name"), "granular-leidenfrost simulate");
  EXPECT_EQ(r.attr_string("/h5md/creator", "version"), rec.code_version);
  EXPECT_FALSE(r.attr_string("/h5md/author", "name").empty());
  EXPECT_EQ(r.attr_int("/particles/all/box", "dimension"), 3);
  EXPECT_EQ(r.attr_strings("/particles/all/box", "boundary"),
            (std::vector<std::string>{"periodic", "periodic", "none"}));
  std::vector<std::uint64_t> shape;
  // A cuboid box: edges [T][3], H5MD's vector form.
  const auto edges = r.doubles("/particles/all/box/edges/value", &shape);
  EXPECT_EQ(shape, (std::vector<std::uint64_t>{4, 3}));
  EXPECT_EQ(edges, (std::vector<double>{rec.l, rec.l, rec.z_top, rec.l, rec.l, rec.z_top, rec.l,
                                        rec.l, rec.z_top, rec.l, rec.l, rec.z_top}));
  r.doubles("/particles/all/position/value", &shape);
  EXPECT_EQ(shape, (std::vector<std::uint64_t>{4, 5, 3}));
  const auto image = r.int64s("/particles/all/image/value", &shape);
  EXPECT_EQ(shape, (std::vector<std::uint64_t>{4, 5, 3}));
  EXPECT_EQ(image[15 + 4], rec.snapshots[1].image[4]);
  EXPECT_FALSE(r.has_attr("/particles/all/image/value", "unit"));
  // One step and one time for position, velocity, image and box/edges: four names each.
  for (const char* element : {"position", "velocity", "image", "box/edges"})
    for (const char* axis : {"step", "time"}) {
      const std::string name = std::string("/particles/all/") + element + "/" + axis;
      EXPECT_EQ(links_to(path, name), 4u) << name;
    }
  EXPECT_EQ(r.int64s("/particles/all/velocity/step").size(), 4u);
  for (const char* o : {"z_cm", "kinetic_energy", "potential_energy", "dissipated_energy",
                        "floor_work", "floor_z"}) {
    const std::string element = std::string("/observables/") + o;
    EXPECT_EQ(r.doubles(element + "/value").size(), 13u) << o;
    EXPECT_EQ(r.int64s(element + "/step"), rec.series.step) << o;
    EXPECT_EQ(links_to(path, element + "/step"), 6u) << o;  // the six observables share them
    EXPECT_EQ(links_to(path, element + "/time"), 6u) << o;
  }
  r.doubles("/profiles/volume_v", &shape);
  EXPECT_EQ(shape, (std::vector<std::uint64_t>{3, 7, 3}));
  r.doubles("/profiles/kinetic_flux", &shape);
  EXPECT_EQ(shape, (std::vector<std::uint64_t>{3, 7}));
  EXPECT_EQ(r.attr_int("/profiles", "n_slabs"), 7);
  EXPECT_EQ(r.attr_int("/", "events_pair"), 123456789012);
  EXPECT_EQ(r.attr_string("/", "run_json"), rec.run_json);
  EXPECT_EQ(r.attr_uint64("/", "seed"), rec.seed);
  EXPECT_EQ(r.attr_double("/", "t_end"), rec.t_end);

  io::write_run_h5((dir / "box.h5").string(), synthetic_record("box", 5, 2, 3, 0, 0));
  io::H5Reader b((dir / "box.h5").string());
  EXPECT_EQ(b.attr_strings("/particles/all/box", "boundary"),
            (std::vector<std::string>{"periodic", "periodic", "periodic"}));
  EXPECT_EQ(b.doubles("/particles/all/box/edges/value"),
            (std::vector<double>{9.75, 9.75, 9.75, 9.75, 9.75, 9.75}));
  EXPECT_FALSE(b.exists("/profiles"));
  // A record without images (another writer's, or a synthetic one): no image element, and
  // read back without images.
  auto plain = synthetic_record("box", 5, 2, 3, 0, 0);
  for (auto& snap : plain.snapshots) snap.image.clear();
  io::write_run_h5((dir / "plain.h5").string(), plain);
  EXPECT_FALSE(io::H5Reader((dir / "plain.h5").string()).exists("/particles/all/image"));
  expect_same_record(io::read_run_h5((dir / "plain.h5").string()), plain, true);
}

// The H5MD units module and unit strings, and the time-independent particle elements.
TEST(RunH5, H5mdUnitsAndParticleTable) {
  const ScratchDir dir("run_h5");
  const auto path = (dir / "RUN.h5").string();
  auto rec = synthetic_record("leidenfrost", 5, 4, 13, 3, 7);
  rec.d = 0.5;
  rec.mass = 0.125;
  io::write_run_h5(path, rec);
  io::H5Reader r(path);
  EXPECT_EQ(r.attr_ints("/h5md/modules/units", "version"), (std::vector<std::int64_t>{1, 0}));
  const std::vector<std::pair<std::string, std::string>> units{
      {"/particles/all/position/value", "d1"},
      {"/particles/all/position/time", "tau"},
      {"/particles/all/velocity/value", "d1 tau-1"},
      {"/particles/all/box/edges/value", "d1"},
      {"/particles/all/diameter", "d1"},
      {"/particles/all/mass", "m1"},
      {"/observables/floor_work/value", "m1 d1+2 tau-2"},
      {"/observables/z_cm/time", "tau"}};
  for (const auto& [object, unit] : units) EXPECT_EQ(r.attr_string(object, "unit"), unit) << object;
  EXPECT_FALSE(r.has_attr("/particles/all/position/step", "unit"));
  EXPECT_EQ(r.doubles("/particles/all/diameter"), std::vector<double>(5, 0.5));
  EXPECT_EQ(r.doubles("/particles/all/mass"), std::vector<double>(5, 0.125));
  EXPECT_EQ(r.int64s("/particles/all/species"), std::vector<std::int64_t>(5, 0));
  EXPECT_EQ(r.int64s("/particles/all/id"), (std::vector<std::int64_t>{0, 1, 2, 3, 4}));
}

// RUN.xdmf and its view file beside RUN.h5: one grid per snapshot naming the views, whose
// values are the snapshots' rows; nothing for a record without snapshots.
TEST(RunXdmf, GridsAndViewsBesideRunH5) {
  const ScratchDir dir("run_h5");
  const auto path = (dir / "RUN.h5").string();
  const auto rec = synthetic_record("leidenfrost", 5, 4, 13, 3, 7);
  EXPECT_EQ(io::write_run_xdmf(path, rec), (dir / "RUN.xdmf").string());
  io::write_run_h5(path, rec);
  const std::string xdmf = slurp(dir / "RUN.xdmf");
  std::size_t grids = 0;
  for (auto at = xdmf.find("GridType=\"Uniform\""); at != std::string::npos;
       at = xdmf.find("GridType=\"Uniform\"", at + 1))
    ++grids;
  EXPECT_EQ(grids, 4u);
  EXPECT_NE(xdmf.find(">RUN.xdmf.h5:/position/3</DataItem>"), std::string::npos);
  // The positions once more as an attribute of every grid (meshio reads those per step).
  EXPECT_NE(xdmf.find("<Attribute Name=\"position\" AttributeType=\"Vector\" Center=\"Node\">"
                      "<DataItem Dimensions=\"5 3\" NumberType=\"Float\" Precision=\"8\" "
                      "Format=\"HDF\">RUN.xdmf.h5:/position/3</DataItem></Attribute>"),
            std::string::npos);
  EXPECT_NE(xdmf.find(">RUN.h5:/particles/all/diameter</DataItem>"), std::string::npos);
  io::H5Reader views((dir / "RUN.xdmf.h5").string());
  for (std::size_t t = 0; t < 4; ++t) {
    EXPECT_EQ(views.doubles("/position/" + std::to_string(t)), rec.snapshots[t].position);
    EXPECT_EQ(views.doubles("/velocity/" + std::to_string(t)), rec.snapshots[t].velocity);
  }
  const auto empty = synthetic_record("leidenfrost", 3, 0, 0, 0, 4);
  EXPECT_EQ(io::write_run_xdmf((dir / "empty.h5").string(), empty), "");
  EXPECT_FALSE(fs::exists(dir / "empty.xdmf"));
  EXPECT_FALSE(fs::exists(dir / "empty.xdmf.h5"));
}

TEST(RunH5, WritingTwiceGivesIdenticalBytes) {
  const ScratchDir dir("run_h5");
  const auto rec = synthetic_record("leidenfrost", 3000, 3, 40, 5, 9);  // position is chunked
  io::write_run_h5((dir / "a.h5").string(), rec);
  io::write_run_h5((dir / "b.h5").string(), rec);
  io::H5Reader a((dir / "a.h5").string()), b((dir / "b.h5").string());
  std::vector<std::string> names;
  datasets(a, "/", names);
  EXPECT_GE(names.size(), 30u);
  for (const auto& n : names) {
    hid_t f = H5Fopen(a.path().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, n.c_str(), H5P_DEFAULT);
    const hid_t type = H5Dget_type(d);
    const H5T_class_t cls = H5Tget_class(type);
    H5Tclose(type);
    H5Dclose(d);
    H5Fclose(f);
    if (cls == H5T_FLOAT) {
      expect_bits(a.doubles(n), b.doubles(n), n);
    } else {
      EXPECT_EQ(a.int64s(n), b.int64s(n)) << n;
    }
  }
  const auto bytes_a = slurp(dir / "a.h5"), bytes_b = slurp(dir / "b.h5");
  EXPECT_GT(bytes_a.size(), 1000u);
  EXPECT_TRUE(bytes_a == bytes_b) << "the two files differ byte-wise";
}

TEST(RunH5, DamagedFilesAreInputErrorsNamingTheDataset) {
  const ScratchDir dir("run_h5");
  const auto rec = synthetic_record("leidenfrost", 5, 4, 13, 3, 7);
  const auto good = dir / "good.h5";
  io::write_run_h5(good.string(), rec);
  int k = 0;
  // Copies the good file, applies `edit`, and expects the damage to be reported.
  auto check = [&](const std::string& object, const std::function<void(hid_t)>& edit,
                   bool series_too = true) {
    SCOPED_TRACE(object);
    const auto path = dir / ("bad" + std::to_string(k++) + ".h5");
    fs::copy_file(good, path);
    edit_file(path, edit);
    expect_rejected(path, object, series_too);
  };
  check("/observables/floor_z/value",
        [](hid_t f) { H5Ldelete(f, "/observables/floor_z/value", H5P_DEFAULT); });
  check("/profiles/collision_flux",
        [](hid_t f) { H5Ldelete(f, "/profiles/collision_flux", H5P_DEFAULT); });
  check("/particles/all/position/value", [&](hid_t f) {
    replace_doubles(f, "/particles/all/position/value", std::vector<double>(4 * 6 * 3, 1.0),
                    {4, 6, 3});
  });
  check("/observables/kinetic_energy/value", [&](hid_t f) {
    replace_doubles(f, "/observables/kinetic_energy/value", std::vector<double>(12, 1.0), {12});
  });
  check("/profiles/volume_v", [&](hid_t f) {
    replace_doubles(f, "/profiles/volume_v", std::vector<double>(3 * 7, 1.0), {3, 7});
  });
  check(
      "/particles/all/velocity/value",
      [&](hid_t f) {
        std::vector<double> v(4 * 5 * 3, 0.5);
        v[37] = std::numeric_limits<double>::quiet_NaN();
        replace_doubles(f, "/particles/all/velocity/value", v, {4, 5, 3});
      },
      false);  // the series reader does not read the snapshot values
  check("/observables/z_cm/value", [&](hid_t f) {
    std::vector<double> v(13, 0.5);
    v[12] = std::numeric_limits<double>::infinity();
    replace_doubles(f, "/observables/z_cm/value", v, {13});
  });
  check("/observables/floor_work/time", [&](hid_t f) {
    replace_doubles(f, "/observables/floor_work/time", std::vector<double>(13, 0.0), {13});
  });
  check("/profiles/block_duration", [&](hid_t f) {
    std::vector<double> v(3, 1.0);
    v[1] = std::numeric_limits<double>::quiet_NaN();
    replace_doubles(f, "/profiles/block_duration", v, {3});
  });
  check("scene", [](hid_t f) {
    H5Adelete(f, "scene");
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 4);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(f, "scene", type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, "slab");
    H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
  });
  check("t_meas", [](hid_t f) { H5Adelete(f, "t_meas"); });
  check("/particles/all/box/edges/value", [&](hid_t f) {
    replace_doubles(f, "/particles/all/box/edges/value", std::vector<double>(4 * 3, 3.0), {4, 3});
  });
  // The triclinic form of the same box is not what this file holds.
  check("/particles/all/box/edges/value", [&](hid_t f) {
    std::vector<double> v(4 * 9, 0.0);
    for (int t = 0; t < 4; ++t) v[t * 9] = v[t * 9 + 4] = rec.l, v[t * 9 + 8] = rec.z_top;
    replace_doubles(f, "/particles/all/box/edges/value", v, {4, 3, 3});
  });
  check("/particles/all/image/value", [&](hid_t f) {
    replace_int64s(f, "/particles/all/image/value", std::vector<std::int64_t>(4 * 4 * 3, 0),
                   {4, 4, 3});
  });
  check(
      "/particles/all/image/value",
      [&](hid_t f) {
        std::vector<std::int64_t> v(4 * 5 * 3, 0);
        v[20] = std::int64_t{1} << 31;
        replace_int64s(f, "/particles/all/image/value", v, {4, 5, 3});
      },
      false);  // the series reader does not read the image values
  check("/particles/all/velocity/step", [&](hid_t f) {
    // An unlinked copy that differs from position's step.
    replace_int64s(f, "/particles/all/velocity/step", {3, 5003, 10003, 15004}, {4});
  });
  check("/h5md", [](hid_t f) { H5Ldelete(f, "/h5md", H5P_DEFAULT); });
}

TEST(RunH5, TruncatedAndCorruptFilesAreInputErrors) {
  const ScratchDir dir("run_h5");
  const auto rec = synthetic_record("leidenfrost", 3000, 3, 13, 3, 7);
  const auto good = dir / "good.h5";
  io::write_run_h5(good.string(), rec);

  fs::copy_file(good, dir / "truncated.h5");
  fs::resize_file(dir / "truncated.h5", fs::file_size(good) * 2 / 3);
  expect_rejected(dir / "truncated.h5", "truncated");

  // Garbage over the first compressed chunk of the positions.
  haddr_t address = 0;
  hsize_t size = 0;
  edit_file(good, [&](hid_t f) {
    const hid_t d = H5Dopen2(f, "/particles/all/position/value", H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    hsize_t offset[3];
    unsigned mask = 0;
    ASSERT_GE(H5Dget_chunk_info(d, space, 0, offset, &mask, &address, &size), 0);
    H5Sclose(space);
    H5Dclose(d);
  });
  ASSERT_GT(size, 100u);
  fs::copy_file(good, dir / "corrupt.h5");
  {
    std::fstream io(dir / "corrupt.h5", std::ios::in | std::ios::out | std::ios::binary);
    io.seekp(static_cast<std::streamoff>(address + 2));
    const std::string garbage(100, '\x5A');
    io.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  expect_rejected(dir / "corrupt.h5", "/particles/all/position/value", false);
  // The series reader does not touch the position values, so it still succeeds.
  EXPECT_NO_THROW(io::read_run_h5_series((dir / "corrupt.h5").string()));

  std::ofstream(dir / "text.h5") << "{\"not\": \"hdf5\"}\n";
  expect_rejected(dir / "text.h5", "not an HDF5");
  expect_rejected(dir / "absent.h5", "not found");
}

TEST(RunH5, FailedWritesLeaveNothingBehind) {
  const ScratchDir dir("run_h5");
  std::ofstream(dir / "file") << "x";
  const auto rec = synthetic_record("leidenfrost", 5, 2, 3, 2, 4);
  EXPECT_THROW(io::write_run_h5((dir / "file" / "RUN.h5").string(), rec), io::RunError);
  EXPECT_THROW(io::write_run_h5((dir / "nodir" / "RUN.h5").string(), rec), io::RunError);
  auto broken = rec;
  broken.snapshots[1].velocity.pop_back();
  EXPECT_THROW(io::write_run_h5((dir / "RUN.h5").string(), broken), io::RunError);
  broken = rec;
  broken.series.floor_z.push_back(1.0);
  EXPECT_THROW(io::write_run_h5((dir / "RUN.h5").string(), broken), io::RunError);
  broken = rec;
  broken.profiles.volume_v.pop_back();
  EXPECT_THROW(io::write_run_h5((dir / "RUN.h5").string(), broken), io::RunError);
  broken = rec;
  broken.snapshots[1].image.clear();  // images in some snapshots only
  EXPECT_THROW(io::write_run_h5((dir / "RUN.h5").string(), broken), io::RunError);
  broken = rec;
  broken.snapshots[0].image.pop_back();
  EXPECT_THROW(io::write_run_h5((dir / "RUN.h5").string(), broken), io::RunError);
  broken = rec;
  broken.scene = "slab";
  EXPECT_THROW(io::write_run_h5((dir / "RUN.h5").string(), broken), io::RunError);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}
