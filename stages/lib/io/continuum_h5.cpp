#include "io/continuum_h5.h"

#include <cmath>
#include <utility>

#include "core/number_text.h"
#include "io/code_version.h"
#include "io/errors.h"
#include "io/file_kind.h"
#include "io/h5_file.h"

namespace io {

namespace {

// The floor modes a file may hold, in the order they are written and read.
constexpr const char* kModes[] = {"wall_input", "floor_T"};

// The root attributes of text, and those of numbers that must be > 0.
constexpr std::pair<const char*, std::string core::ContinuumRecord::*> kRootTexts[] = {
    {"fields", &core::ContinuumRecord::fields},
    {"closures", &core::ContinuumRecord::closures},
    {"method", &core::ContinuumRecord::method},
    {"wall_model", &core::ContinuumRecord::wall_model},
    {"wall_density", &core::ContinuumRecord::wall_density},
    {"comparison", &core::ContinuumRecord::comparison}};
constexpr std::pair<const char*, double core::ContinuumRecord::*> kRootDoubles[] = {
    {"d", &core::ContinuumRecord::d},
    {"l", &core::ContinuumRecord::l},
    {"filling", &core::ContinuumRecord::filling}};

void write_mode(H5Writer& w, const core::ContinuumMode& m) {
  const std::string& g = m.name;
  w.write(g + "/z", m.z);
  w.write(g + "/phi", m.phi);
  w.write(g + "/T", m.T);
  w.write(g + "/q", m.q);
  w.attr(g, "converged", static_cast<std::int64_t>(m.converged));
  w.attr(g, "message", m.message);
  w.attr(g, "mu_scale", m.mu_scale);
  w.attr(g, "fallback_reason", m.fallback_reason);
  w.attr(g, "T_floor", m.T_floor);
  w.attr(g, "T_floor_source", m.T_floor_source);
  for (const auto& [name, member] : core::kContinuumNumbers) w.attr(g, name, m.numbers.*member);
  w.attr(g, "end_reason", m.end_reason);
  w.attr(g, "n_compared", m.n_compared);
  w.attr(g, "outer_iterations", m.outer_iterations);
  w.attr(g, "inner_iterations", m.inner_iterations);
  w.attr(g, "integrations", m.integrations);
}

// A profile of the mode's z grid, each value finite and in [lo, hi].
std::vector<double> profile(const H5Reader& h, const std::string& dataset, std::size_t n, double lo,
                            double hi) {
  auto v = finite_column(h, dataset, n);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!(v[i] >= lo && v[i] <= hi))
      throw InputError(h.path() + ": " + dataset + "[" + std::to_string(i) +
                       "] = " + core::number_text(v[i], 6) + ": must be in [" +
                       core::number_text(lo, 6) + ", " + core::number_text(hi, 6) + "]");
  return v;
}

core::ContinuumMode read_mode(const H5Reader& h, const std::string& g) {
  core::ContinuumMode m;
  m.name = g;
  m.converged = h.attr_int(g, "converged") != 0;
  m.message = h.attr_string(g, "message");
  m.mu_scale = finite_attr(h, g, "mu_scale");
  m.fallback_reason = h.attr_string(g, "fallback_reason");
  m.T_floor = finite_attr(h, g, "T_floor");
  m.T_floor_source = h.attr_string(g, "T_floor_source");
  // A solver diagnostic may be NaN where it has no meaning (no integration reached the end).
  for (const auto& [name, member] : core::kContinuumNumbers)
    m.numbers.*member = h.attr_double(g, name);
  m.end_reason = h.attr_string(g, "end_reason");
  m.n_compared = h.attr_int(g, "n_compared");
  m.outer_iterations = h.attr_int(g, "outer_iterations");
  m.inner_iterations = h.attr_int(g, "inner_iterations");
  m.integrations = h.attr_int(g, "integrations");
  constexpr double inf = INFINITY;
  m.z = finite_column(h, g + "/z", 0);
  m.phi = profile(h, g + "/phi", m.z.size(), 0, 1);
  m.T = profile(h, g + "/T", m.z.size(), 0, inf);
  m.q = finite_column(h, g + "/q", m.z.size());
  return m;
}

}  // namespace

void write_continuum_h5(const std::string& path, const core::ContinuumRecord& r) {
  H5Writer w(path);
  w.attr("/", "creator", "granular-leidenfrost continuum");
  w.attr("/", "code_version", code_version());
  w.attr("/", "N", r.N);
  for (const auto& [name, member] : kRootTexts) w.attr("/", name, r.*member);
  for (const auto& [name, member] : kRootDoubles) w.attr("/", name, r.*member);
  w.attr("/", "mask_phi", r.mask_phi);
  for (const auto& m : r.modes) write_mode(w, m);
  w.commit();
}

core::ContinuumRecord read_continuum_h5(const std::string& path) try {
  const H5Reader h(path);
  core::ContinuumRecord r;
  r.code_version = h.attr_string("/", "code_version");
  r.N = h.attr_int("/", "N");
  if (r.N < 1) throw InputError(path + ": attribute N = " + std::to_string(r.N) + ": need >= 1");
  for (const auto& [name, member] : kRootTexts) r.*member = h.attr_string("/", name);
  for (const auto& [name, member] : kRootDoubles) r.*member = positive_attr(h, "/", name);
  r.mask_phi = finite_attr(h, "/", "mask_phi");
  for (const char* g : kModes)
    if (h.exists(g)) r.modes.push_back(read_mode(h, g));
  if (r.modes.empty())
    throw InputError(path + ": neither group wall_input nor floor_T: no solution to read");
  return r;
} catch (const InputError& e) {
  rethrow_for_kind(e, path, FileKind::continuum_h5);  // another stage's file says what it is
}

}  // namespace io
