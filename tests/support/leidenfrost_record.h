// The header of a synthetic leidenfrost core::RunRecord, as simulate fills it: S_d of diameter d
// on an l x l base, N particles of mass d^3, g = 1, and the measurement window [t_eq, t_eq +
// t_meas] ending the run. The caller adds what the test needs (series, profiles, snapshots).
#pragma once
#include <cstdint>

#include "core/run_record.h"

namespace test_support {

inline core::RunRecord leidenfrost_record(double d, double l, std::int64_t N, double t_eq,
                                          double t_meas) {
  core::RunRecord r;
  r.scene = "leidenfrost";
  r.d = d;
  r.l = l;
  r.N = N;
  r.mass = d * d * d;
  r.g = 1;
  r.t_eq = t_eq;
  r.t_meas = t_meas;
  r.t_end = t_eq + t_meas;
  return r;
}

}  // namespace test_support
