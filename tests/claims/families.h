// Small families of S_d built in memory for the claims' tests: constant profiles on a fixed grid
// with given errors, so that every distance and verdict has a closed form.
#pragma once
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "claims/model.h"

namespace claims_test {

// A constant profile 1 + offset on n slabs of height 0.05, each with error err.
inline claims::Profile line(int n, double offset, double err) {
  claims::Profile p;
  for (int k = 0; k < n; ++k) {
    p.z.push_back(0.05 * (k + 0.5));
    p.y.push_back(1.0 + offset);
    p.err.push_back(err);
  }
  return p;
}

// A family of in-memory S_d with constant profiles phi = p(d), T = 2 p(d) (errors 1e-4, 3 seeds),
// I_d/d = 20 and a_0 = 0.1 d^(1/2) (4 % errors, 3 seeds).
inline claims::Family family(const std::string& name, const std::vector<double>& ds,
                             double (*phi)(double)) {
  claims::Family f;
  f.name = name;
  for (double d : ds) {
    claims::Sd s;
    s.d = d;
    s.N = static_cast<std::int64_t>(300 / d);
    s.l = 5 * d;
    s.phi = line(200, phi(d) - 1, 1e-4);
    s.T = line(200, 2 * phi(d) - 1, 1e-4);
    s.fields_seeds = 3;
    s.I_d_over_d = {20, 0.1, 2, 1};
    s.a_0 = {0.1 * std::sqrt(d), 0.004 * std::sqrt(d), 2, 1};
    f.sds.push_back(s);
  }
  return f;
}

}  // namespace claims_test
