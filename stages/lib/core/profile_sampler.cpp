#include "core/profile_sampler.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/slab_volume.h"

namespace core {

ProfileSampler::ProfileSampler(double d, double mass, double dz, double z_lo, double z_top)
    : d_(d), mass_(mass), dz_(dz), z_lo_(z_lo), n_slabs_(0) {
  if (!(d > 0) || !(mass > 0) || !(dz > 0) || !(z_top > z_lo) || !std::isfinite(z_top) ||
      !std::isfinite(z_lo))
    throw std::invalid_argument(
        "ProfileSampler: need d, mass, dz > 0 and z_top > z_lo (d = " + std::to_string(d) +
        ", mass = " + std::to_string(mass) + ", dz = " + std::to_string(dz) +
        ", z_lo = " + std::to_string(z_lo) + ", z_top = " + std::to_string(z_top) + ")");
  const double n = std::ceil((z_top - z_lo) / dz * (1 - 1e-9));
  if (n > 1e8) throw std::invalid_argument("ProfileSampler: more than 1e8 slabs");
  n_slabs_ = static_cast<int>(n);
  const auto k = static_cast<std::size_t>(n_slabs_);
  volume_.assign(k, 0);
  volume_v_.assign(3 * k, 0);
  volume_v2_.assign(k, 0);
  centre_mass_.assign(k, 0);
  kinetic_flux_.assign(k, 0);
  flux_diff_.assign(k + 2, 0);
}

double ProfileSampler::z_lo_for(double A, double dz) {
  if (A <= 0) return 0;
  return -dz * std::ceil(A / dz);
}

void ProfileSampler::add_sample(const std::vector<double>& position,
                                const std::vector<double>& velocity) {
  if (position.size() != velocity.size() || position.size() % 3 != 0)
    throw std::invalid_argument("ProfileSampler::add_sample: position and velocity must be N x 3");
  const std::size_t n = position.size() / 3;
  for (std::size_t i = 0; i < n; ++i) {
    const double z = position[3 * i + 2];
    const double vx = velocity[3 * i], vy = velocity[3 * i + 1], vz = velocity[3 * i + 2];
    const double v2 = vx * vx + vy * vy + vz * vz;
    for_each_slab_volume(z, d_, z_lo_, dz_, n_slabs_, [&](int k, double v) {
      volume_[k] += v;
      volume_v_[3 * k] += v * vx;
      volume_v_[3 * k + 1] += v * vy;
      volume_v_[3 * k + 2] += v * vz;
      volume_v2_[k] += v * v2;
    });
    const int kc = slab_of(z);
    if (kc >= n_slabs_) {
      ++above_top_;
    } else {
      centre_mass_[kc] += mass_;
      kinetic_flux_[kc] += mass_ * vz * vz;
    }
  }
  ++samples_;
}

void ProfileSampler::close_block(double t0, double duration, ProfileBlocks& out) {
  if (out.n_blocks() == 0 && out.n_slabs == 0) {
    out.z_lo = z_lo_;
    out.dz = dz_;
    out.n_slabs = n_slabs_;
  } else if (out.n_slabs != n_slabs_ || out.dz != dz_ || out.z_lo != z_lo_) {
    throw std::invalid_argument("ProfileSampler::close_block: out holds blocks of another grid");
  }
  out.block_t0.push_back(t0);
  out.block_duration.push_back(duration);
  out.block_samples.push_back(samples_);
  out.volume.insert(out.volume.end(), volume_.begin(), volume_.end());
  out.volume_v.insert(out.volume_v.end(), volume_v_.begin(), volume_v_.end());
  out.volume_v2.insert(out.volume_v2.end(), volume_v2_.begin(), volume_v2_.end());
  out.centre_mass.insert(out.centre_mass.end(), centre_mass_.begin(), centre_mass_.end());
  out.kinetic_flux.insert(out.kinetic_flux.end(), kinetic_flux_.begin(), kinetic_flux_.end());
  double running = 0;
  for (int k = 0; k < n_slabs_; ++k) {
    running += flux_diff_[k];
    out.collision_flux.push_back(running);
  }
  out.samples_above_top += above_top_;
  samples_ = 0;
  above_top_ = 0;
  std::fill(volume_.begin(), volume_.end(), 0.0);
  std::fill(volume_v_.begin(), volume_v_.end(), 0.0);
  std::fill(volume_v2_.begin(), volume_v2_.end(), 0.0);
  std::fill(centre_mass_.begin(), centre_mass_.end(), 0.0);
  std::fill(kinetic_flux_.begin(), kinetic_flux_.end(), 0.0);
  std::fill(flux_diff_.begin(), flux_diff_.end(), 0.0);
}

}  // namespace core
