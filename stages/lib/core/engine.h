// The event-driven engine for smooth inelastic hard spheres (docs/PHYSICS.md section 3).
//
// Composed per scene from the parts it uses: gravity (parabolic flight along -z), periodic x and
// y (and z in the box), a floor (the exact sinusoidal floor, or the thermal floor: a plane at
// rest that re-emits every particle touching it from the wall Maxwellian of T_w), pair
// collisions through a cell grid, the TC model. Lazy updates: each particle keeps the time of
// its stored state.
//
// The thermal floor's random numbers are keyed, not streamed (core::KeyedRng): a re-emission
// draws from (seed, particle id, the particle's collision counter before it), all of which the
// state holds, so a resumed run draws what the uninterrupted one did, with no generator state in
// a checkpoint, and the order in which events are processed does not matter.
//
// Events. Each particle keeps its next cell crossing, its next floor contact and the two
// earliest pair collisions found with its candidates; the earliest of these is its key in an
// indexed heap. A pair entry carries the partner's collision counter, so an entry made stale
// by the partner's later collision is dropped in O(1) and the next entry takes its place: only
// when both are gone is the particle predicted anew. A cell crossing changes no velocity, so
// the pair entries stay valid across it and only the 9 newly adjacent cells are searched.
// Slot N of the heap belongs to the caller (sampling, ticks): run_until(t) processes events
// until that slot is due.
//
// Memory. Particle state is kept in arrays of "slots" that are sorted by
// cell at every predict_all (by cell, then by particle id, so the order is a function of the
// state alone and a restored checkpoint sorts exactly as the uninterrupted run did); a cell's
// particles are then neighbours in memory. The public interface speaks of particle ids (the
// input order) only.
//
// Times here are local: the caller re-bases them at every tick (rebase) so they stay small.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/cell_grid.h"
#include "core/event_queue.h"
#include "core/floor.h"
#include "core/vec3.h"

namespace core {

class ProfileSampler;

struct EngineConfig {
  double d = 1;       // diameter
  double mass = 1;    // particle mass
  double r = 1;       // pair restitution
  double r_wall = 1;  // floor restitution
  double t_c = 0;     // TC model
  double g = 0;       // gravity along -z
  Vec3 box{1, 1, 1};  // periodic lengths in x, y (and z when periodic_z)
  bool periodic_z = false;
  bool pairs = true;  // pair collisions (off in the ball scene)
  bool has_floor = false;
  FloorKind floor_kind = FloorKind::vibrating;
  double floor_A = 0, floor_omega = 0, floor_phase = 0;  // vibrating
  bool flat_floor = false;  // Floor's flat approximation (the speed-error study)
  double floor_T = 0;       // thermal: the wall temperature T_w = kT/m [g d_1]
  std::uint64_t seed = 0;   // thermal: the run's seed, the key of its re-emissions
  double z_top = 0;         // top of the cell grid (leidenfrost); cells above are open-ended
};

// One particle's state as the engine's callers see it (initial states, checkpoints, tests).
struct Particle {
  Vec3 r, v;                  // state at local time t
  double t = 0;               // time of the stored state (lazy update)
  double t_last = -1e300;     // time of the last collision (TC model)
  std::uint32_t counter = 0;  // number of velocity changes, for stale-event detection
  int cell = 0;
  // Periodic images: net wraps across each periodic face (+1 leaving through the upper face),
  // so that r + image * box is the unwrapped position. Bookkeeping only, never read by the
  // dynamics; 0 along an axis that is not periodic.
  std::array<std::int32_t, 3> image{};
};

enum class EventKind : std::uint8_t { none, pair, cell, floor };
const char* event_kind_name(EventKind kind);

// A particle's scheduled event as the callers see it (partner as a particle id).
struct Event {
  double t = kNever;
  int partner = -1;
  std::uint32_t partner_counter = 0;
  EventKind kind = EventKind::none;
  std::int8_t axis = 0, side = 0;  // cell crossings
};

struct EventCounts {
  std::int64_t pair = 0, floor = 0, cell = 0, stale = 0, elastic_tc = 0;
  std::int64_t total() const { return pair + floor + cell + stale; }
};

// What the engine did, for the benchmark (not part of the state: a resumed run counts anew).
struct WorkCounts {
  std::int64_t pair_tests = 0;     // candidate partners tested
  std::int64_t roots = 0;          // candidates that passed the cheap rejection
  std::int64_t predictions = 0;    // full predictions (after a velocity change, at ticks)
  std::int64_t face_searches = 0;  // searches of the 9 new cells after a crossing
};

// Compensated (Neumaier) sum: cumulative energies stay exact to round-off over 1e9 terms.
struct CompensatedSum {
  double sum = 0, c = 0;
  void add(double x) {
    const double t = sum + x;
    c += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  double value() const { return sum + c; }
};

class Engine {
 public:
  Engine(const EngineConfig& config, const std::vector<Particle>& particles);

  int size() const { return static_cast<int>(id_.size()); }
  double now() const { return now_; }
  const EngineConfig& config() const { return cfg_; }
  const Floor& floor() const { return floor_; }

  // Processes events until the caller's slot (time t_sys) is the earliest; then now() = t_sys.
  void run_until(double t_sys);

  // Processes the single earliest event (for tests and debugging); returns its particle id,
  // or -1 when the earliest entry is the caller's slot.
  int step();
  // The particle id whose event is the earliest, or size() for the caller's slot.
  int top() const;
  // Puts the caller's slot at local time t_sys without processing anything, so that step()
  // can walk the events before it (the slot starts at time 0, where step() would stop at once).
  void schedule_caller(double t_sys) { queue_.update(size(), t_sys); }

  // Free flight of every particle to local time t (t >= every event processed so far).
  void synchronise(double t);
  // Shifts all local times by -shift (after synchronise(shift)) and sets the floor's epoch.
  void rebase(double shift, double t_epoch);
  // Sorts the slots by cell, rebuilds the cell lists and predicts every event anew, none
  // beyond t_limit.
  void predict_all(double t_limit);

  Vec3 position_at(int id, double t) const;
  Vec3 velocity_at(int id, double t) const;
  const std::array<std::int32_t, 3>& image(int id) const { return image_[slot_[id]]; }
  Particle particle(int id) const;
  std::vector<Particle> particles() const;  // in id order

  double dissipated() const { return dissipated_.value(); }  // D: lost in pair collisions
  double floor_work() const { return floor_work_.value(); }  // W: net work of the floor
  double virial() const { return virial_.value(); }          // sum of r_ij . dp_i (box pressure)
  const EventCounts& counts() const { return counts_; }
  const WorkCounts& work() const { return work_; }

  // Compensated sums and counts are part of the state (checkpoints restore them).
  struct Accumulators {
    CompensatedSum dissipated, floor_work, virial;
    EventCounts counts;
  };
  Accumulators accumulators() const { return {dissipated_, floor_work_, virial_, counts_}; }
  void set_accumulators(const Accumulators& a);

  void set_sampler(ProfileSampler* sampler) { sampler_ = sampler; }
  // With validation on, every event checks its particles: no overlap beyond 1e-10 d, none below
  // the floor; a violation throws std::logic_error.
  void set_validation(bool on) { validate_ = on; }
  // Checks every particle against its neighbours and the floor at local time t; "" when valid.
  std::string validate_all(double t) const;

  Event event(int id) const;
  // Bytes of engine state per particle (arrays, events, heap, cell lists), for the benchmark.
  double bytes_per_particle() const;

 private:
  // A pair entry: collision with the particle in slot `partner` at time t, valid while that
  // particle's counter is still `counter`.
  struct PairEntry {
    double t = kNever;
    int partner = -1;
    std::uint32_t counter = 0;
  };
  static constexpr int kPairEntries = 2;

  void process(int k);
  void process_pair(int k);
  void process_cell(int k);
  void process_floor(int k);
  void process_thermal_floor(int k);
  void advance(int k, double t);
  void predict(int k);                                  // everything anew (after a velocity change)
  void predict_crossing(int k);                         // t_cell_, axis_, side_
  void predict_floor(int k);                            // t_floor_, bounded by the crossing
  void gather(int cell, int face_axis, int face_side);  // fills cand_
  void take_cell_slow(int cell, std::uint8_t code);     // appends a cell beyond its block
  void search(int k);                                   // pair entries with the gathered cand_
  template <bool Gravity, bool Shifted>
  void search_candidates(int k);
  template <bool Gravity, bool Shifted>
  int first_pass(int k, double horizon);  // the candidates past the cheap rejection
  void schedule(int k) { queue_.update(k, next_time(k)); }
  double next_time(int k) const;
  EventKind next_kind(int k) const;
  double pair_bound(int k) const;
  double floor_time(int k) const { return cfg_.has_floor ? t_floor_[k] : kNever; }
  void sort_slots();
  Vec3 position(int k) const { return {s_[k].x, s_[k].y, s_[k].z}; }
  Vec3 velocity(int k) const { return {s_[k].vx, s_[k].vy, s_[k].vz}; }
  Vec3 position_of_slot(int k, double t) const;
  Vec3 separation(const Vec3& a, const Vec3& b) const;  // minimum image of a - b
  void check_slot(int k) const;
  template <class F>
  void for_each_neighbour(int k, F&& f) const;  // f(slot j, shift of j's image)

  EngineConfig cfg_;
  Floor floor_;
  CellGrid grid_;
  EventQueue queue_;
  double now_ = 0;
  double t_limit_ = kNever;
  double sigma2_ = 1;

  // Slot arrays: state. What a pair test reads of a candidate is one 64-byte record (one
  // cache line), and the slots of a cell follow one another after each sort.
  struct alignas(64) SlotState {
    double x = 0, y = 0, z = 0, vx = 0, vy = 0, vz = 0, t = 0;
    std::uint32_t counter = 0;
    int cell = 0;
  };
  std::vector<SlotState> s_;
  // The first pass of a search, a few candidates at a time (engine.cpp).
  static constexpr int kLanes = 4;
  struct Lanes {
    using Vec = double __attribute__((vector_size(kLanes * sizeof(double))));
    struct Probe {
      SlotState a;  // the searching slot, at `now`
      double now, g, sigma2, horizon;
    };
    // Where the candidates that pass go: their index and b, c, v2 (first_pass in engine.cpp).
    struct Passed {
      int* m;
      double *b, *c, *v2;
    };
    template <bool Gravity, bool Shifted>
    static int pass(const Probe& p, const SlotState* st, const int* slot, const std::uint8_t* code,
                    const double* shift4, int n, Passed out);  // shift4: image_shifts4
  };
  std::vector<double> t_last_;  // with the TC model only (t_c > 0)
  // Particle::image per slot: written only when a crossing wraps (process_cell) or a tick
  // reduces a coordinate (rebase), outside the 64-byte records the searches read.
  std::vector<std::array<std::int32_t, 3>> image_;
  std::vector<int> id_;    // id_[k]: the particle in slot k
  std::vector<int> slot_;  // slot_[id]: the slot of particle id
  // Slot arrays: events.
  std::vector<double> t_cell_, t_floor_;  // t_floor_ with a floor only
  std::vector<std::int8_t> axis_, side_;
  std::vector<PairEntry> pairs_;         // kPairEntries per slot, sorted by time
  std::vector<std::uint8_t> truncated_;  // the slot's list has been full (see pair_bound)
  // Scratch of one search: the candidates' slots and the codes of their image shifts; those
  // past the first pass with their invariants.
  struct Candidates {
    std::vector<int> slot, pass;
    std::vector<std::uint8_t> code;
    std::vector<double> b, c, v2;
    void resize_results() {
      pass.resize(slot.size());
      b.resize(slot.size());
      c.resize(slot.size());
      v2.resize(slot.size());
    }
    int n = 0;
    bool shifted = true;  // false: every candidate unshifted, codes not written
  } cand_;

  CompensatedSum dissipated_, floor_work_, virial_;
  EventCounts counts_;
  WorkCounts work_;
  ProfileSampler* sampler_ = nullptr;
  bool validate_ = false;
};

}  // namespace core
