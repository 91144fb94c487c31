// simulate: one event-driven run of a scene (docs/PHYSICS.md sections 3, 6 and 8).
//   simulate --params RUN.json --out RUN.h5 [--resume] [--extend] [--t-meas T] [--validate]
// Writes RUN.h5 (H5MD layout, ARCHITECTURE.md) and its XDMF description RUN.xdmf atomically at
// the end, and beside them the final state RUN.h5.final (the engine's state at t_end; with RUN.h5,
// all a longer run needs). While running it keeps a checkpoint RUN.h5.ckpt, rewritten every
// --checkpoint-every seconds of wall time and on SIGTERM/SIGINT (which then end the run with exit
// 1); --resume continues from it and gives datasets bit-identical to an uninterrupted run. --extend
// continues the finished RUN.h5 from its final state to the longer run.t_meas of the RUN.json (or
// --t-meas), bit-identical to a run of that window from the start; a RUN.json with `start_from`
// starts from the final state of another RUN.h5 (docs/HOWTO.md). Progress goes to stderr at most
// once a second, each line naming the run, and with every start, resume and stop to RUN.h5.log
// beside the output; the last stdout line is the JSON summary.
#include <signal.h>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>

#include "analysis/statistics.h"
#include "continuation.h"
#include "core/number_text.h"
#include "core/simulation.h"
#include "io/atomic_file.h"
#include "io/code_version.h"
#include "io/errors.h"
#include "io/params.h"
#include "io/run_h5.h"
#include "io/stage_main.h"
#include "io/start_profile.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) {
  g_signal = sig;
}

// Temporaries "<target>.tmp<pid>" of a simulate killed by SIGKILL mid-write (io::temporary_path)
// are never renamed into place; remove those whose pid is no live process on this host before a
// (re)run. On a file system shared by several hosts a pid could be alive elsewhere: the files are
// only ever partial outputs, never targets, so removing them at most fails that other writer.
void remove_dead_temporaries(const fs::path& target) {
  const auto dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const std::string prefix = target.filename().string() + ".tmp";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const auto name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    // "<pid>", or "<pid>.tmp<pid>" for the staged final state's own temporary.
    auto digits = name.substr(prefix.size());
    if (const auto dot = digits.find(".tmp"); dot != std::string::npos) {
      if (digits.substr(dot + 4) != digits.substr(0, dot)) continue;
      digits.resize(dot);
    }
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const auto pid = static_cast<pid_t>(std::stol(digits));
    if (::kill(pid, 0) != 0 && errno == ESRCH) fs::remove(e.path(), ec);
  }
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Pressure and collision rate of the box scene from its per-tick sums, with block-averaged errors.
void add_box_summary(const core::Simulation& sim, nlohmann::json& out) {
  const auto& b = sim.box_ticks();
  const double n = static_cast<double>(sim.record().N);
  std::vector<double> z, rate;
  for (std::size_t k = 0; k < b.duration.size(); ++k) {
    z.push_back(1 + b.virial[k] / (2 * b.kinetic[k] * b.duration[k]));
    rate.push_back(2 * b.pairs[k] / (n * b.duration[k]));
  }
  const auto ez = analysis::mean_blocked(z), er = analysis::mean_blocked(rate);
  out["Z"] = ez.value;
  out["Z_err"] = ez.err;
  out["collision_rate"] = er.value;
  out["collision_rate_err"] = er.err;
}

// The run's messages, each on stderr as "simulate: <RUN.h5>: ..." and appended with its UTC time
// to <RUN.h5>.log beside the output, so that every run keeps its history (starts, resumes,
// progress, stops, the end) across the reruns make or a batch system may give it.
class RunLog {
 public:
  explicit RunLog(const std::string& out) : name_(out), file_(out + ".log", std::ios::app) {}
  void line(const std::string& text, bool to_stderr = true) {
    if (to_stderr) std::cerr << "simulate: " << name_ << ": " << text << "\n";
    const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &utc);
    file_ << stamp << " " << text << "\n" << std::flush;
  }

 private:
  std::string name_;
  std::ofstream file_;
};

using MakeSimulation = std::function<std::unique_ptr<core::Simulation>()>;

// The simulation `make` builds, continued from `resume_from` when that checkpoint exists and is
// one of this run (a checkpoint of other parameters, or a damaged one, is not ours to continue:
// the run starts anew).
std::unique_ptr<core::Simulation> start_simulation(const MakeSimulation& make,
                                                   const fs::path& resume_from, RunLog& log) {
  auto sim = make();
  if (resume_from.empty() || !fs::exists(resume_from)) return sim;
  try {
    sim->restore(io::read_bytes(resume_from));
    log.line("resumed from " + resume_from.string() +
             " at t = " + core::number_text(sim->time(), 6));
  } catch (const std::runtime_error& e) {
    log.line("ignoring " + resume_from.string() + " (" + e.what() + "); starting anew");
    sim = make();
  }
  return sim;
}

// How the initial state is made: from the final state of the RUN.json's start_from, from its
// start profile, or the scene's lattice. A schedule or state the Simulation refuses is bad
// input of the RUN.json. With `lattice_only` (an extension: its state comes from RUN.h5.final)
// no start file is read.
MakeSimulation simulation_maker(const simulate::RunInput& in, const std::string& params_file,
                                bool validate, bool lattice_only, nlohmann::json& summary,
                                core::RunOrigin& origin) {
  std::shared_ptr<std::vector<core::Particle>> particles;
  std::shared_ptr<core::StartProfile> profile;
  if (!lattice_only && !in.run.start_from.empty()) {
    const auto s = io::read_start_run(in.run, params_file);
    particles = std::make_shared<std::vector<core::Particle>>(core::initial_state_from(
        in.run.params, s.record.snapshots.back(), s.source.params, s.record.t_end));
    origin.start_from = s.file;
    origin.start_from_run_json = s.record.run_json;
    origin.start_from_code_version = s.record.code_version;
    origin.start_from_t_end = s.record.t_end;
    summary["start_from"] = s.file;
  }
  if (!lattice_only && !in.run.start_profile.empty()) {
    const auto file = io::start_profile_path(in.run, params_file);
    profile = std::make_shared<core::StartProfile>(io::read_start_profile(file, params_file));
    summary["start_profile"] = file;
  }
  return [=, &in] {
    try {
      if (particles)
        return std::make_unique<core::Simulation>(in.run.params, in.text, *particles, validate);
      return std::make_unique<core::Simulation>(in.run.params, in.text, validate, profile.get());
    } catch (const std::invalid_argument& e) {
      throw io::InputError(params_file + ": " + e.what());
    }
  };
}

// Continues the finished run `done` (read_done_run) in `sim`, a fresh simulation of the longer
// window; InputError naming the file at fault when it cannot be continued exactly.
void extend_simulation(core::Simulation& sim, const simulate::DoneRun& done,
                       const std::string& out_file, RunLog& log) {
  try {
    sim.extend(done.final_state, done.record, done.run.params);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(out_file + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw io::InputError(simulate::final_state_path(out_file) + ": " + e.what() +
                         ": not the final state of " + out_file);
  }
  log.line("continuing from its final state " + simulate::final_state_path(out_file) +
           " at t = " + core::number_text(sim.time(), 6) + " (t_meas " +
           core::number_text(done.run.params.run.t_meas, 6) + " done)");
}

// The RUN.json's departures from its family's scaling (io::scaling_departures): said on stderr
// and in the log, kept in the summary and in RUN.h5 (origin.departures). A hand edit runs (it
// may be meant), but not without a word; a provenance too damaged to check is said too.
void note_departures(const io::RunFile& run, const std::string& params_file, RunLog& log,
                     nlohmann::json& summary, core::RunOrigin& origin) {
  std::vector<io::Departure> found;
  origin.departures.clear();
  try {
    found = io::scaling_departures(run, params_file);
  } catch (const io::InputError& e) {
    log.line(std::string("cannot check the run against its family's scaling: ") + e.what());
    return;
  }
  if (found.empty()) return;
  const auto j = io::to_json(found);
  origin.departures = j.dump();
  summary["departures"] = j;
  const auto family = run.provenance.value("family", nlohmann::json());
  std::string text = params_file + " departs from the scaling of its family" +
                     (family.is_string() ? " " + family.get<std::string>() : "") + ":";
  for (std::size_t i = 0; i < found.size(); ++i)
    text += (i ? ", " : " ") + found[i].key + " = " + found[i].value.dump() +
            " (the scaling gives " + found[i].scaled.dump() + ")";
  log.line(text + "; running it as written");
}

// The stdout summary of a finished run: event counts, speed and the energy balance.
nlohmann::json run_summary(core::Simulation& sim, const std::string& out_file, double wall,
                           std::int64_t events0) {
  const auto& c = sim.engine().counts();
  const auto& rec = sim.record();
  return {{"out", out_file},
          {"events", c.total()},
          {"collisions_pair", c.pair},
          {"collisions_floor", c.floor},
          {"cell_crossings", c.cell},
          {"stale_events", c.stale},
          {"wall_s", wall},
          {"events_per_s", static_cast<double>(c.total() - events0) / wall},
          {"engine_bytes_per_particle", sim.engine().bytes_per_particle()},
          {"pair_tests", sim.engine().work().pair_tests},
          {"pair_roots", sim.engine().work().roots},
          {"predictions", sim.engine().work().predictions},
          {"t_end", rec.t_end},
          {"energy_balance_rel_err", rec.energy_balance_rel_err}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"simulate: event-driven hard-sphere run of one RUN.json"};
  std::string params_file, out_file;
  bool resume = false, extend = false, validate = false, quiet = false;
  double checkpoint_every = 120, t_meas = 0;
  app.add_option("--params", params_file, "RUN.json written by scale (or by hand)")->required();
  app.add_option("--out", out_file, "output RUN.h5")->required();
  app.add_flag("--resume", resume, "continue from OUT.ckpt when it exists");
  app.add_flag("--extend", extend,
               "continue the finished OUT (from OUT.final) to the longer run.t_meas of --params");
  app.add_option("--t-meas", t_meas, "use this run.t_meas instead of the RUN.json's")
      ->check(CLI::PositiveNumber);
  app.add_flag("--validate", validate, "check overlaps and the floor at every event (slow)");
  app.add_flag("--quiet", quiet, "no progress on stderr");
  app.add_option("--checkpoint-every", checkpoint_every, "seconds of wall time between checkpoints")
      ->check(CLI::PositiveNumber);
  return io::parse_and_run("simulate", app, argc, argv, [&] {
    const auto input = simulate::read_run_input(params_file, t_meas);
    const auto& run = input.run;
    io::require_writable_parent(out_file);
    const fs::path ckpt = out_file + ".ckpt", final_file = simulate::final_state_path(out_file);
    std::optional<simulate::DoneRun> done;
    if (extend) done = simulate::read_done_run(input, params_file, out_file);
    for (const auto& f : {fs::path(out_file), ckpt, final_file}) remove_dead_temporaries(f);
    nlohmann::json summary = {{"start_profile", ""}};
    core::RunOrigin origin = done ? done->record.origin : core::RunOrigin{};
    const auto make = simulation_maker(input, params_file, validate, extend, summary, origin);
    RunLog log(out_file);
    log.line("started from " + params_file + " (code " + io::code_version() + ")", !quiet);
    note_departures(run, params_file, log, summary, origin);
    auto sim = start_simulation(make, resume ? ckpt : fs::path(), log);
    if (done && sim->time() == 0) extend_simulation(*sim, *done, out_file, log);
    if (done) {
      origin.extended_from_t_meas = done->run.params.run.t_meas;
      origin.extended_from_code_version = done->record.code_version;
      summary["extended_from_t_meas"] = origin.extended_from_t_meas;
    }
    std::signal(SIGTERM, on_signal);
    std::signal(SIGINT, on_signal);

    const auto t0 = Clock::now();
    auto last_ckpt = t0, last_progress = t0;
    const std::int64_t events0 = sim->engine().counts().total();
    const double t_start = sim->time();  // > 0 after --resume or --extend
    core::Simulation::Hooks hooks;
    hooks.progress = [&](const core::Progress& p) {
      if (quiet || seconds_since(last_progress) < 1) return;
      last_progress = Clock::now();
      const double wall = seconds_since(t0);
      const double rate = static_cast<double>(p.events - events0) / wall;
      const double left = wall / std::max(1e-9, p.t - t_start) * (p.t_end - p.t);
      char text[160];
      std::snprintf(text, sizeof text, "t = %.1f / %.1f (%.1f%%), %.3g events/s, about %.0f s left",
                    p.t, p.t_end, 100 * p.t / p.t_end, rate, left);
      log.line(text);
    };
    hooks.checkpoint_due = [&] {
      return g_signal != 0 || seconds_since(last_ckpt) >= checkpoint_every;
    };
    hooks.write_checkpoint = [&](const std::vector<char>& bytes) {
      io::write_bytes_atomic(ckpt, bytes);
      last_ckpt = Clock::now();
    };
    hooks.stop_requested = [&] { return g_signal != 0; };
    if (!sim->run(hooks)) {
      log.line("stopped by signal " + std::to_string(g_signal) +
               " at t = " + core::number_text(sim->time(), 6) + "; checkpoint in " + ckpt.string() +
               ", rerun with --resume" + (extend ? " --extend" : ""));
      return 1;
    }
    const double wall = seconds_since(t0);
    auto& rec = sim->record();
    rec.wall_s = wall;
    rec.code_version = io::code_version();
    io::write_run_xdmf(out_file, rec);  // first: RUN.h5, the make target, is the last written
    rec.origin = origin;
    // The final state is staged, RUN.h5 written, then the final state renamed into place: a
    // failed write leaves the previous pair (an extension's shorter run) as it was, and a crash
    // between the renames leaves a final state that --extend refuses as another run's. Two
    // processes of the same run (two makes at once) each stage their own.
    const fs::path staged = io::temporary_path(final_file);  // this process's own name
    io::write_bytes_atomic(staged, sim->final_state());
    try {
      io::write_run_h5(out_file, rec);
    } catch (const io::RunError&) {
      fs::remove(staged);
      throw;
    }
    io::commit_file(staged, final_file);
    fs::remove(ckpt);
    log.line("wrote " + out_file + " at t = " + core::number_text(sim->time(), 6) + " after " +
                 core::number_text(wall, 4) + " s, " +
                 std::to_string(sim->engine().counts().total() - events0) + " events",
             !quiet);

    summary.update(run_summary(*sim, out_file, wall, events0));
    if (run.params.scene == core::Scene::box) add_box_summary(*sim, summary);
    std::cout << summary.dump() << "\n";
    return 0;
  });
}
