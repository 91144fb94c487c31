#include "core/initial_state.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/floor.h"
#include "core/rng.h"

namespace core {

namespace {

void maxwellian(std::vector<Particle>& p, double T0, std::uint64_t seed, bool zero_z_mean) {
  Rng rng(seed, RngStream::velocities);
  const double s = std::sqrt(T0);
  Vec3 mean;
  for (auto& a : p) {
    a.v = {s * rng.normal(), s * rng.normal(), s * rng.normal()};
    mean += a.v;
  }
  mean = (1.0 / static_cast<double>(p.size())) * mean;
  if (!zero_z_mean) mean.z = 0;
  for (auto& a : p) a.v -= mean;
}

std::vector<Particle> leidenfrost_column(const RunParams& prm) {
  const auto& s = prm.system;
  const int per_row = std::max(1, static_cast<int>(std::floor(s.l / (1.02 * s.d))));
  const double spacing = s.l / per_row;
  const double dz = 1.1 * s.d;
  const double z_start = s.floor.A + 0.55 * s.d;
  Rng rng(prm.run.seed, RngStream::placement);
  std::vector<Particle> p(s.N);
  const double jitter = 0.45 * (spacing - s.d);
  for (long i = 0; i < s.N; ++i) {
    const long layer = i / (per_row * per_row), k = i % (per_row * per_row);
    auto& a = p[i];
    a.r.x = (static_cast<double>(k % per_row) + 0.5) * spacing + jitter * (2 * rng.uniform() - 1);
    a.r.y = (static_cast<double>(k / per_row) + 0.5) * spacing + jitter * (2 * rng.uniform() - 1);
    a.r.z = z_start + static_cast<double>(layer) * dz + 0.04 * s.d * (2 * rng.uniform() - 1);
  }
  maxwellian(p, prm.run.T0, prm.run.seed, false);
  return p;
}

std::vector<Particle> box_lattice(const RunParams& prm) {
  const auto& s = prm.system;
  std::vector<Particle> p(s.N);
  const long m = std::lround(std::cbrt(static_cast<double>(s.N) / 4));
  if (4 * m * m * m == s.N) {  // FCC: four sites per cubic cell
    const double a = s.L / static_cast<double>(m);
    const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    long i = 0;
    for (long x = 0; x < m; ++x)
      for (long y = 0; y < m; ++y)
        for (long z = 0; z < m; ++z)
          for (const auto& b : basis)
            p[i++].r = {a * (static_cast<double>(x) + b[0] + 0.25),
                        a * (static_cast<double>(y) + b[1] + 0.25),
                        a * (static_cast<double>(z) + b[2] + 0.25)};
    if (a / std::sqrt(2.0) < s.d) throw std::invalid_argument("FCC lattice too dense");
  } else {
    const long k = static_cast<long>(std::ceil(std::cbrt(static_cast<double>(s.N)) - 1e-9));
    const double a = s.L / static_cast<double>(k);
    if (a < s.d) throw std::invalid_argument("simple cubic lattice too dense");
    for (long i = 0; i < s.N; ++i)
      p[i].r = {a * (static_cast<double>(i % k) + 0.5),
                a * (static_cast<double>((i / k) % k) + 0.5),
                a * (static_cast<double>(i / (k * k)) + 0.5)};
  }
  maxwellian(p, prm.run.T0, prm.run.seed, true);
  double sum_v2 = 0;
  for (const auto& a : p) sum_v2 += norm2(a.v);
  const double scale = std::sqrt(3 * static_cast<double>(s.N) * prm.run.T0 / sum_v2);
  for (auto& a : p) a.v = scale * a.v;
  return p;
}

std::vector<Particle> ball_heights(const RunParams& prm) {
  const auto& s = prm.system;
  Rng rng(prm.run.seed, RngStream::placement);
  std::vector<Particle> p(s.N);
  for (auto& a : p)
    a.r = {s.l * rng.uniform(), s.l * rng.uniform(), s.floor.A + s.d * (1.5 + rng.uniform())};
  maxwellian(p, prm.run.T0, prm.run.seed, false);
  return p;
}

// ---- start from a coarse-grained profile ------------------------------------------------------
// Layers of an s x s square grid (spacing a >= 1.25 d), alternate layers shifted by (a/2, a/2).
// With layers at least h_min = d/2 apart, every neighbour distance is at least d: in a layer a,
// to the next layer sqrt(a^2/2 + h^2) >= sqrt(0.78 + 0.25) d, two layers up 2 h >= d. That
// packs up to phi = 0.67 at l = 5 d, above the densest steady profile (about 0.63).

struct LayerGrid {
  int s = 1;     // sites per row
  double a = 0;  // site spacing
  double h_min = 0;
};

LayerGrid layer_grid(double l, double d) {
  LayerGrid g;
  g.s = static_cast<int>(std::floor(l / (1.25 * d) + 1e-12));
  if (g.s < 2) throw std::invalid_argument("profile start needs a base side l of at least 2.5 d");
  g.a = l / g.s;
  g.h_min = std::max(0.5 * d, std::sqrt(std::max(0.0, d * d - 0.5 * g.a * g.a)));
  return g;
}

// Cumulative number of particle centres below the upper edge of each slab, scaled to N.
std::vector<double> cumulative_count(const StartProfile& p, double N) {
  std::vector<double> c(p.phi.size());
  double run = 0;
  for (std::size_t j = 0; j < p.phi.size(); ++j) c[j] = run += std::max(0.0, p.phi[j]);
  if (!(run > 0)) throw std::invalid_argument("start profile: phi is zero everywhere");
  for (auto& x : c) x *= N / run;
  return c;
}

// Height below which `count` centres lie (linear within a slab of the profile).
double height_of_count(const StartProfile& p, const std::vector<double>& c, double count) {
  const double dz = p.z[1] - p.z[0];
  const auto it = std::lower_bound(c.begin(), c.end(), count);
  if (it == c.end()) return p.z.back() + 0.5 * dz;
  const std::size_t j = static_cast<std::size_t>(it - c.begin());
  const double below = j == 0 ? 0 : c[j - 1];
  const double frac = c[j] > below ? (count - below) / (c[j] - below) : 1;
  return p.z[j] - 0.5 * dz + frac * dz;
}

// T of the slab holding z; where the profile has no particles, the phi-weighted mean.
double local_temperature(const StartProfile& p, double z) {
  const double dz = p.z[1] - p.z[0];
  const long j = std::lround((z - p.z[0]) / dz);
  if (j >= 0 && j < static_cast<long>(p.T.size()) && p.phi[j] > 1e-3 && p.T[j] > 0) return p.T[j];
  double w = 0, wt = 0;
  for (std::size_t k = 0; k < p.T.size(); ++k)
    if (p.phi[k] > 0 && p.T[k] > 0) w += p.phi[k], wt += p.phi[k] * p.T[k];
  return wt / w;
}

void check_profile(const StartProfile& p) {
  if (p.z.size() < 2 || p.phi.size() != p.z.size() || p.T.size() != p.z.size())
    throw std::invalid_argument("start profile: z, phi and T need equal lengths of at least 2");
  for (std::size_t j = 0; j < p.z.size(); ++j)
    if (!std::isfinite(p.z[j]) || !std::isfinite(p.phi[j]) || !std::isfinite(p.T[j]) ||
        p.phi[j] < 0 || p.phi[j] > kMaxSlabPhi || p.T[j] < 0)
      throw std::invalid_argument("start profile: slab " + std::to_string(j) +
                                  " has z, phi or T out of range (phi in [0, 0.9069], T >= 0)");
}

std::vector<Particle> leidenfrost_from_profile(const RunParams& prm, const StartProfile& prof) {
  check_profile(prof);
  const auto& s = prm.system;
  const LayerGrid g = layer_grid(s.l, s.d);
  const long per_layer = static_cast<long>(g.s) * g.s;
  const long layers = (s.N + per_layer - 1) / per_layer;
  const auto c = cumulative_count(prof, static_cast<double>(s.N));

  // Layer k holds centres k*m .. (k+1)*m - 1 of the cumulative count: its height is where the
  // profile has counted (k + 1/2) m, but never closer than h_min to the layer below.
  std::vector<double> zl(static_cast<std::size_t>(layers));
  double prev = s.floor.A + 0.55 * s.d - g.h_min;
  for (long k = 0; k < layers; ++k) {
    const double want =
        height_of_count(prof, c, (static_cast<double>(k) + 0.5) * static_cast<double>(per_layer));
    prev = zl[static_cast<std::size_t>(k)] = std::max(want, prev + g.h_min);
  }

  Rng rng(prm.run.seed, RngStream::placement);
  std::vector<Particle> p;
  p.reserve(static_cast<std::size_t>(s.N));
  for (long k = 0; k < layers; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    const double below = k > 0 ? zl[ks] - zl[ks - 1] : 1e300;
    const double above = k + 1 < layers ? zl[ks + 1] - zl[ks] : 1e300;
    const double gap = std::min(below, above);
    // Vertical jitter within a quarter of the spare gap keeps every layer pair >= h_min apart
    // (and two layers apart >= 2 h_min); lateral jitter only where the layers are >= 1.5 d apart.
    double jz = std::min(0.25 * s.d, 0.25 * (gap - g.h_min));
    if (k == 0) jz = std::min(jz, 0.5 * (zl[0] - s.floor.A - 0.5 * s.d));  // stay off the floor
    const double jxy = gap >= 1.5 * s.d ? 0.45 * (g.a - s.d) : 0;
    const double shift = k % 2 == 1 ? 0.5 * g.a : 0.0;
    std::vector<long> sites(static_cast<std::size_t>(per_layer));
    std::iota(sites.begin(), sites.end(), 0L);
    const long n_here = std::min(per_layer, s.N - k * per_layer);
    if (n_here < per_layer)  // the top layer: a random subset of its sites
      for (long i = 0; i < n_here; ++i)
        std::swap(sites[static_cast<std::size_t>(i)],
                  sites[static_cast<std::size_t>(
                      i + static_cast<long>(rng.uniform() * static_cast<double>(per_layer - i)))]);
    for (long i = 0; i < n_here; ++i) {
      const long site = sites[static_cast<std::size_t>(i)];
      Particle a;
      a.r.x =
          (static_cast<double>(site % g.s) + 0.25) * g.a + shift + jxy * (2 * rng.uniform() - 1);
      a.r.y =
          (static_cast<double>(site / g.s) + 0.25) * g.a + shift + jxy * (2 * rng.uniform() - 1);
      a.r.z = zl[ks] + jz * (2 * rng.uniform() - 1);
      p.push_back(a);
    }
  }
  Rng vrng(prm.run.seed, RngStream::velocities);
  Vec3 mean;
  for (auto& a : p) {
    const double sd = std::sqrt(local_temperature(prof, a.r.z));
    a.v = {sd * vrng.normal(), sd * vrng.normal(), sd * vrng.normal()};
    mean += a.v;
  }
  // The steady bed is at rest on average: no net momentum to start an oscillation with.
  mean = (1.0 / static_cast<double>(p.size())) * mean;
  for (auto& a : p) a.v -= mean;
  if (min_pair_distance(p, s.l) < s.d * (1 - 1e-12))
    throw std::logic_error("profile start placed overlapping particles");
  return p;
}

// Where spheres touch the floor of `p` at time t (0 without a floor: the box scene).
double floor_surface(const RunParams& p, double t) {
  if (p.scene == Scene::box) return 0;
  const auto& f = p.system.floor;
  Floor floor(f.A, f.omega, f.phase, p.system.d / 2, p.system.g, f.flat);
  floor.set_epoch(t);
  return floor.surface(0);
}

}  // namespace

std::vector<Particle> initial_state_from(const RunParams& params, const Snapshot& state,
                                         const RunParams& source, double t_source) {
  const auto n = static_cast<std::size_t>(params.system.N);
  if (state.position.size() != 3 * n || state.velocity.size() != 3 * n)
    throw std::invalid_argument("the state to start from holds " +
                                std::to_string(state.position.size() / 3) +
                                " particles, not N = " + std::to_string(n));
  const double dz = floor_surface(params, 0) - floor_surface(source, t_source);
  std::vector<Particle> p(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double* r = &state.position[3 * i];
    const double* v = &state.velocity[3 * i];
    p[i].r = {r[0], r[1], r[2] + dz};
    p[i].v = {v[0], v[1], v[2]};
  }
  return p;
}

double min_pair_distance(const std::vector<Particle>& p, double l) {
  double best2 = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      Vec3 dr = p[i].r - p[j].r;
      dr.x -= l * std::round(dr.x / l);
      dr.y -= l * std::round(dr.y / l);
      best2 = std::min(best2, norm2(dr));
    }
  return std::sqrt(best2);
}

std::vector<Particle> initial_state(const RunParams& params, const StartProfile* start) {
  if (start && params.scene != Scene::leidenfrost)
    throw std::invalid_argument("a start profile applies to the leidenfrost scene only");
  switch (params.scene) {
    case Scene::leidenfrost:
      return start ? leidenfrost_from_profile(params, *start) : leidenfrost_column(params);
    case Scene::box:
      return box_lattice(params);
    case Scene::ball:
      return ball_heights(params);
  }
  return {};
}

}  // namespace core
