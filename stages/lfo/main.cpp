// lfo: the low-frequency oscillation of the bed's centre of mass of one S_d over its seeds
// (docs/PHYSICS.md section 4; the analysis: analysis/lfo.h).
//
//   lfo --out DIR/LFO.h5 [--segment 100] [--omega-lo 0.0628] [--omega-hi W] [--bootstrap 39]
//       [--bootstrap-seed 1] RUN.h5 [RUN.h5 ...]
//
// Per run, over t >= t_eq: a_0; the oscillator fit of z_cm (omega_0, gamma, Q = omega_0 / gamma,
// s_osc, s_slow with their errors; fitted up to --omega-hi, default omega_d / 2, omega_d from
// the run's RUN.json; started from the peak of a Welch PSD of segments of --segment time units);
// the Welch peak (omega_peak, FWHM, Q_peak) in [--omega-lo, --omega-hi] of a Welch PSD whose
// segment is chosen from the fitted gamma; the drift; across seeds their means and standard
// errors and the mean spectrum; and one joint fit of all the seeds' periodograms (shared omega_0,
// gamma and slow band; analysis/joint_oscillator.h) with the likelihood-ratio test for a second
// resonance in the slow band (--bootstrap replicates of a parametric bootstrap, 0: no test), over
// the whole window and over its first half. Writes LFO.h5 and, beside it, lfo/spectrum.csv,
// lfo/summary.csv and lfo/joint.csv (docs/FORMATS.md). The family fits across diameters are the
// fit stage's. Without a drive (omega_d = 0: the thermal floor) the default --omega-hi is
// pi / dt_ts.
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

#include "analysis/lfo.h"
#include "core/number_text.h"
#include "io/errors.h"
#include "io/lfo_h5.h"
#include "io/run_h5.h"
#include "io/stage_main.h"

namespace {

analysis::RunLfo analyse_run(const std::string& file, const analysis::LfoOptions& opt) {
  const core::RunRecord rec = io::read_run_h5_series(file);
  if (rec.scene != "leidenfrost")
    throw io::InputError(file + ": attribute scene = \"" + rec.scene +
                         "\": lfo needs a leidenfrost run (a floor drive and z_cm)");
  const io::RunFile run = io::run_file_of(rec, file);
  analysis::RunLfo r;
  try {
    r = analysis::analyse_run_lfo(file, rec.series.time, rec.series.z_cm, rec.t_eq,
                                  run.params.system.floor.omega, opt);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(e.what());
  }
  // The Nyquist rule is RUN.json's (io::read_run_file); the series must keep to its dt_ts.
  if (std::abs(r.dt - run.params.run.dt_ts) > 1e-3 * run.params.run.dt_ts)
    throw io::InputError(file + ": observables/z_cm is sampled every " +
                         core::number_text(r.dt, 6) +
                         " but its attribute run_json has run.dt_ts = " +
                         core::number_text(run.params.run.dt_ts, 6));
  r.seed = rec.seed;
  r.d = rec.d;
  r.l = rec.l;
  r.N = rec.N;
  if (run.provenance.contains("family") && run.provenance["family"].is_string())
    r.family = run.provenance["family"].get<std::string>();
  for (const auto& note : r.notes) std::cerr << "lfo: " << note << "\n";
  return r;
}

int run(const std::vector<std::string>& inputs, const std::string& out,
        const analysis::LfoOptions& opt) {
  if (const auto m = analysis::check_lfo_options(opt); !m.empty()) throw io::InputError(m);
  std::vector<analysis::RunLfo> runs;
  for (const auto& f : inputs) runs.push_back(analyse_run(f, opt));
  core::LfoRecord rec;
  const std::size_t n_runs = runs.size();
  std::vector<std::string> notes;
  try {
    rec = analysis::reduce_lfo(std::move(runs), opt, notes);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(e.what());
  }
  for (const auto& note : notes) std::cerr << "lfo: " << note << "\n";
  if (n_runs == 1)
    std::cerr << "lfo: warning: one seed: the fitted values carry their fit's errors, "
                 "omega_peak, FWHM and Q_peak none\n";
  io::write_lfo_h5(out, rec);
  std::cout << nlohmann::json{{"d", rec.d},
                              {"N", rec.N},
                              {"n_seeds", rec.n_seeds},
                              {"a_0", rec.a_0.value},
                              {"a_0_err", rec.a_0.err},
                              {"omega_0", rec.omega_0.value},
                              {"omega_0_err", rec.omega_0.err},
                              {"fwhm", rec.fwhm.value},
                              {"fwhm_err", rec.fwhm.err},
                              {"Q", rec.Q.value},
                              {"Q_err", rec.Q.err},
                              {"gamma", rec.gamma.value},
                              {"gamma_err", rec.gamma.err},
                              {"s_osc", rec.s_osc.value},
                              {"s_osc_err", rec.s_osc.err},
                              {"s_slow", rec.s_slow.value},
                              {"s_slow_err", rec.s_slow.err},
                              {"omega_peak", rec.omega_peak.value},
                              {"omega_peak_err", rec.omega_peak.err},
                              {"Q_peak", rec.Q_peak.value},
                              {"Q_peak_err", rec.Q_peak.err},
                              {"fits_converged", rec.fits_converged},
                              {"segment", rec.segment},
                              {"out", out},
                              {"drift_over_a0", rec.drift_over_a0.value},
                              {"drift_over_a0_err", rec.drift_over_a0.err},
                              {"joint_omega_0", rec.joint.omega_0.value},
                              {"joint_omega_0_err", rec.joint.omega_0.err},
                              {"joint_gamma", rec.joint.gamma.value},
                              {"joint_gamma_err", rec.joint.gamma.err},
                              {"joint_s_osc", rec.joint.s_osc.value},
                              {"joint_s_osc_err", rec.joint.s_osc.err},
                              {"joint_s_slow", rec.joint.s_slow.value},
                              {"joint_s_slow_err", rec.joint.s_slow.err},
                              {"joint_converged", rec.joint.converged},
                              {"lr_statistic", rec.resonance_test.statistic},
                              {"lr_p_value", rec.resonance_test.p_value},
                              {"second_resonance", rec.resonance_test.second_resonance}}
                   .dump()
            << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "lfo: the low-frequency oscillation of z_cm of one S_d over its seeds: a_0, an oscillator "
      "fit per seed and one over all seeds (omega_0, gamma, Q, a_0's parts, a test for a second "
      "resonance) and the Welch peak (omega_peak, FWHM, Q_peak)"};
  std::vector<std::string> inputs;
  std::string out;
  analysis::LfoOptions opt;
  app.add_option("--out", out, "output file (LFO.h5)")->required();
  app.add_option("--segment", opt.segment,
                 "Welch segment of the spectrum that starts the oscillator fit [time units]; the "
                 "Welch-peak estimator chooses its own from the fitted gamma")
      ->capture_default_str();
  app.add_option("--omega-lo", opt.omega_lo, "lower end of the peak search band [sqrt(g/d_1)]")
      ->capture_default_str();
  app.add_option("--omega-hi", opt.omega_hi,
                 "upper end of the peak search band and of the oscillator fit [sqrt(g/d_1)] "
                 "(default omega_d / 2; pi / dt without a drive)");
  app.add_option("--bootstrap", opt.bootstrap,
                 "parametric bootstrap replicates of the joint fit's test for a second resonance "
                 "(0: no test, one resonance kept)")
      ->capture_default_str();
  app.add_option("--bootstrap-seed", opt.bootstrap_seed, "seed of the bootstrap's random numbers")
      ->capture_default_str();
  app.add_option("inputs", inputs, "RUN.h5 files of one S_d")->required();
  return io::parse_and_run("lfo", app, argc, argv, [&] { return run(inputs, out, opt); });
}
