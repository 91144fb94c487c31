// Accumulates the profile sums of core::ProfileBlocks (run_record.h) while the engine runs:
// one add_sample() every dt_prof with all particles synchronised, one add_collision() for every
// pair collision, one close_block() every dt_block. No I/O, no allocation after construction.
//
// Grid: slab k covers [z_lo + k dz, z_lo + (k+1) dz), k = 0 .. n_slabs-1, with
// n_slabs = ceil((z_top - z_lo) / dz) (a relative slack of 1e-9 absorbs round-off, so that
// z_top - z_lo = 1202 dz gives 1202 slabs and not 1203). A particle's centre is in slab
// floor((z - z_lo) / dz); a centre above the last slab counts in samples_above_top (its volume
// inside the grid is still added); a centre below z_lo (impossible above the floor when
// z_lo <= -A) is counted in slab 0.
#pragma once
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/run_record.h"

namespace core {

class ProfileSampler {
 public:
  // d: particle diameter, mass: particle mass, dz: slab height, z_lo: bottom of the grid (see
  // z_lo_for), z_top: top of the column. Throws std::invalid_argument for d, mass or dz <= 0
  // or z_top <= z_lo.
  ProfileSampler(double d, double mass, double dz, double z_lo, double z_top);

  // -dz ceil(A / dz): the highest grid edge at or below the lowest floor position -A; 0 for A = 0.
  static double z_lo_for(double A, double dz);

  // One sample: position and velocity are N x 3 row-major, all particles at the same time.
  void add_sample(const std::vector<double>& position, const std::vector<double>& velocity);

  // A pair collision at contact: centre heights z_a, z_b and the z-momentum change dp_a_z of
  // partner a (b gets -dp_a_z). The impulse given to the upper partner is added to every grid
  // edge e_j = z_lo + j dz with slab(lower) < j <= slab(upper), i.e. every edge separating the
  // two centres in the sense of centre_mass. O(1): a difference array, summed in close_block.
  void add_collision(double z_a, double z_b, double dp_a_z) {
    int ka = slab_of(z_a), kb = slab_of(z_b);
    double j_up = -dp_a_z;  // impulse of the upper partner
    if (ka > kb) {
      std::swap(ka, kb);
      j_up = dp_a_z;
    } else if (ka == kb) {
      return;
    }
    // edges ka+1 .. kb; edge n_slabs (the top of the column) is not stored
    flux_diff_[ka + 1] += j_up;
    flux_diff_[kb + 1] -= j_up;
  }

  // Appends this block's sums to out (setting out.z_lo, dz, n_slabs on the first block; throws
  // std::invalid_argument if out already holds blocks of another grid) and resets the sums.
  void close_block(double t0, double duration, ProfileBlocks& out);

  int n_slabs() const { return n_slabs_; }
  double z_lo() const { return z_lo_; }
  double dz() const { return dz_; }

 private:
  // Centre slab of height z, clamped to [0, n_slabs] (n_slabs: above the column).
  int slab_of(double z) const {
    const double s = std::floor((z - z_lo_) / dz_);
    if (!(s >= 0)) return 0;
    if (s >= n_slabs_) return n_slabs_;
    return static_cast<int>(s);
  }

  double d_, mass_, dz_, z_lo_;
  int n_slabs_;
  std::int64_t samples_ = 0, above_top_ = 0;
  std::vector<double> volume_, volume_v_, volume_v2_, centre_mass_, kinetic_flux_;
  std::vector<double> flux_diff_;  // n_slabs + 2 entries
};

}  // namespace core
