// A synthetic study folder for the render tests, produced the way the pipeline produces one:
// RUN.h5 files written with io::write_run_h5 from records whose profiles, energies and z_cm
// follow known laws, then build/bin/coarsegrain, build/bin/lfo and build/bin/fit on them,
// and manifest.json / timing.log as scale and the Makefile write them.
//
// Per family f and diameter d (seed s = 1, 2; e_s = s - 1.5):
//   phi_d(z) = Phi(z) (1 + phi_shift(d)) (1 + 1e-3 e_s sin z), Phi(z) = 0.5 exp(-((z - 10)/5)^2)
//   T_d(z)   = Theta(z) (1 + T_shift(d)),                        Theta(z) = 1 + 4 exp(-z/3)
//   D(t) = I_over_d(d) d l^2 t (1 + 2e-3 e_s), W(t) = (1 + closure) D(t)
//   z_cm(t) = 5 + d^beta A_s (sin(omega_s(d) t + s) + 0.3 noise + drift (t - t_eq)_+ / t_meas),
//   A_s = 0.05 (1 + 0.1 s),
//   omega_s(d) = 1.1 (1 + 0.02 s) d^omega_slope
// so that I_d/d, the energy closure, a_0 ~ d^beta and omega_0 ~ d^omega_slope are known.
#pragma once
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/run_record.h"
#include "io/params.h"
#include "io/run_h5.h"
#include "leidenfrost_record.h"
#include "stage_runner.h"
#include "test_rng.h"

namespace render_test {

namespace fs = std::filesystem;

struct FamilySpec {
  std::string name;
  double F = 12;  // filling layers of S_1: N = F (l/d)^2 / d (docs/PHYSICS.md section 2)
  double r1 = 0.9;
  std::vector<double> diameters;
  std::function<double(double)> phi_shift = [](double) { return 0.0; };
  std::function<double(double)> T_shift = [](double) { return 0.0; };
  std::function<double(double)> I_over_d = [](double) { return 20.0; };
  double closure = 0.0;
  double beta = 0.5;
  double omega_slope = 0.0;
  // a linear z_cm ramp over the window of drift * d^beta A_s: a run still relaxing
  double drift = 0.0;
  std::vector<double> fig1;  // diameters of fig1 runs (base l = 5), none by default
};

inline constexpr double kTeq = 10, kTmeas = 120, kDt = 0.02, kDz = 0.05, kZtop = 30;
inline constexpr int kBlocks = 8;

inline io::RunFile run_file(const FamilySpec& f, double d, double l, std::int64_t N,
                            std::uint64_t seed) {
  io::RunFile run;
  auto& p = run.params;
  p.scene = core::Scene::leidenfrost;
  p.system.d = d;
  p.system.N = N;
  p.system.r = std::sqrt(1 - (1 - f.r1 * f.r1) * d * d);
  p.system.r_wall = p.system.r;
  p.system.t_c = 1e-5 * d;
  p.system.g = 1;
  p.system.l = l;
  p.system.floor = {0.1 * d, 30 / std::sqrt(d), 0};
  p.run.seed = seed;
  p.run.t_eq = kTeq;
  p.run.t_meas = kTmeas;
  p.run.dt_ts = kDt;
  p.run.dz = kDz;
  p.run.z_top = kZtop;
  run.provenance = {{"family", f.name}};
  return run;
}

inline core::RunRecord record(const FamilySpec& f, double d, std::uint64_t seed, double l) {
  const auto N = static_cast<std::int64_t>(std::llround(f.F * (l / d) * (l / d) / d));
  auto r = test_support::leidenfrost_record(d, l, N, kTeq, kTmeas);
  r.run_json = io::to_json(run_file(f, d, l, N, seed)).dump(2);
  r.seed = seed;
  r.code_version = "synthetic-v1";
  r.z_top = kZtop;
  r.wall_s = 1.5 * static_cast<double>(seed);
  r.events = {{"pair", 1000 * static_cast<std::int64_t>(seed)}, {"floor", 10}, {"cell", 5}};
  const double es = static_cast<double>(seed) - 1.5;
  const double I = f.I_over_d(d) * d * (1 + 2e-3 * es);
  const double amp = 0.05 * (1 + 0.1 * static_cast<double>(seed)) * std::pow(d, f.beta);
  const double w = 1.1 * (1 + 0.02 * static_cast<double>(seed)) * std::pow(d, f.omega_slope);
  test_support::Rng rng(1000 + seed);
  const auto n = static_cast<std::size_t>(std::llround(r.t_end / kDt)) + 1;
  // The tone's phase diffuses so that its line has a width, gamma = 0.1, that the oscillator
  // fit resolves (a pure tone's gamma is only an upper limit, and it has no Q).
  double phase = static_cast<double>(seed);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * kDt;
    phase += std::sqrt(0.1 * kDt) * rng.normal();
    auto& s = r.series;
    s.time.push_back(t);
    s.step.push_back(static_cast<std::int64_t>(i) * 10);
    const double ramp = t > kTeq ? f.drift * (t - kTeq) / kTmeas : 0.0;
    s.z_cm.push_back(5 + amp * (std::sin(w * t + phase) + 0.3 * rng.normal() + ramp));
    s.kinetic_energy.push_back(1);
    s.potential_energy.push_back(1);
    s.dissipated_energy.push_back(I * l * l * t);
    s.floor_work.push_back((1 + f.closure) * I * l * l * t);
    s.floor_z.push_back(0);
  }
  auto& p = r.profiles;
  p.dz = kDz;
  p.z_lo = -kDz * std::ceil(0.1 * d / kDz - 1e-9);
  p.n_slabs = static_cast<int>(std::ceil((kZtop - p.z_lo) / kDz - 1e-9));
  const double ns = 50;  // samples per block
  for (int b = 0; b < kBlocks; ++b) {
    p.block_t0.push_back(kTeq + kTmeas * b / kBlocks);
    p.block_duration.push_back(kTmeas / kBlocks);
    p.block_samples.push_back(static_cast<std::int64_t>(ns));
    for (int k = 0; k < p.n_slabs; ++k) {
      const double z = p.z_lo + (k + 0.5) * kDz;
      const double Phi = 0.5 * std::exp(-((z - 10) / 5) * ((z - 10) / 5));
      const double phi = Phi * (1 + f.phi_shift(d)) * (1 + 1e-3 * es * std::sin(z + b));
      const double T = (1 + 4 * std::exp(-z / 3)) * (1 + f.T_shift(d));
      const double vol = phi * l * l * kDz * ns;
      p.volume.push_back(vol);
      p.volume_v.insert(p.volume_v.end(), {0.0, 0.0, 0.0});
      p.volume_v2.push_back(3 * T * vol);
      p.centre_mass.push_back(vol * 6 / 3.141592653589793);
      p.kinetic_flux.push_back(0);
      p.collision_flux.push_back(0);
    }
  }
  return r;
}

// A fig1 run: base l = 5, one snapshot of N particles on a lattice, speeds growing downwards.
inline core::RunRecord fig1_record(const FamilySpec& f, double d) {
  auto r = record(f, d, 1, 5.0);
  core::Snapshot s;
  s.time = r.t_end;
  s.step = 12345;
  const int per_row = static_cast<int>(std::floor(5.0 / d));
  for (std::int64_t i = 0; i < r.N; ++i) {
    const auto ii = static_cast<int>(i);
    const double x = (ii % per_row + 0.5) * d, y = ((ii / per_row) % per_row + 0.5) * d;
    const double z = (ii / (per_row * per_row) + 0.5) * d;
    s.position.insert(s.position.end(), {x, y, z});
    s.velocity.insert(s.velocity.end(), {0.1, 0.0, 3.0 / (1 + z)});
  }
  r.snapshots.push_back(s);
  return r;
}

// Writes the family into study/<name>/... and runs the stages; returns "" or what failed.
inline std::string build_family(const fs::path& study, const FamilySpec& f) {
  nlohmann::json manifest = {{"study", "synthetic"},
                             {"family", f.name},
                             {"runs", nlohmann::json::array()},
                             {"fig1", nlohmann::json::array()}};
  std::vector<std::string> lfo_files;
  std::ofstream timing(study / "timing.log", std::ios::app);
  for (double d : f.diameters) {
    const std::string tag = io::diameter_tag(d);
    std::string inputs;
    for (std::uint64_t seed : {1u, 2u}) {
      const fs::path dir = study / f.name / tag / ("seed" + std::to_string(seed));
      fs::create_directories(dir);
      const double l = 5 * d;
      const auto rec = record(f, d, seed, l);
      io::write_run_h5((dir / "RUN.h5").string(), rec);
      manifest["runs"].push_back({{"d", d},
                                  {"tag", tag},
                                  {"seed", seed},
                                  {"N", rec.N},
                                  {"dir", f.name + "/" + tag + "/seed" + std::to_string(seed)}});
      inputs += " " + (dir / "RUN.h5").string();
      timing << "simulate " << (dir / "RUN.h5").string() << " " << rec.wall_s << "\n";
    }
    const fs::path sd = study / f.name / tag;
    std::string err;
    if (test_support::run_stage("coarsegrain", "--out " + (sd / "FIELDS.h5").string() + inputs,
                                nullptr, &err) != 0)
      return "coarsegrain " + sd.string() + ": " + err;
    if (test_support::run_stage("lfo", "--out " + (sd / "LFO.h5").string() + inputs, nullptr,
                                &err) != 0)
      return "lfo " + sd.string() + ": " + err;
    timing << "coarsegrain " << (sd / "FIELDS.h5").string() << " 0.25\n";
    timing << "lfo " << (sd / "LFO.h5").string() << " 0.125\n";
    lfo_files.push_back((sd / "LFO.h5").string());
  }
  std::string files, err;
  for (const auto& x : lfo_files) files += " " + x;
  if (test_support::run_stage("fit", "--out " + (study / f.name / "FIT.h5").string() + files,
                              nullptr, &err) != 0)
    return "fit " + f.name + ": " + err;
  for (double d : f.fig1) {
    const std::string dir = "fig1/" + io::diameter_tag(d);
    fs::create_directories(study / dir);
    const auto rec = fig1_record(f, d);
    io::write_run_h5((study / dir / "RUN.h5").string(), rec);
    manifest["fig1"].push_back({{"d", d}, {"N", rec.N}, {"dir", dir}});
  }
  std::ofstream(study / f.name / "manifest.json") << manifest.dump(2) << "\n";
  return "";
}

}  // namespace render_test
