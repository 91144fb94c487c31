// Initial configurations from the seed (docs/PHYSICS.md section 3): non-overlapping placement and
// velocities at temperature T0, each from its own random stream.
#pragma once
#include <vector>

#include "core/engine.h"
#include "core/run_params.h"
#include "core/run_record.h"

namespace core {

// A coarse-grained steady profile to start from (the FIELDS.h5 of a larger S_d of the same
// family): slab centres z [d_1], packing fraction phi and temperature T [g d_1] per slab.
struct StartProfile {
  std::vector<double> z, phi, T;
};

// The largest packing fraction a slab can hold: a thin slab through the centres of one
// hexagonally packed layer covers pi / (2 sqrt 3) = 0.9069 of its area. Slab-resolved profiles
// of a layered dense bed exceed the bulk random close packing (0.64) and even 0.74 there (the
// quick study's S_2 reached 0.7504 at a layer), so only this bound marks a profile unphysical.
inline constexpr double kMaxSlabPhi = 0.90689968211710892;

// leidenfrost: a jittered square lattice column above the floor's highest point, velocities
// Maxwellian at T0 with zero lateral mean. box: an FCC lattice (N = 4 m^3) or a simple cubic
// one, velocities Maxwellian with zero total momentum rescaled to exactly T0. ball: particles
// spread over the base at heights between 1 and 2 diameters above the floor.
// With a StartProfile (leidenfrost only), particles are stacked instead so that the number per
// unit height follows phi(z) and velocities are Maxwellian at the local T(z): the start sits
// near the steady state, whose slow relaxation (heat diffusion through the dense bed, a time
// growing like 1/d) a lattice start would have to wait out. Throws std::invalid_argument when
// the profile is unusable.
std::vector<Particle> initial_state(const RunParams& params, const StartProfile* start = nullptr);

// The final state of another run of the same scene, N, d and box (simulate's start_from): the
// positions and velocities of `state`, its last snapshot, taken at time t_source of a run with
// parameters `source`. Heights above the floor are kept: z is shifted by the floor's surface at
// t = 0 of `params` minus the source floor's surface at t_source, so that a changed drive or
// phase puts no particle below the floor. Throws std::invalid_argument when the snapshot does not
// hold params.system.N particles.
std::vector<Particle> initial_state_from(const RunParams& params, const Snapshot& state,
                                         const RunParams& source, double t_source);

// The smallest distance between two particle centres (periodic in x, y with side l; O(N^2)).
double min_pair_distance(const std::vector<Particle>& p, double l);

}  // namespace core
