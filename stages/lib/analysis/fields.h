// Profiles and totals of one S_d from the RUN records of its seeds (docs/PHYSICS.md section 4):
// <phi(z)>_t, <T*(z)>_t, <u_z(z)>_t on slabs of height merge * dz_run; the totals I_d, J_in,
// I_d / d, T*_tot, I_d / (d T*_tot), the energy closure |J_in - I_d| / I_d; and two checks, the
// particle count recovered from phi(z) and the hydrostatic balance of the paper's eq. 3a; the
// totals I_d, J_in and T*_tot over the first and second halves of each seed's window and their
// change (steadiness); and the LFO frequency's theory from phi(z) and T*(z)
// (analysis/frequency_theory.h), each split rule's values with errors by the same rule.
//
// Error rule (every Quantity and profile column): err = max(err_seeds, err_blocks), the larger
// (more honest) of
//   err_seeds   the standard error of the R per-seed estimates (0 when R = 1), and
//   err_blocks  a blocked jackknife over the blocks of all seeds (profile blocks of dt_block for
//               the profiles, T*_tot, N and the hydrostatic check; 64 equal chunks of each
//               seed's measurement window for I_d and J_in): blocks are grouped into bins of
//               1, 2, 4, ... consecutive blocks while at least 8 bins remain, the jackknife error
//               of the pooled estimator is computed at every level, and the largest is kept
//               (Flyvbjerg & Petersen 1989 for correlated data; jackknife for ratio estimators).
// For J_in - I_d (= Delta E / (l^2 t_meas) by the energy balance) and the hydrostatic residual
// (= Delta P_above / (l^2 t_meas)) the per-block values are time derivatives whose sum
// telescopes, so err_blocks overestimates their error by about sqrt(number of bins): measured
// 4-7x on d = 1 runs against the spread over 6 seeds. The checks built on them are conservative.
// Values are pooled estimators over all samples of all seeds, as docs/PHYSICS.md section 4
// defines them (sum V v^2 / sum V over samples and particles), not means of per-seed values.
// Units: lengths d_1, velocities sqrt(g d_1), energies m_1 g d_1, times sqrt(d_1 / g).
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "analysis/statistics.h"
#include "core/fields_record.h"
#include "core/run_record.h"

namespace analysis {

// The result types live in core/fields_record.h (they are the content of FIELDS.h5).
using core::FieldHalves;
using core::FieldProfiles;
using core::FieldTotals;
using core::FrequencyTheory;
using core::HydrostaticCheck;
using core::ProfileColumn;
using core::Quantity;

struct FieldsResult {
  FieldProfiles profiles;
  HydrostaticCheck hydrostatic;
  FieldTotals totals;
  FieldHalves halves;
  FrequencyTheory frequency;
};

// The smoothing width of the frequency theory's split rules: max(d, kSplitSmoothing) [d_1]. The
// bed's lower flank is a few d_1 wide in every S_d, so a width of one reference diameter keeps
// it while averaging out slab noise and, at d >= 1, the layering of period d.
inline constexpr double kSplitSmoothing = 1.0;

// What is wrong with one record for this reduction ("" if nothing): not the leidenfrost scene,
// no or inconsistent profile blocks, a time series that does not cover [t_eq, t_eq + t_meas].
// dz > 0 and a finite z_lo are the RUN.h5 reader's checks (io/run_h5.h).
std::string check_run(const core::RunRecord& run);
// What differs between two records that must be seeds of one S_d ("" if nothing):
// d, N, l, mass, g, and the profile grid (z_lo, dz, n_slabs).
std::string check_same_system(const core::RunRecord& a, const core::RunRecord& b);
// "" if merge run slabs of the grid make whole slabs of the column, else what is wrong.
std::string check_merge(const core::ProfileBlocks& p, int merge);

// Reduces the seeds of one S_d (records already checked). merge: run slabs per output slab;
// restitution: the particles' r (RUN.json system.r), the e of the frequency theory's equation of
// state. Throws std::invalid_argument if the records fail the checks above or r is not in (0, 1].
FieldsResult reduce_fields(const std::vector<const core::RunRecord*>& runs, int merge,
                           double restitution);

// Blocked jackknife of a pooled estimator: rows[b] holds additive sums of block b (all rows of
// one length), est maps summed rows to outputs. Returns, per output, the estimate of the sums of
// all rows and the largest jackknife error over binning levels (bins of 1, 2, 4, ... rows while
// >= 8 bins remain; with 2..7 rows only single rows). err = 0 for fewer than 2 rows; NaN when an
// output is NaN in some leave-one-out sample (its error is then unknown).
using Estimator = std::function<std::vector<double>(const std::vector<double>&)>;
std::vector<Estimate> blocked_jackknife(const std::vector<std::vector<double>>& rows,
                                        const Estimator& est);

}  // namespace analysis
