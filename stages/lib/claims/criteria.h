// The versions of the criteria of docs/CLAIMS.md and their constants, fixed before the data
// that judge them.
//
// The criteria are versioned (Criteria): version 4, the default, judges bands and ranges by two
// one-sided tests, gives a fit's error the degrees of freedom of the errors that set it, tests
// convergence by successive distances, omega_0 by a band on every S_d, I_d/d's deviation by its
// rms over d, the continuum distance as a plateau, and shows construction and bookkeeping as
// pipeline checks; version 3 tolerates t95(nu) standard errors (Student's t for the degrees of
// freedom nu of each error; a fit's error includes its Birge ratio), tests trends over every d
// of their range and needs the t95 interval of a "steady", "constant" or "consistent with" claim
// inside a stated band; version 2 is version 3 without the bands; version 1, the criteria of the
// earlier reports, tolerates 2 standard errors (fits' quoted errors alone) and compares end
// points. Every version is evaluated on the same numbers; the report shows every verdict.
#pragma once
#include <limits>

namespace claims {

// One version of the criteria of docs/CLAIMS.md.
struct Criteria {
  int version = 4;
  bool student = true;      // tolerance t95(nu); else kSigmasV1 for every error
  bool birge = true;        // fits' errors with their Birge ratio; else the quoted errors alone
  bool trends = true;       // trends by slope and steps over every d; else by the end points
  double small_d = 0.5;     // "for small d": d <= small_d (the a_0 fit)
  double converge_d = 0.5;  // profiles_converge over d <= converge_d (infinite: every d)
  bool oscillator = true;   // omega_0 and Q of the oscillator model; else of the Welch peak
  // Version 3: a "steady", "constant" or "consistent with" claim needs its t95 interval inside
  // a stated band (bounded_verdict), not only the absence of a significant deviation; the
  // oscillator claims use the means over converged fits (inconclusive where an S_d has none)
  // instead of requiring every fit to converge; the N/l^2 span is inconclusive where the
  // study's diameters cannot reach it.
  bool bounded = true;
  // Version 4 (docs/CLAIMS.md, one flag per change):
  bool equivalence = true;      // bands, ranges and signs by two one-sided tests
  bool fit_dof = true;          // a fit's error with the dof of the errors that set it
  bool successive = true;       // convergence by successive distances and their rate
  bool omega_band = true;       // omega_0 roughly constant: a band on every S_d
  bool rms_variation = true;    // I_d/d's deviation as its rms over d
  bool plateau = true;          // the continuum distance as a measured plateau
  bool pipeline_checks = true;  // N/l^2's span and the energy closure as pipeline checks
  bool halves = true;           // steadiness by the drift and the halves of I_d and T*_tot
};
inline constexpr double kSigmasV1 = 2.0;
inline constexpr Criteria kCriteriaV4{};
inline constexpr Criteria kCriteriaV3{.version = 3,
                                      .equivalence = false,
                                      .fit_dof = false,
                                      .successive = false,
                                      .omega_band = false,
                                      .rms_variation = false,
                                      .plateau = false,
                                      .pipeline_checks = false,
                                      .halves = false};
inline constexpr Criteria kCriteriaV2 = [] {
  Criteria c = kCriteriaV3;
  c.version = 2;
  c.bounded = false;
  return c;
}();
inline constexpr Criteria kCriteriaV1 = [] {
  Criteria c = kCriteriaV2;
  c.version = 1;
  c.student = c.birge = c.trends = c.oscillator = false;
  c.small_d = 1.0;
  c.converge_d = std::numeric_limits<double>::infinity();
  return c;
}();
// Every version, oldest first; the last is the current one, the report shows each claim's
// verdict under it and under each earlier one.
inline constexpr Criteria kCriteria[] = {kCriteriaV1, kCriteriaV2, kCriteriaV3, kCriteriaV4};
inline constexpr int kCurrentVersion = 4;
// The current criteria.
inline constexpr const Criteria& kCurrent = kCriteria[kCurrentVersion - 1];

// ---- the constants of the claims ---------------------------------------------------------------
// "In dissipative systems deviations are of the order of ~20%": (max - min) / mean of I_d / d
// over d within a factor two of 20 %.
inline constexpr double kIdVariationDissLo = 0.10, kIdVariationDissHi = 0.40;
// "while in quasi-elastic systems it is only ~5%": at most twice 5 %.
inline constexpr double kIdVariationQeLo = 0.0, kIdVariationQeHi = 0.10;
// "for d small enough, the behaviour of a_0(d) is consistent with a sqrt(N) law": the free fit
// a_0 = C d^beta over the diameters d <= Criteria::small_d.
inline constexpr double kBetaExpected = 0.5;
// "equivalent systems with a difference of more than four orders of magnitude in N/l^2".
inline constexpr double kDecadesNl2 = 4.0;
// "In steady states the injected energy is equal to the total dissipated energy": the largest
// energy closure |J_in - I_d| / I_d over the S_d at most 5 %.
inline constexpr double kClosureMax = 0.05;
// Every claim assumes steady states. lfo measures each run's drift, the z_cm mean of the last
// quarter of its window minus that of the first, in units of its a_0; an S_d is steady when the
// mean over seeds is within kDriftMax of zero, or within k (the tolerance) standard errors of it.
// (For a stationary series one run's drift is ~0.5 a_0 of noise with quarters of 50 time units; the
// lattice-started small-d runs of the first paper run drifted by 2 to 3 a_0, all seeds alike.)
inline constexpr double kDriftMax = 0.5;

// Version 3: the upper end of the t95 interval of |drift| / a_0 must lie below kDriftBound.
// Why 1: a drift D between the window's first and last quarters is a ramp of about 4/3 D over
// the window, whose variance (4/3 D)^2 / 12 = 0.15 D^2 adds at most 7 % to a_0 for D <= 1 a_0,
// within the range of a_0's seed-to-seed errors in the paper study (1 to 22 %); the oscillator
// model puts such a ramp into its slow term anyway, so a drift below 1 a_0 cannot pass for
// oscillation.
inline constexpr double kDriftBound = 1.0;
// Version 3: "roughly constant" omega_0: the t95 interval of its log-log slope inside
// [-kOmegaSlopeBound, kOmegaSlopeBound]. Over the paper's d = 2 to 1/16 (a factor 32) a slope of
// 0.1 changes omega_0 by a factor 32^0.1 = 1.41, about +-17 % around its mean: more would not
// be "roughly constant".
inline constexpr double kOmegaSlopeBound = 0.1;
// Version 3: "consistent with a sqrt(N) law": the t95 interval of beta inside 1/2 +-
// kBetaBound, i.e. the data tell beta = 1/2 from 1/4 and from 3/4 (a weaker and a stronger
// power of N).
inline constexpr double kBetaBound = 0.25;

// Version 4: the range of d the paper shows (Figs. 2 to 4: d = 2 to 1/16), over which omega_0
// is "roughly constant" with d.
inline constexpr double kPaperDMax = 2.0, kPaperDMin = 1.0 / 16;
// Version 4: "roughly constant" omega_0: every S_d's ln(omega_0 / omega_bar) inside
// +-kOmegaLevelBound = 0.05 ln 32, the band version 3's slope bound kOmegaSlopeBound keeps over
// the paper's factor 32 in d about the range's geometric centre (+19 %, -16 %).
inline constexpr double kLn32 = 3.4657359027997265;  // 5 ln 2
inline constexpr double kOmegaLevelBound = 0.5 * kOmegaSlopeBound * kLn32;
// Version 4: a plateau of the continuum distance: the t95 interval of its log-log slope inside
// +-kPlateauSlopeBound, the band of a "roughly constant" quantity of version 3.
inline constexpr double kPlateauSlopeBound = kOmegaSlopeBound;
// Version 4: the relative change of I_d and of T*_tot between the window's halves inside
// +-kHalvesBound. Why 2 %: the halves' change bounds the bias of the window's mean for a linear
// relaxation; the finest distinction the claims on the totals make is the quasi-elastic I_d/d
// band's edge (10 %) against the paper's ~5 %, and a bias of at most 2 % per S_d moves a
// relative spread by at most about 2 %, under half that margin.
inline constexpr double kHalvesBound = 0.02;
// Ours, version 4: ln(omega_0 / omega_t) of every S_d of the paper's range inside
// +-kTheoryBound: a theory of a roughly constant omega_0 must match it within the band that
// defines roughly constant.
inline constexpr double kTheoryBound = kOmegaLevelBound;
// Version 4's omega_0 of an S_d: the one oscillator fit over all its seeds' periodograms (lfo's
// joint fit, Sd::omega_0_joint) or, until LFO.h5 records it, the mean over converged per-seed
// fits (Sd::omega_0). The single switch of its source.
enum class Omega0Source { seed_means, joint_fit };
inline constexpr Omega0Source kOmega0Source = Omega0Source::joint_fit;

// T*(z) differences are compared only where both profiles have phi >= kPhiMinForT (above the
// column T* is undefined and very noisy).
inline constexpr double kPhiMinForT = 0.01;

}  // namespace claims
