// reliability_soak: a long-run stability check of the engine; not a ctest test.
//   reliability_soak --params RUN.json [--events 1e9] [--every 1e7] [--max-energy-error 1e-9]
// Runs the leidenfrost run of RUN.json (t_meas made long enough never to end first) until
// --events events, and every --every events (at the next tick, where every particle is
// synchronised) makes a validation pass: no pair closer than d - 1e-10 d, no particle below the
// floor by more than 1e-10 d (core::Engine::validate_all), and the relative energy balance
// error |K + U - E0 - (W - D)| / scale below --max-energy-error. One line per pass on stderr;
// one JSON summary line on stdout; exit 0 if every pass was clean, 1 otherwise, 2 on bad input.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/number_text.h"
#include "core/simulation.h"
#include "io/errors.h"
#include "io/params.h"

namespace {

double arg_number(int argc, char** argv, const std::string& name, double fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (argv[i] == name) {
      char* end = nullptr;
      const double v = std::strtod(argv[i + 1], &end);
      if (end == argv[i + 1] || *end != '\0' || !(v > 0))
        throw io::InputError(name + " " + argv[i + 1] + ": must be a positive number");
      return v;
    }
  return fallback;
}

std::string arg_string(int argc, char** argv, const std::string& name) {
  for (int i = 1; i + 1 < argc; ++i)
    if (argv[i] == name) return argv[i + 1];
  throw io::InputError(name + ": required");
}

}  // namespace

int main(int argc, char** argv) {
  return io::run_stage("reliability_soak", [&] {
    const std::string params = arg_string(argc, argv, "--params");
    const auto events = static_cast<std::int64_t>(arg_number(argc, argv, "--events", 1e9));
    const auto every = static_cast<std::int64_t>(arg_number(argc, argv, "--every", 1e7));
    const double max_err = arg_number(argc, argv, "--max-energy-error", 1e-9);
    auto run = io::read_run_file(params);
    if (run.params.scene != core::Scene::leidenfrost)
      throw io::InputError(params + ": key scene: the soak runs the leidenfrost scene");
    run.params.run.t_meas = 1e7;  // the event count ends the run
    run.params.run.dt_snap = 0;
    std::ifstream in(params);
    std::stringstream text;
    text << in.rdbuf();
    core::Simulation sim(run.params, text.str());

    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    std::int64_t next = every, passes = 0, failures = 0;
    double worst_energy = 0;
    std::string first_failure;
    bool done = false;
    core::Simulation::Hooks hooks;
    hooks.progress = [&](const core::Progress& p) {
      if (p.events < next) return;
      next = (p.events / every + 1) * every;
      const std::string err = sim.engine().validate_all(0);
      const double e = sim.energy_balance_error();
      worst_energy = std::max(worst_energy, e);
      ++passes;
      const bool bad = !err.empty() || !(e <= max_err);
      if (bad) {
        ++failures;
        if (first_failure.empty())
          first_failure = "events " + std::to_string(p.events) + ", t = " + std::to_string(p.t) +
                          ": " +
                          (err.empty() ? "energy balance error " + core::number_text(e, 3) : err);
      }
      const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
      std::fprintf(stderr,
                   "soak: pass %lld: %lld events, t = %.2f, energy error %.3g, %s, %.0f s\n",
                   static_cast<long long>(passes), static_cast<long long>(p.events), p.t, e,
                   bad ? "FAILED" : "ok", wall);
      if (p.events >= events) done = true;
    };
    // The run ends at the first checkpoint opportunity (a closed profile block) after `done`.
    hooks.checkpoint_due = [&] { return done; };
    hooks.write_checkpoint = [](const std::vector<char>&) {};
    hooks.stop_requested = [&] { return done; };
    sim.run(hooks);
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    const auto total = sim.engine().counts().total();
    nlohmann::json s = {{"params", params},
                        {"N", run.params.system.N},
                        {"d", run.params.system.d},
                        {"events", total},
                        {"t", sim.time()},
                        {"passes", passes},
                        {"failures", failures},
                        {"first_failure", first_failure},
                        {"max_energy_balance_rel_err", worst_energy},
                        {"wall_s", wall},
                        {"events_per_s", static_cast<double>(total) / wall}};
    std::cout << s.dump() << "\n";
    return failures == 0 && passes > 0 ? 0 : 1;
  });
}
