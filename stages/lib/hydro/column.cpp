// The steady Leidenfrost column by shooting; see column.h and docs/CONTINUUM.md.
#include "hydro/column.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hydro {

namespace {

constexpr double pi = std::numbers::pi;
using Vec = std::array<double, 3>;  // (ln p, ln T, q)

// ---- right-hand side -----------------------------------------------------------------------

struct Aux {
  double phi = 0, dphi = 0, dT = 0, sink = 0, well = 0;
};

struct Rhs {
  ClosureParams c;
  double rho = 0, g = 1;
  mutable double phi_guess = -1;

  // f = d(ln p, ln T, q)/dz at y; false where the closures are undefined (phi at phi_c, T or p
  // not finite) or the 2x2 system is singular.
  bool operator()(const Vec& y, Vec& f, Aux& a) const {
    const double p = std::exp(y[0]), T = std::exp(y[1]), q = y[2];
    if (!std::isfinite(p) || !std::isfinite(T) || !(T > 0) || !(p > 0)) return false;
    const double phi = phi_from_pressure(p, T, c, phi_guess);
    if (!(phi > 0) || !(phi < c.phi_c * (1 - 1e-12))) return false;
    phi_guess = phi;
    const LocalState s = evaluate(phi, T, c);
    // [p_phi phi, p_T; mu_lnphi, kappa] (d ln phi/dz, dT/dz) = (-rho g phi, -q)
    Eigen::Matrix2d M;
    M << s.p_phi * phi, s.p_T, s.mu_lnphi, s.kappa;
    const Eigen::Vector2d b(-rho * g * phi, -q);
    const double det = M.determinant();
    a.well = det / (s.p_phi * phi * s.kappa);
    if (!(a.well > 1e-12)) return false;
    const Eigen::Vector2d x = M.partialPivLu().solve(b);
    a.phi = phi;
    a.dphi = phi * x(0);
    a.dT = x(1);
    a.sink = s.sink;
    f = {-rho * g * phi / p, x(1) / T, -s.sink};
    return std::isfinite(f[0]) && std::isfinite(f[1]) && std::isfinite(f[2]);
  }
};

// ---- one shot: Dormand-Prince 5(4) from the floor upward -------------------------------------

enum class Verdict { high, low };  // q(0) too high (T collapses) / too low (q < 0)

struct Shot {
  Verdict verdict = Verdict::low;
  std::string reason;
  double z_end = 0;
  Vec y_end{};
  bool stuck = false;
};

constexpr double kA[7][6] = {
    {0, 0, 0, 0, 0, 0},
    {1.0 / 5, 0, 0, 0, 0, 0},
    {3.0 / 40, 9.0 / 40, 0, 0, 0, 0},
    {44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0, 0},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0, 0},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656, 0},
    {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}};
constexpr double kB5[7] = {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84, 0};
constexpr double kB4[7] = {5179.0 / 57600, 0,       7571.0 / 16695, 393.0 / 640, -92097.0 / 339200,
                           187.0 / 2100,   1.0 / 40};

struct Shooter {
  Rhs rhs;
  SolveOptions opt;
  double lnp0 = 0, lnT0 = 0, q_scale = 1;
  double q_tol = 1e-13;  // relative width at which the q(0) bisection stops
  int count = 0;

  Shot shoot(double q0, ColumnNodes* nodes) {
    ++count;
    Shot out;
    Vec y = {lnp0, lnT0, q0};
    rhs.phi_guess = -1;
    Vec k[7];
    Aux aux;
    if (!rhs(y, k[0], aux)) {
      out.stuck = true;
      out.reason = "closures undefined at the floor";
      out.verdict = Verdict::high;
      return out;
    }
    auto record = [&](double z, const Vec& yy, const Aux& a, const Vec& f) {
      if (!nodes) return;
      nodes->z.push_back(z);
      nodes->phi.push_back(a.phi);
      nodes->T.push_back(std::exp(yy[1]));
      nodes->q.push_back(yy[2]);
      nodes->p.push_back(std::exp(yy[0]));
      nodes->dphi.push_back(a.dphi);
      nodes->dT.push_back(a.dT);
      nodes->dq.push_back(f[2]);
    };
    record(0, y, aux, k[0]);
    const double lnp_stop = lnp0 + std::log(opt.p_stop);
    const double lnp_tail = lnp0 + std::log(1e-6);  // above it, steps may grow freely
    double z = 0, h = 1e-3;
    const double sc_abs[3] = {opt.rtol, opt.rtol, opt.rtol * q_scale};
    while (true) {
      if (z >= opt.z_max) {
        out.reason = "z_max";
        out.verdict = y[2] > 0 ? Verdict::high : Verdict::low;
        break;
      }
      h = std::min({h, y[0] > lnp_tail ? 0.1 : 1e3, opt.z_max - z});
      Vec yn{};
      bool ok = true;
      Aux a_new, scratch;
      for (int s = 1; s < 7 && ok; ++s) {
        Vec ys = y;
        for (int j = 0; j < s; ++j)
          for (int i = 0; i < 3; ++i) ys[i] += h * kA[s][j] * k[j][i];
        ok = rhs(ys, k[s], s == 6 ? a_new : scratch);
        if (s == 6) yn = ys;
      }
      double e_norm = 0;
      if (ok) {
        for (int i = 0; i < 3; ++i) {
          double ei = 0;
          for (int j = 0; j < 7; ++j) ei += h * (kB5[j] - kB4[j]) * k[j][i];
          const double sc = sc_abs[i] + opt.rtol * std::max(std::abs(y[i]), std::abs(yn[i]));
          e_norm = std::max(e_norm, std::abs(ei) / sc);
        }
      }
      if (!ok || !(e_norm <= 1)) {
        h *= ok ? std::max(0.1, 0.9 * std::pow(e_norm, -0.2)) : 0.25;
        if (h < 1e-12) {  // cannot proceed: T is collapsing, or the closures break down
          out.stuck = true;
          out.reason = "T->0";
          out.verdict = k[0][1] < 0 ? Verdict::high : Verdict::low;
          break;
        }
        continue;
      }
      z += h;
      y = yn;
      k[0] = k[6];  // first same as last
      aux = a_new;
      record(z, y, aux, k[0]);
      h *= std::min(5.0, 0.9 * std::pow(std::max(e_norm, 1e-10), -0.2));
      if (y[2] < 0) {
        out.reason = "q<0";
        out.verdict = Verdict::low;
        break;
      }
      if (y[1] < lnT0 - 25) {
        out.reason = "T->0";
        out.verdict = Verdict::high;
        break;
      }
      if (y[0] < lnp_stop) {
        out.reason = "pressure";
        out.verdict = y[2] > 0 ? Verdict::high : Verdict::low;
        break;
      }
    }
    out.z_end = z;
    out.y_end = y;
    return out;
  }
};

struct InnerResult {
  bool ok = false;
  std::string message;
  double q_lo = 0, q_hi = 0;
  int iterations = 0;
};

// Brackets and bisects q(0) at fixed floor state (p0, T0).
InnerResult find_q0(Shooter& sh, double hint, double hint_factor) {
  InnerResult r;
  const double q_abs = 1e-15 * sh.q_scale;
  // Bracket: from the hint (the previous solution, when the outer iteration moves T0 a little)
  // or from a small guess, step geometrically (the factor squares at each step) until the
  // verdict flips; below 1e3 q_abs the lower end is 0 (q(0) = 0 is always too low: q < 0 at once,
  // or q = 0 with no dissipation).
  double lo = 0, hi = -1;
  double q = hint > 0 ? hint : 1e-3 * sh.q_scale, f = hint > 0 ? hint_factor : 4;
  ++r.iterations;
  if (sh.shoot(q, nullptr).verdict == Verdict::high) {
    hi = q;
    while (true) {
      q /= f;
      f = std::min(f * f, 1e3);
      if (q < 1e3 * q_abs) break;  // lo stays 0
      ++r.iterations;
      if (sh.shoot(q, nullptr).verdict == Verdict::low) {
        lo = q;
        break;
      }
      hi = q;
    }
  } else {
    lo = q;
    for (int i = 0; i < 80 && hi < 0; ++i) {
      q *= f;
      f = std::min(f * f, 1e3);
      ++r.iterations;
      if (sh.shoot(q, nullptr).verdict == Verdict::high)
        hi = q;
      else
        lo = q;
    }
    if (hi < 0) {
      r.message = "no q(0) large enough to make T collapse was found";
      return r;
    }
  }
  for (int i = 0; i < 200 && hi - lo > sh.q_tol * hi && hi > q_abs; ++i) {
    ++r.iterations;
    const double m = 0.5 * (lo + hi);
    if (m <= lo || m >= hi) break;
    if (sh.shoot(m, nullptr).verdict == Verdict::high)
      hi = m;
    else
      lo = m;
  }
  r.ok = true;
  r.q_lo = lo;
  r.q_hi = hi;
  return r;
}

}  // namespace

const char* floor_model_name(FloorModel m) {
  return m == FloorModel::wall_input ? "wall_input" : "floor_T";
}
const char* wall_density_name(WallDensity w) {
  return w == WallDensity::contact ? "contact" : "bulk";
}

namespace {

ColumnSystem make_column(double d, double N, double l, double r, double r_wall, double g, double A,
                         double omega) {
  ColumnSystem c;
  c.d = d;
  c.r = r;
  c.r_wall = r_wall;
  c.g = g;
  c.filling = N * pi * d * d * d / (6 * l * l);
  c.A = A;
  c.omega = omega;
  return c;
}

}  // namespace

ColumnSystem column_system(const core::SystemParams& s) {
  return make_column(s.d, static_cast<double>(s.N), s.l, s.r, s.r_wall, s.g, s.floor.A,
                     s.floor.omega);
}

ColumnSystem column_system(const core::ScaledSystem& s) {
  return make_column(s.d, static_cast<double>(s.N), s.l, s.r, s.r_wall, s.g, s.A, s.omega);
}

ColumnSystem column_system(const core::FieldsRecord& f) {
  return make_column(f.d, static_cast<double>(f.N), f.l, f.r, f.r_wall, f.g, f.A, f.omega);
}

double wall_flux(double phi0, double T0, const ColumnSystem& sys, const SolveOptions& opt) {
  ClosureParams c;
  c.e = sys.r;
  c.d = sys.d;
  c.phi_f = opt.phi_f;
  c.phi_c = opt.phi_c;
  const double rho_w = opt.wall_density == WallDensity::contact ? pressure(phi0, T0, c) / T0
                                                                : material_density(c) * phi0;
  const double ub = sys.A * sys.omega, rw = sys.r_wall;
  return rho_w * ((1 + rw) * 0.5 * ub * ub * std::sqrt(2 * T0 / pi) -
                  (1 - rw * rw) * T0 * std::sqrt(T0 / (2 * pi)));
}

namespace {

void check_inputs(const ColumnSystem& s, const SolveOptions& o) {
  auto bad = [](const std::string& m) { throw std::invalid_argument("solve_column: " + m); };
  if (!(s.d > 0)) bad("d must be > 0");
  if (!(s.g > 0)) bad("g must be > 0");
  if (!(s.filling > 0)) bad("filling must be > 0");
  if (!(s.r > 0 && s.r <= 1)) bad("r must be in (0, 1]");
  if (!(s.r_wall > 0 && s.r_wall <= 1)) bad("r_wall must be in (0, 1]");
  if (!(o.phi_f > 0 && o.phi_f < o.phi_c && o.phi_c < 1)) bad("need 0 < phi_f < phi_c < 1");
  if (o.floor == FloorModel::floor_temperature && !(o.T_floor > 0 && std::isfinite(o.T_floor)))
    bad("T_floor must be > 0");
  if (o.floor == FloorModel::wall_input && !(s.A > 0 && s.omega > 0))
    bad("wall_input needs A > 0 and omega > 0");
  if (!(o.rtol > 0 && o.p_stop > 0 && o.p_stop < 1 && o.z_max > 0)) bad("bad tolerances");
}

// Cubic Hermite on [0, h] at t in [0, 1].
double hermite(double f0, double f1, double d0, double d1, double h, double t) {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * f0 + (t3 - 2 * t2 + t) * h * d0 + (-2 * t3 + 3 * t2) * f1 +
         (t3 - t2) * h * d1;
}

// Everything after the final shot: diagnostics and the convergence verdict.
void finish(ColumnSolution& s, const Shot& shot, const ColumnSystem& sys) {
  const auto& n = s.nodes;
  s.z_end = shot.z_end;
  s.end_reason = shot.reason;
  s.p_end_rel = n.p.back() / s.p0;
  s.q_end_rel = s.q0 > 0 ? n.q.back() / s.q0 : n.q.back();
  // mass: exact integral of the Hermite cubic per interval, plus the isothermal tail
  double mass = 0, sink = 0;
  s.min_well_posed = 1e300;
  for (std::size_t i = 0; i + 1 < n.z.size(); ++i) {
    const double h = n.z[i + 1] - n.z[i];
    mass += h / 2 * (n.phi[i] + n.phi[i + 1]) + h * h / 12 * (n.dphi[i] - n.dphi[i + 1]);
    // Simpson on I(phi, T) with the midpoint from the Hermite interpolants: an independent
    // check of dq/dz = -I
    const double pm = hermite(n.phi[i], n.phi[i + 1], n.dphi[i], n.dphi[i + 1], h, 0.5);
    const double Tm = hermite(n.T[i], n.T[i + 1], n.dT[i], n.dT[i + 1], h, 0.5);
    const double I0 = -n.dq[i], I1 = -n.dq[i + 1];
    const double Im = evaluate(pm, Tm, s.closure).sink;
    sink += h / 6 * (I0 + 4 * Im + I1);
  }
  for (std::size_t i = 0; i < n.z.size(); ++i) {
    const LocalState st = evaluate(n.phi[i], n.T[i], s.closure);
    const double det = st.p_phi * n.phi[i] * st.kappa - st.p_T * st.mu_lnphi;
    s.min_well_posed = std::min(s.min_well_posed, det / (st.p_phi * n.phi[i] * st.kappa));
  }
  mass += n.p.back() / (material_density(s.closure) * sys.g);  // hydrostatics: the mass above
  s.mass_quadrature = mass;
  s.mass_error = (mass - sys.filling) / sys.filling;
  s.energy_residual = s.q0 > 0 ? (sink - s.q0) / s.q0 : sink;
}

}  // namespace

namespace {

// Brent's method (inverse quadratic interpolation with bisection fallback) for a root of f in
// the bracket [a, b] (fa = f(a), fb = f(b) of opposite signs), to within tol; b holds the root
// on success. Returns false after 100 steps or as soon as stop() says so after a step.
template <class F, class Stop>
bool brent_root(F&& f, double a, double fa, double& b, double fb, double tol, Stop&& stop) {
  double cc = a, fc = fa, dd = b - a, ee = dd;
  for (int it = 0; it < 100; ++it) {
    if ((fb > 0 && fc > 0) || (fb < 0 && fc < 0)) cc = a, fc = fa, dd = ee = b - a;
    if (std::abs(fc) < std::abs(fb)) a = b, b = cc, cc = a, fa = fb, fb = fc, fc = fa;
    const double m = 0.5 * (cc - b);
    if (std::abs(m) <= tol || fb == 0) return true;
    if (std::abs(ee) >= tol && std::abs(fa) > std::abs(fb)) {
      double p, q, s = fb / fa;
      if (a == cc) {
        p = 2 * m * s, q = 1 - s;
      } else {
        const double qa = fa / fc, r = fb / fc;
        p = s * (2 * m * qa * (qa - r) - (b - a) * (r - 1));
        q = (qa - 1) * (r - 1) * (s - 1);
      }
      if (p > 0) q = -q;
      p = std::abs(p);
      if (2 * p < std::min(3 * m * q - std::abs(tol * q), std::abs(ee * q))) {
        ee = dd, dd = p / q;
      } else {
        dd = m, ee = m;
      }
    } else {
      dd = m, ee = m;
    }
    a = b, fa = fb;
    b += std::abs(dd) > tol ? dd : (m > 0 ? tol : -tol);
    fb = f(b);
    if (stop()) return false;
  }
  return false;
}

// What keeps a solution from counting as converged ("" when nothing does).
std::string convergence_problems(const ColumnSolution& sol, const Shot& shot,
                                 const SolveOptions& opt) {
  std::string why;
  const double q_ref = sol.p0 * std::sqrt(sol.T0);
  if (sol.p_end_rel > 1e-5) why += "the profile ends (" + shot.reason + ") before the mass does; ";
  if (std::abs(sol.nodes.q.back()) > 1e-6 * sol.q0 + 1e-12 * q_ref)
    why += "q at the top is not ~0; ";
  if (!(std::abs(sol.mass_error) < 1e-5)) why += "mass constraint missed; ";
  if (!(sol.min_well_posed > 0)) why += "heat-flux system singular; ";
  if (opt.floor == FloorModel::wall_input && !(std::abs(sol.wall_residual) < 1e-6))
    why += "wall flux balance missed; ";
  return why;
}

// The solution at the floor temperature T0 from the final q(0) bracket of `in`.
Shot final_profile(ColumnSolution& sol, Shooter& sh, const InnerResult& in, double T0,
                   const ColumnSystem& sys, const SolveOptions& opt) {
  sol.T0 = T0;
  sol.phi0 = phi_from_pressure(sol.p0, T0, sol.closure);
  sh.lnT0 = std::log(T0);
  sh.q_scale = sol.p0 * std::sqrt(T0);
  // The two ends of the final bracket follow the same profile until round-off makes them part;
  // keep the one that gets further up (to the lower pressure).
  ColumnNodes n_lo, n_hi;
  const Shot s_lo = sh.shoot(in.q_lo, &n_lo), s_hi = sh.shoot(in.q_hi, &n_hi);
  const bool take_hi = n_hi.p.back() < n_lo.p.back();
  const Shot shot = take_hi ? s_hi : s_lo;
  sol.nodes = take_hi ? std::move(n_hi) : std::move(n_lo);
  sol.q0 = take_hi ? in.q_hi : in.q_lo;
  sol.integrations = sh.count;
  finish(sol, shot, sys);
  sol.J_wall = sys.A > 0 && sys.omega > 0 ? wall_flux(sol.phi0, sol.T0, sys, opt) : 0;
  sol.wall_residual = sol.J_wall != 0 ? (sol.q0 - sol.J_wall) / sol.J_wall : 0;
  return shot;
}

ColumnSolution solve_once(const ColumnSystem& sys, const SolveOptions& opt) {
  ColumnSolution sol;
  sol.mu_scale = opt.mu_scale;
  sol.floor = opt.floor;
  sol.g = sys.g;
  ClosureParams& c = sol.closure;
  c.e = sys.r;
  c.d = sys.d;
  c.phi_f = opt.phi_f;
  c.phi_c = opt.phi_c;
  c.mu_scale = opt.mu_scale;
  const double rho = material_density(c);
  sol.p0 = rho * sys.g * sys.filling;

  Shooter sh;
  sh.rhs.c = c;
  sh.rhs.rho = rho;
  sh.rhs.g = sys.g;
  sh.opt = opt;
  sh.lnp0 = std::log(sol.p0);
  // While the outer iteration on T0 runs, q(0) is needed only to ~1e-10 (far below T_tol's
  // effect on the flux balance); the final profile gets the full q_tol.
  sh.q_tol = opt.floor == FloorModel::wall_input ? std::max(opt.q_tol, 1e-10) : opt.q_tol;

  // The inner problem at a floor temperature: returns q(0) and fills `in`.
  // The last q(0) starts the next bracket, its first step sized by how far T0 moved (the
  // dissipation grows roughly as T0^(3/2)).
  double q_hint = -1, lnT_hint = 0;
  auto at_T0 = [&](double T0, InnerResult& in) {
    sh.lnT0 = std::log(T0);
    sh.q_scale = sol.p0 * std::sqrt(T0);
    const double factor = 1 + std::min(1.0, 3 * std::abs(sh.lnT0 - lnT_hint)) + 1e-9;
    in = find_q0(sh, q_hint, factor);
    sol.inner_iterations += in.iterations;
    const double q0 = 0.5 * (in.q_lo + in.q_hi);
    if (in.ok && q0 > 0) q_hint = q0, lnT_hint = sh.lnT0;
    return q0;
  };

  InnerResult in;
  double T0 = opt.T_floor;
  if (opt.floor == FloorModel::floor_temperature) {
    at_T0(T0, in);
    if (!in.ok) {
      sol.message = in.message;
      sol.integrations = sh.count;
      return sol;
    }
  } else {
    // F(x) = (J_wall - q0) / (|J_wall| + q0) at T0 = exp(x): positive for a cold floor (the wall
    // feeds more than the column dissipates), negative for a hot one.
    bool inner_failed = false;
    auto F = [&](double x) {
      const double T = std::exp(x);
      const double q0 = at_T0(T, in);
      if (!in.ok) inner_failed = true;
      const double phi0 = phi_from_pressure(sol.p0, T, c);
      const double J = wall_flux(phi0, T, sys, opt);
      ++sol.outer_iterations;
      return (J - q0) / (std::abs(J) + q0);
    };
    double a = 0, fa = F(a), b = a, fb = fa;
    const double step = std::log(2.0);
    for (int i = 0; i < 60 && fa * fb > 0 && !inner_failed; ++i) {
      b = fa > 0 ? b + step : b - step;
      fb = F(b);
      if (fa * fb > 0) a = b, fa = fb;
    }
    if (inner_failed || fa * fb > 0) {
      sol.message = inner_failed ? "inner q(0) search failed: " + in.message
                                 : "no floor temperature balances the wall input";
      sol.integrations = sh.count;
      return sol;
    }
    const bool brent_ok =
        brent_root(F, a, fa, b, fb, 0.5 * opt.T_tol, [&] { return inner_failed; });
    if (!brent_ok || inner_failed) {
      sol.message = inner_failed ? "inner q(0) search failed: " + in.message
                                 : "Brent iteration on T0 did not converge";
      sol.integrations = sh.count;
      return sol;
    }
    T0 = std::exp(b);
    sh.q_tol = opt.q_tol;
    at_T0(T0, in);
  }

  const Shot shot = final_profile(sol, sh, in, T0, sys, opt);
  const std::string why = convergence_problems(sol, shot, opt);
  sol.converged = why.empty();
  sol.message = why.empty() ? "converged" : why;
  return sol;
}

}  // namespace

ColumnSolution solve_column(const ColumnSystem& sys, const SolveOptions& opt) {
  check_inputs(sys, opt);
  ColumnSolution sol = solve_once(sys, opt);
  // The Garzo-Dufty mu grows like chi' near close packing and can cancel the conductivity
  // (kappa - mu_phi p_T / p_phi -> 0): no regular solution then reaches the top. Solve again
  // without the dn/dz heat flux and say so.
  if (!sol.converged && opt.mu_fallback && opt.mu_scale != 0 && sol.min_well_posed < 1e-3) {
    SolveOptions o = opt;
    o.mu_scale = 0;
    ColumnSolution s0 = solve_once(sys, o);
    s0.fallback_reason =
        "with mu (scale " + std::to_string(opt.mu_scale) +
        ") the heat-flux system turns singular (min det ratio " +
        std::to_string(sol.min_well_posed) + " at phi up to " +
        std::to_string(*std::max_element(sol.nodes.phi.begin(), sol.nodes.phi.end())) +
        "): " + sol.message + "solved with mu = 0";
    s0.integrations += sol.integrations;
    s0.inner_iterations += sol.inner_iterations;
    s0.outer_iterations += sol.outer_iterations;
    return s0;
  }
  return sol;
}

ColumnSample sample_column(const ColumnSolution& s, const std::vector<double>& z) {
  ColumnSample out;
  const auto& n = s.nodes;
  out.phi.resize(z.size());
  out.T.resize(z.size());
  out.q.resize(z.size());
  if (n.z.empty()) return out;
  for (std::size_t k = 0; k < z.size(); ++k) {
    const double x = z[k];
    if (x < 0) continue;  // below the floor: empty
    if (x >= n.z.back()) {
      out.T[k] = n.T.back();
      out.q[k] = n.q.back();
      out.phi[k] = n.phi.back() * std::exp(-s.g * (x - n.z.back()) / n.T.back());
      continue;
    }
    const auto it = std::upper_bound(n.z.begin(), n.z.end(), x);
    const std::size_t i = static_cast<std::size_t>(it - n.z.begin()) - 1;
    const double h = n.z[i + 1] - n.z[i], t = (x - n.z[i]) / h;
    out.phi[k] = hermite(n.phi[i], n.phi[i + 1], n.dphi[i], n.dphi[i + 1], h, t);
    out.T[k] = hermite(n.T[i], n.T[i + 1], n.dT[i], n.dT[i + 1], h, t);
    out.q[k] = hermite(n.q[i], n.q[i + 1], n.dq[i], n.dq[i + 1], h, t);
  }
  return out;
}

}  // namespace hydro
