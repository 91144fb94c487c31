// Initial configurations from the seed (SPEC section 3): non-overlapping placement and
// velocities at temperature T0, each from its own random stream.
#pragma once
#include <vector>

#include "core/engine.h"
#include "core/run_params.h"

namespace core {

// leidenfrost: a jittered square lattice column above the floor's highest point, velocities
// Maxwellian at T0 with zero lateral mean. box: an FCC lattice (N = 4 m^3) or a simple cubic
// one, velocities Maxwellian with zero total momentum rescaled to exactly T0. ball: particles
// spread over the base at heights between 1 and 2 diameters above the floor.
std::vector<Particle> initial_state(const RunParams& params);

}  // namespace core
