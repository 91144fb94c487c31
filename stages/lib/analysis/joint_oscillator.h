// One fit of the low-frequency oscillation over all the seeds of one S_d (docs/PHYSICS.md
// section 4), and the test for a second resonance in its slow band.
//
// Why a joint fit. The seeds of one S_d are replicas of one stationary process: their z_cm
// series have one spectrum. Fitted one by one (oscillator.h), a short window whose slow band
// (omega ~ 0.2 at d = 1/2 and 1/4) carries as much power as the oscillation (omega_0 ~ 1) lets
// each seed's single resonance settle on either, and the seed mean of omega_0 becomes a mixture
// of two answers. Here the seeds' debiased Whittle log likelihoods (oscillator.h states it) are
// summed, l = sum_seeds l_seed, with every spectral parameter shared:
//   - omega_0, gamma and the oscillator's variance s_osc^2: one oscillation;
//   - the slow band's variances and rates, and the white floor's variance: the floor is the
//     process's (the fast fluctuations of z_cm aliased into the band) at one sampling dt, not a
//     property of a seed, and the seeds sample one process. A per-seed floor would add R - 1
//     parameters to absorb differences that are noise; the per-seed goodness of fit
//     (chi2_dof_max) says whether a seed disagrees.
// Seeds of one window length share their expectation E_k, so their periodograms enter summed
// (whittle.h): the joint fit costs about as much as one seed's.
//
// The slow band. The seed-averaged Welch spectra of the dissipative S_d show two shapes below
// the oscillation: at d = 1/2 a maximum at omega ~ 0.24 with a third of it at the lowest bins (a
// band peaked away from zero, which no Lorentzian centred on zero has), at d <= 1/8 a band
// falling from zero frequency (an Ornstein-Uhlenbeck shape, and a drift of a window that is
// short against the bed's relaxation). So the model keeps the Ornstein-Uhlenbeck term of
// oscillator.h (rate nu) and adds, where the data ask for it, a second damped resonance below
// the oscillation:
//   S_res(w) = s_res^2 (2/pi) gamma_s omega_s^2 / ((omega_s^2 - w^2)^2 + gamma_s^2 w^2),
// of quality Q_s = omega_s / gamma_s in [1/sqrt(2), Q_s_max] (below 1/sqrt(2) its spectrum has
// no maximum away from zero and it would be a second copy of the OU shape, an overdamped
// oscillator being a sum of two zero-centred Lorentzians) and omega_s <= max_ratio omega_0
// (the slow band stays below the oscillation: the two resonances cannot swap roles). Parameters:
// ln omega_0, ln gamma, ln s_osc^2, s_ou^2 / V, ln nu, s_floor^2 / V, s_res^2 / V,
// ln(omega_s / omega_0), ln(gamma_s / omega_s), V the mean of the seeds' sample variances; the
// variances of the slow terms and the floor are linear so that they reach zero, where their
// rates are not identified and are held.
//
// The test. One resonance (the null: oscillation + OU + floor, 6 parameters) against two (+3:
// s_res^2, omega_s, gamma_s), nested at s_res^2 = 0. The statistic T = 2 (l_two - l_one) has no
// chi^2 reference: under the null s_res^2 = 0 lies on the boundary of its range, which alone
// would give the chi-bar-squared mixture (1/2) chi2_0 + (1/2) chi2_1, but omega_s and gamma_s
// are then not identified (they exist only under the alternative), and T is the supremum over
// them of such statistics, larger than any one of them (Davies 1977, 1987). So the reference
// distribution is a parametric bootstrap: replicates of every seed's series simulated exactly
// (Gaussian, simulate_joint_model) from the one-resonance fit, fitted both ways by the same
// procedure (the same band, starts and bounds), T_b recorded; p = (1 + #{T_b >= T}) / (B + 1)
// after B replicates, or, sequentially (Besag and Clifford 1991), h / L once h of the first L
// replicates reach T (a p-value as valid, at a fraction of the cost when the null fits).
// The second resonance is kept when p <= alpha (with (B + 1) alpha an integer, a test of size
// alpha exactly when the fitted null is the truth). Deterministic: the replicates draw from
// core::Rng(seed, RngStream::bootstrap).
//
// Errors: the inverse of the joint Fisher information (the sum of the seeds'); a_0's parts as in
// oscillator.h, each seed's window variance averaged over the seeds. converged and at_bound as
// in oscillator.h for the oscillation; the second resonance on a bound of its shape (Q_s or
// omega_s / omega_0 at a limit) or vanished (s_res = 0) is flagged at_bound with its reason but
// leaves the oscillation's measurement converged. Bad input throws std::invalid_argument naming
// the series and the problem. No I/O here.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "analysis/oscillator.h"
#include "core/rng.h"

namespace analysis {

// The model: oscillation, OU term and floor (OscillatorModel) and the second resonance.
struct JointModel {
  OscillatorModel base;
  double var_res = 0, omega_s = 0.2, gamma_s = 0.2;
};

// The exact expectation of the periodogram I_k of n samples every dt (oscillator.h).
double expected_periodogram(const JointModel& m, double dt, std::size_t n, std::size_t k);

// A Gaussian series of n samples every dt with exactly the model's autocovariance: each
// resonance by the exact propagator of its (x, x') over dt with the matching Gaussian kick, the
// OU term by its exact AR(1) step, the floor white; every term starts in its stationary state.
std::vector<double> simulate_joint_model(const JointModel& m, double dt, std::size_t n,
                                         core::Rng& rng);

// One seed's window.
struct SeriesView {
  std::span<const double> x;
  double dt = 0;
};

struct JointOptions {
  double omega_max = 0;  // top of the fit band [rad/time]; 0: half the Nyquist frequency
  bool second_resonance = false;
  double max_ratio = 0.5;  // omega_s <= max_ratio omega_0
  double Q_s_max = 10;
  int max_iterations = 300;
  int grid_starts = 5;  // starts on a grid of omega_0 over the band beside the caller's
};

struct JointFit {
  JointModel model;
  bool second_resonance = false;
  double omega_0 = 0, omega_0_err = 0, gamma = 0, gamma_err = 0, Q = 0, Q_err = 0;
  double cov_ln_omega_gamma = 0;
  // a_0's parts [units of x]: s_slow = sqrt(s_ou^2 + s_res^2), the whole slow band; errors as
  // OscillatorFit's (s_osc by the delta method, the others the upper steps of the variance)
  double s_osc = 0, s_osc_err = 0, s_slow = 0, s_slow_err = 0, s_ou = 0, s_ou_err = 0;
  double s_res = 0, s_res_err = 0, s_floor = 0, s_floor_err = 0;
  double nu = 0, nu_err = 0;  // NaN error when s_ou = 0
  // the second resonance (NaN without it)
  double omega_s = 0, omega_s_err = 0, gamma_s = 0, gamma_s_err = 0, Q_s = 0, Q_s_err = 0;
  double log_likelihood = 0;
  // chi2_dof and deviance_per_bin as OscillatorFit's over every seed's blocks and bins;
  // chi2_dof_max: the largest seed's own, its blocks less its share of the free parameters
  double chi2_dof = 0, deviance_per_bin = 0, chi2_dof_max = 0;
  double omega_fit_lo = 0, omega_fit_hi = 0;
  std::size_t series = 0, bins = 0, blocks = 0, free_parameters = 0;
  int iterations = 0, starts = 0;
  bool converged = false, at_bound = false;
  std::string reason;
};

struct JointStart {
  double omega_0 = 0, gamma = 0;
};

// The joint fit of the series (all sampled every dt, each at least 64 samples with 16 bins in
// the band). Throws std::invalid_argument for no series, a dt differing between series, and
// whatever fit_oscillator rejects in one of them.
JointFit fit_joint_oscillator(std::span<const SeriesView> series, const JointStart& start,
                              const JointOptions& opt = {});

struct ResonanceTestOptions {
  int replicates = 99;   // B; 0: no test (the one-resonance fit kept, p NaN)
  int exceedances = 10;  // h of the sequential stop
  std::uint64_t seed = 1;
  double alpha = 0.05;
};

struct ResonanceTest {
  JointFit one, two;  // the fits with one and with two resonances
  double statistic = 0, p_value = 0;
  int replicates = 0;  // replicates drawn (fewer than B after a sequential stop)
  bool second_resonance = false;
  std::string reference;
  const JointFit& kept() const { return second_resonance ? two : one; }
};

// Fits both models and tests the second resonance (opt.second_resonance is ignored).
ResonanceTest test_second_resonance(std::span<const SeriesView> series, const JointStart& start,
                                    const JointOptions& opt = {},
                                    const ResonanceTestOptions& test = {});

}  // namespace analysis
