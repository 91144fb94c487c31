"""The statistics of the beyond-the-paper tests (docs/CLAIMS.md, "The d -> 0 limit and what sets
it"), with the definitions of the claims library so that the numbers agree with the main report:
  - t95, Welch-Satterthwaite degrees of freedom: stages/lib/analysis/statistics.cpp;
  - weighted log-log fits with the Birge ratio and the degrees of freedom of their errors
    (version 4's rule): stages/lib/analysis/powerlaw_fit.cpp, stages/lib/claims/series.cpp
    (fit_error_dof);
  - the noise-corrected relative L2 distance of two profiles on the finer one's slabs and the
    mask where both phi >= 0.01: stages/lib/claims/profile.cpp, family.cpp
    (neighbour_distances, successive_distances);
  - the verdict rules (two one-sided tests): stages/lib/claims/verdict.cpp.
Plus what item (1) adds: the differences of neighbouring S_d, their rate and the extrapolated
limit X_0 of X(d) = X_0 + C d^p.

  from beyond_stats import t95, combined_dof, weighted_fit, log_fit, profile_distance, ...
"""
import math

import numpy as np
from scipy.stats import t as t_dist

INF = math.inf
NAN = math.nan
PHI_MIN_FOR_T = 0.01  # claims::kPhiMinForT: T* is compared only where both phi >= 0.01
SUPPORTED, NOT_SUPPORTED, INCONCLUSIVE = "supported", "not supported", "inconclusive"


# ---- errors and their degrees of freedom --------------------------------------------------------

def t95(dof):
    """The two-sided 95 % point of Student's t (analysis::student_t95); NaN when dof < 1 or NaN."""
    if not dof >= 1:
        return NAN
    if dof > 1e7:  # t and the normal quantile agree to 1e-7 (as the C++)
        return 1.959963984540054
    return float(t_dist.ppf(0.975, dof))


def combined_dof(errs, dofs):
    """Welch-Satterthwaite: (sum e^2)^2 / sum (e^4 / nu) (analysis::combined_dof); an infinite nu
    adds nothing to the denominator; NaN when some nu is < 1 or NaN (an error without dof)."""
    var = den = 0.0
    for e, n in zip(errs, dofs):
        if not n >= 1:
            return NAN
        var += e * e
        if math.isfinite(n):
            den += e ** 4 / n
    return var * var / den if den > 0 else INF


class Value:
    """A value with its standard error and the degrees of freedom of that error."""

    def __init__(self, v, err=NAN, dof=NAN):
        self.v, self.err, self.dof = float(v), float(err), float(dof)

    def ok(self):
        return math.isfinite(self.v) and math.isfinite(self.err)

    def __repr__(self):
        return f"Value({self.v:g} +- {self.err:g}, nu {self.dof:g})"


def difference(a, b):
    """a - b of two independent values: errors in quadrature, Welch-Satterthwaite dof."""
    return Value(a.v - b.v, math.hypot(a.err, b.err), combined_dof([a.err, b.err], [a.dof, b.dof]))


def propagate(value, parts):
    """A value whose error has independent first-order parts [(coefficient * err, dof)]."""
    errs = [abs(c) for c, _ in parts]
    return Value(value, math.sqrt(sum(e * e for e in errs)), combined_dof(errs, [n for _, n in parts]))


# ---- weighted least squares --------------------------------------------------------------------

def birge_ratio(chi2_dof):
    return math.sqrt(chi2_dof) if chi2_dof > 1 else 1.0


def weighted_fit(X, y, s, dofs):
    """Weighted linear least squares y ~ X c with errors s (whitened as fit_power_law does).

    Returns a dict: coef, err (Birge-scaled), cov, chi2, chi2_dof (NaN without residual dof),
    err_scale, resid_dof (n - p) and coef_dof, the degrees of freedom of each coefficient's error
    by version 4's rule: n - p once the Birge ratio scales it (chi2/dof > 1), else the Welch-
    Satterthwaite combination of the points' parts |M_ji| (M = cov A^T, A the whitened design:
    point i's share of the error of coefficient j) with the points' dofs. None when the design is
    singular (fewer distinct x than parameters)."""
    X, y, s = np.asarray(X, float), np.asarray(y, float), np.asarray(s, float)
    n, p = X.shape
    A, b = X / s[:, None], y / s
    if n < p or np.linalg.matrix_rank(A) < p:
        return None
    cov = np.linalg.inv(A.T @ A)
    coef = cov @ A.T @ b
    chi2 = float(np.sum((A @ coef - b) ** 2))
    resid = n - p
    chi2_dof = chi2 / resid if resid > 0 else NAN
    scale = birge_ratio(chi2_dof)
    M = cov @ A.T
    coef_dof = [float(resid) if scale > 1 else combined_dof(np.abs(M[j]), dofs) for j in range(p)]
    return {"coef": coef, "err": scale * np.sqrt(np.diag(cov)), "cov": scale ** 2 * cov,
            "chi2": chi2, "chi2_dof": chi2_dof, "err_scale": scale, "resid_dof": resid,
            "coef_dof": coef_dof, "n": n}


class LogFit:
    """q = C d^slope, weighted in log space by the relative errors (claims::log_fit)."""

    def __init__(self, d, q, err, dof):
        d, q, err = (np.asarray(v, float) for v in (d, q, err))
        self.n = len(d)
        self.ok, self.why = False, ""
        self.slope = self.slope_err = self.dof = self.chi2_dof = self.lnC = NAN
        if self.n < 2:
            self.why = f"{self.n} point(s), a fit needs 2"
            return
        if not (np.all(q > 0) and np.all(err > 0) and np.all(d > 0)):
            self.why = "a value or error not > 0"
            return
        f = weighted_fit(np.column_stack([np.ones(self.n), np.log(d)]), np.log(q), err / q, dof)
        if f is None:
            self.why = "all d equal"
            return
        self.ok = True
        self.lnC, self.slope = (float(c) for c in f["coef"])
        self.lnC_err, self.slope_err = (float(e) for e in f["err"])
        self.dof, self.chi2_dof, self.err_scale = f["coef_dof"][1], f["chi2_dof"], f["err_scale"]

    def at(self, d):
        return math.exp(self.lnC) * d ** self.slope if self.ok else NAN

    def value(self):
        return Value(self.slope, self.slope_err, self.dof)


# ---- verdicts ------------------------------------------------------------------------------------

def interval_verdict(x, err, lo, hi, k):
    """[x - k err, x + k err] inside [lo, hi]: supported; wholly outside: not supported."""
    if not (math.isfinite(x) and math.isfinite(err) and math.isfinite(k)):
        return INCONCLUSIVE
    a, b = x - k * abs(err), x + k * abs(err)
    if a >= lo and b <= hi:
        return SUPPORTED
    return NOT_SUPPORTED if b < lo or a > hi else INCONCLUSIVE


def equivalence_verdict(x, err, k, bound):
    """|x| + k err <= bound: supported; |x| - k err > bound: not supported (two one-sided tests)."""
    if not (math.isfinite(x) and math.isfinite(err) and math.isfinite(k)):
        return INCONCLUSIVE
    if abs(x) + k * err <= bound:
        return SUPPORTED
    return NOT_SUPPORTED if abs(x) - k * err > bound else INCONCLUSIVE


def all_of(verdicts):
    """Every one supported: supported; one not supported: not supported; else inconclusive."""
    if NOT_SUPPORTED in verdicts:
        return NOT_SUPPORTED
    return SUPPORTED if verdicts and all(v == SUPPORTED for v in verdicts) else INCONCLUSIVE


# ---- profiles -----------------------------------------------------------------------------------

class Profile:
    """A profile on slabs: centres z (increasing), values y and their standard errors."""

    def __init__(self, z, y, err):
        self.z, self.y, self.err = (np.asarray(v, float) for v in (z, y, err))


def interpolate(p, z, outside):
    """claims::interpolate at the heights z: linear, `outside` beyond the last centre (+1e-9),
    the first value below the first centre. Returns (values, errors)."""
    z = np.asarray(z, float)
    Z = p.z
    if len(Z) == 0:
        return np.full(z.shape, float(outside)), np.zeros(z.shape)
    k = np.searchsorted(Z, z, side="right")  # std::upper_bound
    kk = np.clip(k, 1, len(Z) - 1) if len(Z) > 1 else np.zeros(z.shape, int)
    if len(Z) > 1:
        w = (z - Z[kk - 1]) / (Z[kk] - Z[kk - 1])
        val = (1 - w) * p.y[kk - 1] + w * p.y[kk]
        err = (1 - w) * p.err[kk - 1] + w * p.err[kk]
    else:
        val, err = np.full(z.shape, p.y[0]), np.full(z.shape, p.err[0])
    last = k >= len(Z)
    val, err = np.where(last, p.y[-1], val), np.where(last, p.err[-1], err)
    first = z <= Z[0]
    val, err = np.where(first, p.y[0], val), np.where(first, p.err[0], err)
    above = z > Z[-1] + 1e-9
    return np.where(above, float(outside), val), np.where(above, 0.0, err)


def dense_mask(phi_a, phi_ref):
    """Where both phi (on ref's slabs) are at least 0.01 (claims::dense_mask)."""
    return (phi_ref.y >= PHI_MIN_FOR_T) & (interpolate(phi_a, phi_ref.z, 0.0)[0] >= PHI_MIN_FOR_T)


def profile_distance(a, ref, mask=None):
    """The relative L2 distance of a from ref on ref's slabs with the noise removed in quadrature
    (claims::profile_distance): with Delta_k = a_k - ref_k and s_k^2 the sum of both squared
    errors, l2 = sqrt(max(sum Delta^2 - sum s^2, 0)) / ||ref||, its error from the variance
    sum (4 Delta^2 s^2 + 2 s^4) of sum Delta^2. Returns a dict (l2, l2_err, l2_raw, noise, points)."""
    va, ea = interpolate(a, ref.z, 0.0)
    sel = np.ones(len(ref.z), bool) if mask is None else np.asarray(mask, bool)
    dk, rk = va[sel] - ref.y[sel], ref.y[sel]
    sk = ea[sel] ** 2 + ref.err[sel] ** 2
    r2 = float(np.sum(rk * rk))
    if sel.sum() == 0 or not r2 > 0:
        return {"l2": NAN, "l2_err": NAN, "l2_raw": NAN, "noise": NAN, "points": int(sel.sum())}
    s2, var = float(np.sum(dk * dk)), float(np.sum(sk))
    m = math.sqrt(r2)
    d2 = max(s2 - var, 0.0)
    sd = math.sqrt(4 * float(np.sum(dk * dk * sk)) + 2 * float(np.sum(sk * sk)))
    err = sd / (2 * math.sqrt(d2) * m) if d2 > sd else math.sqrt(sd) / m
    return {"l2": math.sqrt(d2) / m, "l2_err": err, "l2_raw": math.sqrt(s2) / m,
            "noise": math.sqrt(var) / m, "points": int(sel.sum())}


def pair_distances(hi, lo):
    """The successive distances of two neighbouring S_d (hi the larger d) on lo's slabs: phi
    everywhere, T* where both phi >= 0.01 (claims::neighbour_distances). hi and lo are dicts with
    Profile entries "phi" and "T"."""
    mask = dense_mask(hi["phi"], lo["phi"])
    return {"phi": profile_distance(hi["phi"], lo["phi"]),
            "T": profile_distance(hi["T"], lo["T"], mask)}


# ---- item (1): rates and limits -----------------------------------------------------------------

def limit_factor(p, r):
    """k(p) = r^p / (1 - r^p), r = d_n / d_(n-1), and dk/dp: X_0 = X_n - Delta_n k(p)."""
    rp = r ** p
    return rp / (1 - rp), math.log(r) * rp / (1 - rp) ** 2


def extrapolate(x_prev, x_last, d_prev, d_last, p):
    """X_0 of X(d) = X_0 + C d^p from the two smallest d: X_0 = X(d_n) - Delta_n d_n^p /
    (d_(n-1)^p - d_n^p), Delta_n = X(d_(n-1)) - X(d_n); the errors of both S_d and of p to first
    order (taken as independent), Welch-Satterthwaite dof. p is a Value; NaN unless p > 0."""
    if not (p.v > 0 and x_prev.ok() and x_last.ok()):
        return Value(NAN)
    k, dk = limit_factor(p.v, d_last / d_prev)
    delta = x_prev.v - x_last.v
    return propagate(x_last.v - delta * k, [((1 + k) * x_last.err, x_last.dof),
                                            (k * x_prev.err, x_prev.dof),
                                            (delta * dk * p.err, p.dof)])


def extrapolate_profile(prev, last, d_prev, d_last, p, mask=None):
    """The limit profile pointwise on the smallest d's slabs (prev interpolated onto them);
    NaN outside mask or without a rate p > 0. Returns (X_0, err) arrays."""
    nan = np.full(len(last.z), NAN)
    if not p.v > 0:
        return nan, nan
    k, dk = limit_factor(p.v, d_last / d_prev)
    vp, ep = interpolate(prev, last.z, 0.0)
    delta = vp - last.y
    x0 = last.y - delta * k
    err = np.sqrt(((1 + k) * last.err) ** 2 + (k * ep) ** 2 + (delta * dk * p.err) ** 2)
    if mask is not None:
        x0, err = np.where(mask, x0, NAN), np.where(mask, err, NAN)
    return x0, err
