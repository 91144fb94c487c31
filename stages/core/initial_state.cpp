#include "core/initial_state.h"

#include <cmath>
#include <stdexcept>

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

}  // namespace

std::vector<Particle> initial_state(const RunParams& params) {
  switch (params.scene) {
    case Scene::leidenfrost:
      return leidenfrost_column(params);
    case Scene::box:
      return box_lattice(params);
    case Scene::ball:
      return ball_heights(params);
  }
  return {};
}

}  // namespace core
