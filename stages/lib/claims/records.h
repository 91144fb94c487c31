// The study's records (core/fields_record.h, core/lfo_record.h, core/continuum_record.h) as the
// claims' model (claims/model.h): each value with the degrees of freedom of its error. The
// checks that a record belongs to its S_d (its d, its family) are the reader's.
#pragma once
#include <cstddef>
#include <limits>
#include <optional>
#include <string>

#include "claims/model.h"
#include "core/continuum_record.h"
#include "core/fields_record.h"
#include "core/lfo_record.h"

namespace claims {

// A coarsegrain total: its error is the larger of the seed-to-seed error (n_seeds - 1 degrees
// of freedom) and the blocked one (blocks - 1).
Value value_of(const core::Quantity& q, std::size_t n_seeds, int blocks);
Value value_of(const core::ValueErr& v, double dof);

// FIELDS.h5 into sd: l, N, the restitutions, the profiles and the totals.
void add_fields(const core::FieldsRecord& f, Sd& sd);
// LFO.h5 into sd: a_0, the oscillator's means over converged fits, the Welch peak, the drift
// and the spectrum.
void add_lfo(const core::LfoRecord& r, Sd& sd);
// CONTINUUM.h5 into sd: every mode, with profiles where it converged.
void add_continuum(const core::ContinuumRecord& r, Sd& sd);
// FIT.h5 of a family: each fit's value with its error, the fit's dof and its Birge ratio.
Fit fit_of(const core::FitRecord& r);

// ---- inputs that the records do not carry yet ---------------------------------------------------
// Each is a plain struct that the reader fills from the fields of its file once they exist
// (docs/FORMATS.md); until then the S_d keeps its NaN values and the claims that need them say
// so (inconclusive).

// The totals over the first and the second half of every seed's window (coarsegrain): each a
// core::Quantity as FIELDS.h5's totals are (the larger of the seed and the blocked error), and
// optionally the second-minus-first change paired by seed.
struct HalvesInput {
  core::Quantity I_d_first, I_d_second, T_tot_first, T_tot_second;
  bool has_change = false;  // the paired changes below are recorded
  core::Quantity I_d_change, T_tot_change;
  double I_d_change_dof = 0, T_tot_change_dof = 0;  // 0: not recorded (the rule of value_of)
  std::size_t n_seeds = 0;
  int blocks = 0;  // the profile blocks over all seeds (the halves' blocked errors: half each)
};
void add_halves(const HalvesInput& h, Sd& sd);
// The halves of a FIELDS.h5 that has them (FieldsRecord::halves.present).
HalvesInput halves_of(const core::FieldsRecord& f);

// The frequency's theory per S_d (coarsegrain from phi(z)): values and standard errors, with
// the degrees of freedom of those errors (the seeds less one for a seed error).
struct FrequencyTheoryInput {
  core::ValueErr sqrt_g_rho_over_m, spring;
  double dof = std::numeric_limits<double>::quiet_NaN();
  std::string split;  // the gas/bed split, as text
};
void add_frequency_theory(const FrequencyTheoryInput& t, Sd& sd);
// The split the claim uses (docs/CLAIMS.md, "The frequency of the oscillation against its
// theory"): the bed's lower edge, the one rule without a free threshold.
inline constexpr const char* kTheorySplit = "steepest_rise";
// The two estimates of a FIELDS.h5 at that split; none when it has no theory or no such split.
std::optional<FrequencyTheoryInput> theory_of(const core::FieldsRecord& f);

// omega_0 of lfo's joint oscillator fit over all the seeds' periodograms, with the degrees of
// freedom of its error.
void add_joint_omega(const core::ValueErr& omega_0, double dof, Sd& sd);

}  // namespace claims
