// Profiles on slabs and their distances (the convergence claims): relative L2 distances on the
// reference's grid, corrected for the part the profiles' own errors add (profile_distance).
#pragma once
#include <vector>

namespace claims {

struct Profile {
  std::vector<double> z, y, err;  // slab centres (increasing), value, standard error
};

// Linear interpolation of p at z; `outside` beyond the last centre, the first value below the
// first centre (the floor region, where a coarser grid starts lower). *err (if given) the
// interpolated error.
double interpolate(const Profile& p, double z, double outside, double* err = nullptr);

struct Distance {
  double l2 = 0, l2_err = 0;  // noise-corrected relative L2 distance and its error (below)
  double l2_raw = 0;          // ||a - ref||_2 / ||ref||_2 as measured
  double max = 0;             // max |a - ref| / max |ref|
  double noise = 0;           // sqrt(sum (err_a^2 + err_ref^2)) / ||ref||_2: the noise floor
  int points = 0;
};

// Relative distance of profile a from ref on ref's grid, over the points where mask (if given)
// is true; a is interpolated (0 above its column). With Delta_k = a_k - ref_k and s_k^2 the sum
// of both squared errors, the noise adds sum s_k^2 to sum Delta_k^2 on average, so
//   l2 = sqrt(max(sum Delta^2 - sum s^2, 0)) / ||ref||_2,
// and sum Delta^2 has the variance sum (4 Delta^2 s^2 + 2 s^4) (independent Gaussian errors):
//   l2_err = sd / (2 sqrt(D2) ||ref||) with D2 the corrected sum, or sqrt(sd) / ||ref|| when D2
//   is within one sd of zero. Neighbouring slabs are correlated, so this is a rough error.
Distance profile_distance(const Profile& a, const Profile& ref,
                          const std::vector<bool>* mask = nullptr);

// Where both phi profiles (on ref's grid) are at least kPhiMinForT.
std::vector<bool> dense_mask(const Profile& phi_a, const Profile& phi_ref);

}  // namespace claims
