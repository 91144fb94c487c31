// The study as the claims see it: per family its S_d (fields, totals and oscillation of their
// seeds) and its fits across d, built from the study's records (claims/records.h). Plain data;
// the drawing program reads the files into it.
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "claims/profile.h"
#include "core/run_record.h"

namespace claims {

// A measured value, its standard error, the degrees of freedom of that error (NaN: unknown or
// none, e.g. one seed without a blocked error; infinite: many blocks) and, for a fit, the Birge
// ratio already included in err (docs/CLAIMS.md).
struct Value {
  double v = 0, err = 0;
  double dof = std::numeric_limits<double>::quiet_NaN();
  double err_scale = 1;
};

// The continuum (steady hydrodynamics) solution of one S_d, from CONTINUUM.h5 (continuum stage,
// optional): per floor boundary mode, its phi(z) and T(z) on the FIELDS slabs.
struct ContinuumMode {
  std::string name;  // "floor_T" (floor temperature from the simulation) or "wall_input"
  bool converged = false;
  std::string message;
  double T_floor = 0;
  Profile phi, T;  // errors zero: a solution, not a measurement
};

// A total over the first and the second half of every seed's window (coarsegrain), for the
// steadiness of version 4. present false where FIELDS.h5 has no halves.
struct HalfTotals {
  bool present = false;
  Value first, second;  // means over seeds of each half's value
  // second - first paired by seed, with its seed error and seeds - 1 dof; NaN when not
  // recorded (then first and second are combined as independent errors)
  Value change{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
};

// The frequency of the oscillation from the measured phi(z) (coarsegrain, FIELDS.h5): NaN where
// not recorded.
struct FrequencyTheory {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  Value sqrt_g_rho_over_m{nan, nan};  // sqrt(g rho_g / m_s), the paper's omega_0^t made a frequency
  Value spring{nan, nan};             // the dense-gas spring estimate
  std::string split;                  // how the gas and the bed were told apart (report text)
};

struct Sd {  // one S_d: fields, totals and the LFO of its seeds
  std::string family, tag, dir;
  double d = 0, l = 0;
  double r = 0, r_wall = 0;  // the pairs' and the floor's restitution (FIELDS.h5)
  std::int64_t N = 0;
  Profile phi, T;
  Value I_d, J_in, I_d_over_d, T_tot, I_d_over_dT, closure, N_recovered;
  Value a_0, omega_0, fwhm, Q;      // omega_0, Q = omega_0 / gamma: the oscillator model's
  Value gamma, s_osc, s_slow;       // its damping rate and the a_0 parts of its two terms
  Value omega_peak, Q_peak;         // the Welch peak's frequency and omega_peak / FWHM
  std::int64_t fits_converged = 0;  // runs whose oscillator fit converged
  // omega_0 of one oscillator fit over all the seeds' periodograms (lfo's joint fit; NaN until
  // LFO.h5 records it); version 4 reads it when kOmega0Source says so
  Value omega_0_joint{std::numeric_limits<double>::quiet_NaN(),
                      std::numeric_limits<double>::quiet_NaN()};
  double Q_mean_spectrum = 0, omega_d = 0;
  // mean over seeds of the z_cm drift / a_0 (lfo's steadiness check; NaN in older LFO.h5 files
  // and, for the error, with one seed)
  Value drift{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  std::int64_t fields_seeds = 0;  // the seeds coarsegrain reduced (the dof of seed errors + 1)
  std::int64_t lfo_seeds = 0;
  std::int64_t peaks_resolved = 0;  // runs whose LFO peak lfo resolved (a local maximum)
  std::vector<double> omega, psd, psd_err;
  std::vector<core::RunRecord> runs;  // the root attributes of each seed's RUN.h5
  std::string fields_version, lfo_version;
  std::vector<ContinuumMode> continuum;  // empty when the S_d has no CONTINUUM.h5
  HalfTotals I_d_halves, T_tot_halves;   // the window's halves (version 4's steadiness)
  FrequencyTheory theory;                // omega_0 from phi(z) (our test of its theory)
  double n_per_area() const { return static_cast<double>(N) / (l * l); }
};

// a_0 = C d^beta over the diameters d <= max (FIT.h5 small_d_*).
struct SmallDFit {
  bool ok = false;
  double max = 0, C = 0;
  Value beta;
  std::vector<double> d;
  std::string why;  // when not ok
  // the degrees of freedom of beta's error by version 4's rule where FIT.h5 records them (NaN:
  // not recorded; the claims compute them from the points, fit_error_dof)
  double err_dof = std::numeric_limits<double>::quiet_NaN();
};

struct Fit {  // FIT.h5 of a family
  // false for a family of one diameter: the fits below are NaN, power_laws_why says so
  bool power_laws_ok = true;
  std::string power_laws_why;
  Value C_half, C, beta, omega_mean, omega_amp, omega_slope;
  // The weighted mean over the S_d of the joint fits' omega_0 (FIT.h5 joint_omega_mean); its
  // dof from the joint fits' errors (joint_omega_mean_err_dof), NaN where FIT.h5 lacks it.
  Value joint_omega_mean;
  Value gamma_amp, gamma_slope;  // gamma = C d^slope (when gamma_ok)
  bool gamma_ok = false;
  std::string gamma_why;
  bool omega_ok = true;  // omega_mean and omega_slope exist (FIT.h5 omega_ok)
  std::string omega_why;
  SmallDFit small_d;
  double chi2_dof_half = 0, chi2_dof = 0, omega_slope_chi2_dof = 0;
  std::int64_t n_diameters = 0;
};

struct Family {
  std::string name;
  std::vector<Sd> sds;  // decreasing d
  Fit fit;
};

}  // namespace claims
