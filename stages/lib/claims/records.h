// The study's records (core/fields_record.h, core/lfo_record.h, core/continuum_record.h) as the
// claims' model (claims/model.h): each value with the degrees of freedom of its error. The
// checks that a record belongs to its S_d (its d, its family) are the reader's.
#pragma once
#include <cstddef>

#include "claims/model.h"
#include "core/continuum_record.h"
#include "core/fields_record.h"
#include "core/lfo_record.h"

namespace claims {

// A coarsegrain total: its error is the larger of the seed-to-seed error (n_seeds - 1 degrees
// of freedom) and the blocked one (blocks - 1).
Value value_of(const core::Quantity& q, std::size_t n_seeds, int blocks);
Value value_of(const core::ValueErr& v, double dof);

// FIELDS.h5 into sd: l, N, the profiles and the totals.
void add_fields(const core::FieldsRecord& f, Sd& sd);
// LFO.h5 into sd: a_0, the oscillator's means over converged fits, the Welch peak, the drift
// and the spectrum.
void add_lfo(const core::LfoRecord& r, Sd& sd);
// CONTINUUM.h5 into sd: every mode, with profiles where it converged.
void add_continuum(const core::ContinuumRecord& r, Sd& sd);
// FIT.h5 of a family: each fit's value with its error, the fit's dof and its Birge ratio.
Fit fit_of(const core::FitRecord& r);

}  // namespace claims
