#include "io/run_h5.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/number_text.h"
#include "io/atomic_file.h"
#include "io/errors.h"
#include "io/file_kind.h"
#include "io/h5_file.h"

namespace io {
namespace {

constexpr const char* kParticles = "/particles/all";
constexpr const char* kProfiles = "/profiles";

// A dataset or attribute name and the record member it holds.
template <class Record, class T>
struct Named {
  const char* name;
  T Record::*member;
};

// H5MD units (its "units" module): the study's reduced units (docs/PHYSICS.md section 1) as the
// unit symbols d1 (the reference diameter d_1), m1 (its mass m_1) and tau = sqrt(d_1/g), so that
// g = d1 tau-2, velocities are "d1 tau-1" and energies m_1 g d_1 are "m1 d1+2 tau-2".
constexpr const char* kUnitSystem =
    "reduced: d1 = reference diameter d_1, m1 = its mass m_1, tau = sqrt(d_1/g)";
constexpr const char* kLength = "d1";
constexpr const char* kTime = "tau";
constexpr const char* kVelocity = "d1 tau-1";
constexpr const char* kMass = "m1";
constexpr const char* kEnergy = "m1 d1+2 tau-2";

// The observables of core::TimeSeries, in file order, with their H5MD unit.
struct Observable {
  const char* name;
  std::vector<double> core::TimeSeries::*member;
  const char* unit;
};
constexpr std::array<Observable, 6> kObservables{{
    {"z_cm", &core::TimeSeries::z_cm, kLength},
    {"kinetic_energy", &core::TimeSeries::kinetic_energy, kEnergy},
    {"potential_energy", &core::TimeSeries::potential_energy, kEnergy},
    {"dissipated_energy", &core::TimeSeries::dissipated_energy, kEnergy},
    {"floor_work", &core::TimeSeries::floor_work, kEnergy},
    {"floor_z", &core::TimeSeries::floor_z, kLength},
}};

// The [block][slab] profile arrays (volume_v has a third axis of 3).
struct ProfileField {
  const char* name;
  std::vector<double> core::ProfileBlocks::*member;
  std::uint64_t components;
};
constexpr std::array<ProfileField, 6> kProfileFields{{
    {"volume", &core::ProfileBlocks::volume, 1},
    {"volume_v", &core::ProfileBlocks::volume_v, 3},
    {"volume_v2", &core::ProfileBlocks::volume_v2, 1},
    {"centre_mass", &core::ProfileBlocks::centre_mass, 1},
    {"kinetic_flux", &core::ProfileBlocks::kinetic_flux, 1},
    {"collision_flux", &core::ProfileBlocks::collision_flux, 1},
}};

// The double-valued root attributes.
constexpr std::array<Named<core::RunRecord, double>, 11> kRootDoubles{{
    {"d", &core::RunRecord::d},
    {"l", &core::RunRecord::l},
    {"L", &core::RunRecord::L},
    {"z_top", &core::RunRecord::z_top},
    {"mass", &core::RunRecord::mass},
    {"g", &core::RunRecord::g},
    {"t_eq", &core::RunRecord::t_eq},
    {"t_meas", &core::RunRecord::t_meas},
    {"t_end", &core::RunRecord::t_end},
    {"wall_s", &core::RunRecord::wall_s},
    {"energy_balance_rel_err", &core::RunRecord::energy_balance_rel_err},
}};

const std::string kEventPrefix = "events_";

// The provenance root attributes (core::RunOrigin): strings written when non-empty, numbers
// when positive; a file without them is a run started from its RUN.json alone.
constexpr std::array<Named<core::RunOrigin, std::string>, 5> kOriginStrings{{
    {"start_from", &core::RunOrigin::start_from},
    {"start_from_run_json", &core::RunOrigin::start_from_run_json},
    {"start_from_code_version", &core::RunOrigin::start_from_code_version},
    {"extended_from_code_version", &core::RunOrigin::extended_from_code_version},
    {"departures", &core::RunOrigin::departures},
}};
constexpr std::array<Named<core::RunOrigin, double>, 2> kOriginDoubles{{
    {"start_from_t_end", &core::RunOrigin::start_from_t_end},
    {"extended_from_t_meas", &core::RunOrigin::extended_from_t_meas},
}};

bool known_scene(const std::string& s) {
  return s == "leidenfrost" || s == "box" || s == "ball";
}

// The box of the scene: edges [L, L, L] (box) or [l, l, z_top]; boundaries periodic in x, y
// and, for the box scene only, in z.
std::array<double, 3> box_edges(const core::RunRecord& r) {
  if (r.scene == "box") return {r.L, r.L, r.L};
  return {r.l, r.l, r.z_top};
}
std::vector<std::string> box_boundary(const std::string& scene) {
  if (scene == "box") return {"periodic", "periodic", "periodic"};
  return {"periodic", "periodic", "none"};
}

bool has_profiles(const core::RunRecord& r) {
  return r.scene == "leidenfrost" || r.profiles.n_slabs > 0 || r.profiles.n_blocks() > 0;
}

std::string shape_text(const std::vector<std::uint64_t>& shape) {
  std::string s = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

// ---------------------------------------------------------------------------------------------
// Writing

void require_size(const std::string& path, const std::string& what, std::size_t got,
                  std::size_t want) {
  if (got != want)
    throw RunError("write_run_h5 " + path + ": " + what + " has " + std::to_string(got) +
                   " values, expected " + std::to_string(want));
}

// Whether the snapshots carry images: all of them (3N each) or none; a mix is a bug.
bool has_images(const std::string& path, const core::RunRecord& r) {
  std::size_t with = 0;
  for (std::size_t t = 0; t < r.snapshots.size(); ++t) {
    const auto& image = r.snapshots[t].image;
    if (image.empty()) continue;
    require_size(path, "snapshot " + std::to_string(t) + " image", image.size(),
                 3 * static_cast<std::size_t>(r.N));
    ++with;
  }
  if (with != 0 && with != r.snapshots.size())
    throw RunError("write_run_h5 " + path + ": " + std::to_string(with) + " of " +
                   std::to_string(r.snapshots.size()) + " snapshots carry images");
  return with == r.snapshots.size();
}

// position (its step and time the trajectory's), and sampled at the same steps velocity,
// image and the box edges, whose step and time are hard links to position's (H5MD requires it
// of box and image). The box is a cuboid: edges [T][3], H5MD's vector form.
void write_trajectory(H5Writer& w, const core::RunRecord& r) {
  const std::size_t T = r.snapshots.size();
  const auto N = static_cast<std::size_t>(r.N);
  const bool images = has_images(w.path(), r);
  std::vector<std::int64_t> step(T), image;
  std::vector<double> time(T), position, velocity, edges;
  position.reserve(T * N * 3);
  velocity.reserve(T * N * 3);
  if (images) image.reserve(T * N * 3);
  const auto e = box_edges(r);
  for (std::size_t t = 0; t < T; ++t) {
    const auto& s = r.snapshots[t];
    require_size(w.path(), "snapshot " + std::to_string(t) + " position", s.position.size(), 3 * N);
    require_size(w.path(), "snapshot " + std::to_string(t) + " velocity", s.velocity.size(), 3 * N);
    step[t] = s.step;
    time[t] = s.time;
    position.insert(position.end(), s.position.begin(), s.position.end());
    velocity.insert(velocity.end(), s.velocity.begin(), s.velocity.end());
    image.insert(image.end(), s.image.begin(), s.image.end());
    edges.insert(edges.end(), e.begin(), e.end());
  }
  const std::string p = kParticles, box = p + "/box";
  w.attr(box, "dimension", 3);
  w.attr(box, "boundary", box_boundary(r.scene));
  w.write(p + "/position/step", step);
  w.write(p + "/position/time", time);
  w.attr(p + "/position/time", "unit", kTime);
  std::vector<std::string> elements{box + "/edges", p + "/velocity"};
  if (images) elements.push_back(p + "/image");
  for (const auto& element : elements) {
    w.hard_link(p + "/position/step", element + "/step");
    w.hard_link(p + "/position/time", element + "/time");
  }
  w.write(box + "/edges/value", edges, {T, 3});
  w.write(p + "/position/value", position, {T, N, 3});
  w.write(p + "/velocity/value", velocity, {T, N, 3});
  w.attr(box + "/edges/value", "unit", kLength);
  w.attr(p + "/position/value", "unit", kLength);
  w.attr(p + "/velocity/value", "unit", kVelocity);
  if (images) w.write(p + "/image/value", image, {T, N, 3});  // counts: no unit
}

// The time-independent particle elements: one species (0) of diameter d and mass d^3, and the
// particle index as id (also the vertex list of the XDMF description).
void write_particle_table(H5Writer& w, const core::RunRecord& r) {
  const auto N = static_cast<std::size_t>(r.N);
  std::vector<std::int64_t> id(N), species(N, 0);
  for (std::size_t i = 0; i < N; ++i) id[i] = static_cast<std::int64_t>(i);
  const std::string p = kParticles;
  w.write(p + "/diameter", std::vector<double>(N, r.d));
  w.attr(p + "/diameter", "unit", kLength);
  w.write(p + "/mass", std::vector<double>(N, r.mass));
  w.attr(p + "/mass", "unit", kMass);
  w.write(p + "/species", species);
  w.write(p + "/id", id);
}

// The views of RUN.xdmf's view file: per snapshot t, /position/<t> and /velocity/<t>, its row of
// position/value and velocity/value in the RUN.h5 named `h5` (io::H5Writer::write_view).
std::string view_path(const char* element, std::size_t t) {
  return std::string("/") + element + "/" + std::to_string(t);
}
void write_views(const std::string& path, const std::string& h5, const core::RunRecord& r) {
  H5Writer w(path);
  const std::vector<std::uint64_t> shape{r.snapshots.size(), static_cast<std::uint64_t>(r.N), 3};
  for (const char* element : {"position", "velocity"})
    for (std::size_t t = 0; t < r.snapshots.size(); ++t)
      w.write_view(view_path(element, t), h5, std::string(kParticles) + "/" + element + "/value",
                   shape, t);
  w.commit();
}

// The observables are sampled together: the first holds step and time, the others hard links.
void write_observables(H5Writer& w, const core::TimeSeries& s) {
  const std::size_t S = s.time.size();
  require_size(w.path(), "series step", s.step.size(), S);
  const std::string first = std::string("/observables/") + kObservables[0].name;
  w.write(first + "/step", s.step);
  w.write(first + "/time", s.time);
  w.attr(first + "/time", "unit", kTime);
  for (const auto& o : kObservables) {
    const auto& v = s.*(o.member);
    require_size(w.path(), std::string("series ") + o.name, v.size(), S);
    const std::string element = std::string("/observables/") + o.name;
    if (element != first) {
      w.hard_link(first + "/step", element + "/step");
      w.hard_link(first + "/time", element + "/time");
    }
    w.write(element + "/value", v);
    w.attr(element + "/value", "unit", o.unit);
  }
}

void write_profiles(H5Writer& w, const core::ProfileBlocks& p) {
  const auto B = static_cast<std::size_t>(p.n_blocks());
  if (p.n_slabs < 0) throw RunError("write_run_h5 " + w.path() + ": negative n_slabs");
  const auto K = static_cast<std::size_t>(p.n_slabs);
  require_size(w.path(), "profiles block_duration", p.block_duration.size(), B);
  require_size(w.path(), "profiles block_samples", p.block_samples.size(), B);
  w.attr(kProfiles, "z_lo", p.z_lo);
  w.attr(kProfiles, "dz", p.dz);
  w.attr(kProfiles, "n_slabs", static_cast<std::int64_t>(p.n_slabs));
  w.attr(kProfiles, "samples_above_top", p.samples_above_top);
  w.write(std::string(kProfiles) + "/block_t0", p.block_t0);
  w.write(std::string(kProfiles) + "/block_duration", p.block_duration);
  w.write(std::string(kProfiles) + "/block_samples", p.block_samples);
  for (const auto& f : kProfileFields) {
    const auto& v = p.*(f.member);
    require_size(w.path(), std::string("profiles ") + f.name, v.size(), B * K * f.components);
    std::vector<std::uint64_t> shape{B, K};
    if (f.components > 1) shape.push_back(f.components);
    w.write(std::string(kProfiles) + "/" + f.name, v, shape);
  }
}

// ---------------------------------------------------------------------------------------------
// XDMF

// `text` with the XML special characters escaped (a file name in an attribute or element).
std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text)
    out += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '"' ? "&quot;" : std::string(1, c);
  return out;
}

// One element <tag attributes>inner</tag> on a line of its own.
std::string xml(const std::string& tag, const std::string& attributes, const std::string& inner) {
  return "    <" + tag + " " + attributes + ">" + inner + "</" + tag + ">\n";
}

// An HDF DataItem naming dataset `object` of the file `h5` (relative to the XDMF file).
std::string data_item(const std::string& h5, const std::string& object, const std::string& dims,
                      const char* type) {
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + type +
         "\" Precision=\"8\" Format=\"HDF\">" + xml_escaped(h5) + ":" + object + "</DataItem>";
}

// The grid of snapshot t: its time, a vertex per particle, its geometry (the positions, which
// ParaView reads per grid), and the attributes position, velocity and diameter. The position
// attribute repeats the geometry because meshio's time-series reader (a fixed mesh) takes the
// geometry of the first grid only and the attributes of every grid.
std::string xdmf_grid(const std::string& h5, const std::string& views, const core::RunRecord& r,
                      std::size_t t) {
  const std::string n = std::to_string(r.N), vec = n + " 3", p = kParticles;
  const auto attribute = [](const char* name, const char* kind, const std::string& item) {
    return xml("Attribute",
               std::string("Name=\"") + name + "\" AttributeType=\"" + kind + "\" Center=\"Node\"",
               item);
  };
  const std::string topology =
      "TopologyType=\"Polyvertex\" NumberOfElements=\"" + n + "\" NodesPerElement=\"1\"";
  const std::string position = data_item(views, view_path("position", t), vec, "Float");
  return "   <Grid Name=\"snapshot " + std::to_string(t) + "\" GridType=\"Uniform\">\n" +
         "    <Time Value=\"" + core::number_text(r.snapshots[t].time, 17) + "\"/>\n" +
         xml("Topology", topology, data_item(h5, p + "/id", n, "Int")) +
         xml("Geometry", "GeometryType=\"XYZ\"", position) +
         attribute("position", "Vector", position) +
         attribute("velocity", "Vector", data_item(views, view_path("velocity", t), vec, "Float")) +
         attribute("diameter", "Scalar", data_item(h5, p + "/diameter", n, "Float")) +
         "   </Grid>\n";
}

std::string xdmf_text(const std::string& h5, const std::string& views, const core::RunRecord& r) {
  std::string s =
      "<?xml version=\"1.0\" ?>\n<!-- The snapshots of " + xml_escaped(h5) +
      " (H5MD) as a time series of points, one per particle, with position, "
      "velocity and diameter; lengths in d_1, times in sqrt(d_1/g) (docs/FORMATS.md). ParaView: "
      "Point Gaussian with the scale array diameter. -->\n"
      "<Xdmf Version=\"3.0\">\n <Domain>\n"
      "  <Grid Name=\"particles\" GridType=\"Collection\" "
      "CollectionType=\"Temporal\">\n";
  for (std::size_t t = 0; t < r.snapshots.size(); ++t) s += xdmf_grid(h5, views, r, t);
  return s + "  </Grid>\n </Domain>\n</Xdmf>\n";
}

// ---------------------------------------------------------------------------------------------
// Reading

[[noreturn]] void bad(const H5Reader& r, const std::string& object, const std::string& what) {
  throw InputError(r.path() + ": " + object + ": " + what);
}

void require_finite(const H5Reader& r, const std::string& object, const std::vector<double>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      bad(r, object,
          "value " + std::to_string(v[i]) + " at index " + std::to_string(i) +
              " is not finite (allowed: finite numbers)");
}

void require_shape(const H5Reader& r, const std::string& object,
                   const std::vector<std::uint64_t>& got, const std::vector<std::uint64_t>& want) {
  if (got != want) bad(r, object, "shape " + shape_text(got) + ", expected " + shape_text(want));
}

// A finite double dataset of exactly `shape`.
std::vector<double> doubles(const H5Reader& r, const std::string& object,
                            const std::vector<std::uint64_t>& shape) {
  std::vector<std::uint64_t> got;
  auto v = r.doubles(object, &got);
  require_shape(r, object, got, shape);
  require_finite(r, object, v);
  return v;
}

std::vector<std::int64_t> int64s(const H5Reader& r, const std::string& object,
                                 const std::vector<std::uint64_t>& shape) {
  std::vector<std::uint64_t> got;
  auto v = r.int64s(object, &got);
  require_shape(r, object, got, shape);
  return v;
}

// The length of the 1-D dataset `object`.
std::uint64_t length(const H5Reader& r, const std::string& object) {
  const auto got = r.shape(object);
  if (got.size() != 1) bad(r, object, "rank " + std::to_string(got.size()) + ", expected 1-D");
  return got[0];
}

void read_attributes(const H5Reader& r, core::RunRecord& rec) {
  rec.run_json = r.attr_string("/", "run_json");
  rec.scene = r.attr_string("/", "scene");
  if (!known_scene(rec.scene))
    bad(r, "/ attribute scene", "'" + rec.scene + "' is not one of leidenfrost, box, ball");
  rec.seed = r.attr_uint64("/", "seed");
  rec.code_version = r.attr_string("/", "code_version");
  for (const auto& a : kRootDoubles) {
    const double v = r.attr_double("/", a.name);
    if (!std::isfinite(v)) bad(r, std::string("/ attribute ") + a.name, "value is not finite");
    rec.*(a.member) = v;
  }
  rec.N = r.attr_int("/", "N");
  if (rec.N < 0) bad(r, "/ attribute N", std::to_string(rec.N) + " is negative");
  for (const auto& a : kOriginStrings)
    if (r.has_attr("/", a.name)) rec.origin.*(a.member) = r.attr_string("/", a.name);
  for (const auto& a : kOriginDoubles)
    if (r.has_attr("/", a.name)) {
      const double v = r.attr_double("/", a.name);
      if (!(v > 0) || !std::isfinite(v))
        bad(r, std::string("/ attribute ") + a.name, "value must be a positive finite number");
      rec.origin.*(a.member) = v;
    }
  for (const auto& name : r.attr_names("/"))
    if (name.rfind(kEventPrefix, 0) == 0) {
      const auto count = r.attr_int("/", name);
      if (count < 0) bad(r, "/ attribute " + name, std::to_string(count) + " is negative");
      rec.events[name.substr(kEventPrefix.size())] = count;
    }
}

void read_h5md(const H5Reader& r) {
  const auto version = r.attr_ints("/h5md", "version");
  if (version != std::vector<std::int64_t>{1, 1})
    bad(r, "/h5md attribute version", "expected [1, 1]");
  r.attr_string("/h5md/author", "name");
  r.attr_string("/h5md/creator", "name");
  r.attr_string("/h5md/creator", "version");
}

// The box: dimension, boundary and the cuboid's edges [T][3], one row per snapshot.
void read_box(const H5Reader& r, const core::RunRecord& rec, std::uint64_t T) {
  const std::string box = std::string(kParticles) + "/box";
  if (r.attr_int(box, "dimension") != 3) bad(r, box + " attribute dimension", "expected 3");
  if (r.attr_strings(box, "boundary") != box_boundary(rec.scene))
    bad(r, box + " attribute boundary", "does not match the scene " + rec.scene);
  const auto edges = doubles(r, box + "/edges/value", {T, 3});
  const auto e = box_edges(rec);
  for (std::uint64_t t = 0; t < T; ++t)
    for (std::size_t k = 0; k < 3; ++k)
      if (edges[t * 3 + k] != e[k])
        bad(r, box + "/edges/value",
            "frame " + std::to_string(t) + " differs from the box of the root attributes");
}

// The periodic images [T][N][3] (optional: files of other writers may have none) into the
// snapshots, each within the 32-bit range the record keeps.
void read_images(const H5Reader& r, core::RunRecord& rec, std::uint64_t T, bool snapshots) {
  const std::string value = std::string(kParticles) + "/image/value";
  if (!r.exists(std::string(kParticles) + "/image")) return;
  const auto N = static_cast<std::uint64_t>(rec.N);
  if (!snapshots) {
    require_shape(r, value, r.shape(value), {T, N, 3});
    return;
  }
  const auto v = int64s(r, value, {T, N, 3});
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] < std::numeric_limits<std::int32_t>::min() ||
        v[i] > std::numeric_limits<std::int32_t>::max())
      bad(r, value,
          "value " + std::to_string(v[i]) + " at index " + std::to_string(i) +
              " is out of range (allowed: 32-bit integers)");
  for (std::uint64_t t = 0; t < T; ++t)
    rec.snapshots[t].image.assign(v.begin() + static_cast<std::ptrdiff_t>(t * N * 3),
                                  v.begin() + static_cast<std::ptrdiff_t>((t + 1) * N * 3));
}

// Reads the step [n] and time [n] of a time-dependent element: with `compare` they must equal
// `step` and `time`, otherwise they are stored there.
void read_step_time(const H5Reader& r, const std::string& element, std::uint64_t n,
                    std::vector<std::int64_t>& step, std::vector<double>& time, bool compare) {
  auto s = int64s(r, element + "/step", {n});
  auto t = doubles(r, element + "/time", {n});
  if (compare) {
    if (s != step) bad(r, element + "/step", "differs from the other elements' step");
    if (t != time) bad(r, element + "/time", "differs from the other elements' time");
  } else {
    step = std::move(s);
    time = std::move(t);
  }
}

// The snapshots: position's step and time, the same in box/edges, velocity and image (hard
// links in our files; equal copies are read as well).
void read_trajectory(const H5Reader& r, core::RunRecord& rec, bool snapshots) {
  const std::string p = kParticles;
  const std::uint64_t T = length(r, p + "/position/step");
  const auto N = static_cast<std::uint64_t>(rec.N);
  std::vector<std::int64_t> step;
  std::vector<double> time;
  read_step_time(r, p + "/position", T, step, time, false);
  std::vector<std::string> linked{p + "/box/edges", p + "/velocity"};
  if (r.exists(p + "/image")) linked.push_back(p + "/image");
  for (const auto& element : linked) read_step_time(r, element, T, step, time, true);
  read_box(r, rec, T);
  for (const char* name : {"position", "velocity"}) {
    const std::string element = p + "/" + name;
    if (!snapshots) {
      require_shape(r, element + "/value", r.shape(element + "/value"), {T, N, 3});
      continue;
    }
    const auto v = doubles(r, element + "/value", {T, N, 3});
    rec.snapshots.resize(T);
    for (std::uint64_t t = 0; t < T; ++t) {
      auto& s = rec.snapshots[t];
      s.step = step[t];
      s.time = time[t];
      auto& dest = std::string(name) == "position" ? s.position : s.velocity;
      dest.assign(v.begin() + static_cast<std::ptrdiff_t>(t * N * 3),
                  v.begin() + static_cast<std::ptrdiff_t>((t + 1) * N * 3));
    }
  }
  read_images(r, rec, T, snapshots);
}

void read_observables(const H5Reader& r, core::TimeSeries& s) {
  const std::string first = std::string("/observables/") + kObservables[0].name;
  const std::uint64_t S = length(r, first + "/time");
  for (std::size_t i = 0; i < kObservables.size(); ++i) {
    const std::string element = std::string("/observables/") + kObservables[i].name;
    read_step_time(r, element, S, s.step, s.time, i > 0);
    s.*(kObservables[i].member) = doubles(r, element + "/value", {S});
  }
}

void read_profiles(const H5Reader& r, core::RunRecord& rec) {
  if (!r.exists(kProfiles)) {
    if (rec.scene == "leidenfrost") bad(r, kProfiles, "group missing (required for leidenfrost)");
    return;
  }
  auto& p = rec.profiles;
  p.z_lo = r.attr_double(kProfiles, "z_lo");
  p.dz = r.attr_double(kProfiles, "dz");
  if (!std::isfinite(p.z_lo) || !(p.dz > 0) || !std::isfinite(p.dz))
    bad(r, std::string(kProfiles) + " attributes z_lo, dz",
        "z_lo = " + core::number_text(p.z_lo, 12) + ", dz = " + core::number_text(p.dz, 12) +
            ": need z_lo finite and dz > 0");
  const std::int64_t K = r.attr_int(kProfiles, "n_slabs");
  if (K < 0 || K > 100000000)
    bad(r, std::string(kProfiles) + " attribute n_slabs", std::to_string(K) + " out of range");
  p.n_slabs = static_cast<int>(K);
  p.samples_above_top = r.attr_int(kProfiles, "samples_above_top");
  const std::string base = std::string(kProfiles) + "/";
  const std::uint64_t B = length(r, base + "block_t0");
  p.block_t0 = doubles(r, base + "block_t0", {B});
  p.block_duration = doubles(r, base + "block_duration", {B});
  p.block_samples = int64s(r, base + "block_samples", {B});
  for (const auto& f : kProfileFields) {
    std::vector<std::uint64_t> shape{B, static_cast<std::uint64_t>(K)};
    if (f.components > 1) shape.push_back(f.components);
    p.*(f.member) = doubles(r, base + f.name, shape);
  }
}

enum class Parts { attributes, series, all };

core::RunRecord read(const std::string& path, Parts parts) try {
  const H5Reader r(path);
  core::RunRecord rec;
  read_h5md(r);
  read_attributes(r, rec);
  if (parts == Parts::attributes) return rec;
  read_trajectory(r, rec, parts == Parts::all);
  read_observables(r, rec.series);
  read_profiles(r, rec);
  return rec;
} catch (const InputError& e) {
  rethrow_for_kind(e, path, FileKind::run_h5);  // another stage's file says what it is
}

}  // namespace

void write_run_h5(const std::string& path, const core::RunRecord& record) {
  if (!known_scene(record.scene))
    throw RunError("write_run_h5 " + path + ": unknown scene '" + record.scene + "'");
  if (record.N < 0) throw RunError("write_run_h5 " + path + ": negative N");
  H5Writer w(path);
  w.attr_ints("/h5md", "version", {1, 1});
  w.attr("/h5md/author", "name", "granular-leidenfrost");
  w.attr("/h5md/creator", "name", "granular-leidenfrost simulate");
  w.attr("/h5md/creator", "version", record.code_version);
  w.attr_ints("/h5md/modules/units", "version", {1, 0});
  w.attr("/h5md/modules/units", "system", kUnitSystem);
  write_trajectory(w, record);
  write_particle_table(w, record);
  write_observables(w, record.series);
  if (has_profiles(record)) write_profiles(w, record.profiles);

  w.attr("/", "run_json", record.run_json);
  w.attr("/", "scene", record.scene);
  w.attr("/", "seed", record.seed);
  w.attr("/", "code_version", record.code_version);
  w.attr("/", "N", record.N);
  for (const auto& a : kRootDoubles) w.attr("/", a.name, record.*(a.member));
  for (const auto& [kind, count] : record.events) w.attr("/", kEventPrefix + kind, count);
  for (const auto& a : kOriginStrings)
    if (!(record.origin.*(a.member)).empty()) w.attr("/", a.name, record.origin.*(a.member));
  for (const auto& a : kOriginDoubles)
    if (record.origin.*(a.member) > 0) w.attr("/", a.name, record.origin.*(a.member));
  w.commit();
}

std::string write_run_xdmf(const std::string& h5_path, const core::RunRecord& record) {
  if (record.snapshots.empty()) return "";
  const std::string xdmf = std::filesystem::path(h5_path).replace_extension(".xdmf").string();
  const std::string h5 = std::filesystem::path(h5_path).filename().string();
  const std::string views = std::filesystem::path(xdmf).filename().string() + ".h5";
  write_views(xdmf + ".h5", h5, record);
  write_text_atomic(xdmf, xdmf_text(h5, views, record));
  return xdmf;
}

core::RunRecord read_run_h5(const std::string& path) {
  return read(path, Parts::all);
}

core::RunRecord read_run_h5_series(const std::string& path) {
  return read(path, Parts::series);
}

core::RunRecord read_run_h5_attributes(const std::string& path) {
  return read(path, Parts::attributes);
}

RunFile run_file_of(const core::RunRecord& record, const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(record.run_json);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": attribute run_json: not valid JSON (" + e.what() + ")");
  }
  return parse_run_json(j, file + " (attribute run_json)");
}

}  // namespace io
