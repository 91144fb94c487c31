// One run of a scene: the engine plus its schedule (docs/PHYSICS.md sections 3, 4 and 6).
//
// The schedule lives in the engine's caller slot: time-series samples every dt_ts, profile
// samples every dt_prof in the measurement window, snapshots at t = 0 and every dt_snap, and ticks
// every dt_tick. At a tick all particles are synchronised, local times re-based and every event
// predicted anew; blocks close and checkpoints are taken only at ticks, so a run restored from
// a checkpoint repeats the arithmetic of an uninterrupted run bit for bit. The end is a tick
// like the others: the state after it (final_state()) is where a run with a longer window would
// be at that tick, so extend() continues from it bit for bit.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/engine.h"
#include "core/initial_state.h"
#include "core/profile_sampler.h"
#include "core/run_params.h"
#include "core/run_record.h"

namespace core {

// Box-scene bookkeeping per tick of the measurement window (pressure and collision rate).
struct BoxTicks {
  std::vector<double> duration, virial, pairs, kinetic;  // virial: sum r_ij . dp_i in the tick
};

struct Progress {
  double t = 0, t_end = 0;
  std::int64_t events = 0;
};

class Simulation {
 public:
  // Throws std::invalid_argument when the schedule does not fit the tick grid. With `start`,
  // the initial state follows that profile (initial_state.h) instead of the lattice column.
  Simulation(const RunParams& params, std::string run_json, bool validate = false,
             const StartProfile* start = nullptr);
  // Starts from the given particles (initial_state_from: the final state of another run).
  Simulation(const RunParams& params, std::string run_json, std::vector<Particle> initial,
             bool validate = false);

  struct Hooks {
    std::function<void(const Progress&)> progress;  // called at every tick
    // Asked at every checkpoint opportunity; true means "write one now".
    std::function<bool()> checkpoint_due;
    std::function<void(const std::vector<char>&)> write_checkpoint;
    // Asked after a checkpoint was written; true ends run() early (e.g. on SIGTERM).
    std::function<bool()> stop_requested;
  };
  // Runs to the end (returns true) or until stop_requested after a checkpoint (false).
  bool run(const Hooks& hooks);

  std::vector<char> checkpoint() const;
  // Restores a checkpoint of a run with the same RUN.json; throws std::runtime_error if the
  // buffer is from another run or damaged.
  void restore(const std::vector<char>& bytes);
  // After run() has returned true: the state after the last tick without the record (that is
  // the RUN.h5), all a longer run needs besides the record to go on from there.
  std::vector<char> final_state() const;
  // Continues a finished run: `final_state` is the final_state() of the run `done_record` (read
  // back from its RUN.h5; parameters `done`), and this run's parameters differ from it only in a
  // longer run.t_meas. Afterwards run() gives what this run gives from the start, bit for bit.
  // Throws std::invalid_argument when the done window cannot be continued exactly (its last
  // profile block is partial) and std::runtime_error when the buffer is not that run's state.
  void extend(const std::vector<char>& final_state, const RunRecord& done_record,
              const RunParams& done);

  const RunRecord& record() const { return record_; }
  RunRecord& record() { return record_; }
  const Engine& engine() const { return *engine_; }
  const BoxTicks& box_ticks() const { return box_; }
  double energy_balance_error() const;  // |K + U - E0 - (W - D)| / scale, see .cpp
  double time() const { return static_cast<double>(tick_) * dt_tick_ + engine_->now(); }

 private:
  void tick(const Hooks& hooks, bool& stop);
  void new_epoch(double t);                  // synchronise at the tick, re-base, predict anew
  bool snapshot_at(long k, double t) const;  // snapshot k is due at the tick at time t
  std::vector<char> write_state(std::uint64_t magic, bool with_record) const;
  void read_state(const std::vector<char>& bytes, std::uint64_t magic, const std::string& run_json);
  void sample_series(double t);
  void sample_profile(double t);
  void take_snapshot(double t);
  void synced_state(double t_local);  // fills pos_, vel_
  double kinetic(double t_local) const;
  double potential(double t_local) const;
  void fill_record_attributes();
  void attach_measurement();
  template <class Archive>
  void state_fields(Archive& ar, std::vector<Particle>& particles, Engine::Accumulators& acc);
  template <class Archive>
  void record_fields(Archive& ar);

  RunParams prm_;
  std::unique_ptr<Engine> engine_;
  std::unique_ptr<ProfileSampler> sampler_;
  RunRecord record_;
  BoxTicks box_;
  double dt_tick_ = 1;
  long tick_ = 0;  // ticks done: the epoch (local time 0) is tick_ * dt_tick
  long eq_ticks_ = 0, end_ticks_ = 0, block_ticks_ = 1;
  long k_ts_ = 0, k_prof_ = 0, k_snap_ = 1;
  long n_ts_ = 0, n_prof_ = 0;
  long block_start_tick_ = 0;
  bool validate_ = false;
  double e0_ = 0;
  double box_virial0_ = 0;
  std::int64_t box_pairs0_ = 0;
  std::vector<double> pos_, vel_;
  bool finished_ = false;
};

}  // namespace core
