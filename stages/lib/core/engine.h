// The event-driven engine for smooth inelastic hard spheres (docs/PHYSICS.md section 3).
//
// Composed per scene from the parts it uses: gravity (parabolic flight along -z), periodic x and
// y (and z in the box), the exact sinusoidal floor, pair collisions through neighbour lists, the
// TC model. Lazy updates: each particle keeps the time of its stored state.
//
// Neighbour lists. Each particle owns a shell, a ball of radius rho (EngineConfig::shell)
// centred where it was when its list was made; its list holds every particle whose shell centre
// is less than d + 2 rho from its own, so that the two spheres can touch only if both are in
// their lists while both stay inside their shells (NeighbourLists). A particle's collisions are
// searched among its list partners only, and it makes a new list when it leaves its shell (the
// exit event): the cell grid files the shell centres, in cells of width at least d + 2 rho, so
// the new partners are in the 27 cells around the new centre.
//
// Events. Each particle keeps its shell exit, its next floor contact and the two earliest pair
// collisions found with its partners; the earliest of these is its key in an indexed heap. A
// pair entry carries the partner's collision counter, so an entry made stale by the partner's
// later collision is dropped in O(1) and the next entry takes its place: only when both are
// gone is the particle predicted anew. An exit changes no velocity, so the pair entries stay
// valid across it and only the partners new to the list are searched.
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
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/cell_grid.h"
#include "core/event_queue.h"
#include "core/floor.h"
#include "core/neighbour_lists.h"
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
  double floor_A = 0, floor_omega = 0, floor_phase = 0;
  bool flat_floor = false;  // Floor's flat approximation (the speed-error study)
  double z_top = 0;         // top of the cell grid (leidenfrost); cells above are open-ended
  // Radius of the neighbour-list shells in diameters; smaller where the periodic box is too
  // narrow for 3 cells of width d + 2 rho (docs/SPEED.md: how it was chosen).
  double shell = 1.0 / 3;
};

// One particle's state as the engine's callers see it (initial states, checkpoints, tests).
struct Particle {
  Vec3 r, v;                  // state at local time t
  double t = 0;               // time of the stored state (lazy update)
  double t_last = -1e300;     // time of the last collision (TC model)
  std::uint32_t counter = 0;  // number of velocity changes, for stale-event detection
  int cell = 0;               // the cell of its shell's centre
};

enum class EventKind : std::uint8_t { none, pair, exit, floor };
const char* event_kind_name(EventKind kind);

// A particle's scheduled event as the callers see it (partner as a particle id).
struct Event {
  double t = kNever;
  int partner = -1;
  std::uint32_t partner_counter = 0;
  EventKind kind = EventKind::none;
};

struct EventCounts {
  std::int64_t pair = 0, floor = 0, exit = 0, stale = 0, elastic_tc = 0;
  std::int64_t total() const { return pair + floor + exit + stale; }
};

// What the engine did, for the benchmark (not part of the state: a resumed run counts anew).
struct WorkCounts {
  std::int64_t pair_tests = 0;    // candidate partners tested
  std::int64_t roots = 0;         // candidates that passed the cheap rejection
  std::int64_t predictions = 0;   // full predictions (after a velocity change, at ticks)
  std::int64_t list_tests = 0;    // shell centres tested while making lists
  std::int64_t list_entries = 0;  // list sizes summed over the full predictions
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
  // Bytes of engine state per particle (arrays, events, heap, cells, lists), for the benchmark.
  double bytes_per_particle() const;
  double shell() const { return rho_; }  // the shell radius in use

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
  void process_exit(int k);
  void process_floor(int k);
  void advance(int k, double t);
  void predict(int k);                               // everything anew (after a velocity change)
  void predict_exit(int k);                          // t_exit_
  void predict_floor(int k);                         // t_floor_, bounded by the exit
  void wrap_into_box(int k);                         // the periodic image inside the box
  void make_list(int k);                             // new shell, its partners found
  void build_all_lists();                            // every list from scratch (predict_all)
  void gather(int cell);                             // fills cand_ from the 27 cells
  void take_cell_slow(int cell, std::uint8_t code);  // appends a cell beyond its block
  bool shells_meet(int k, int j, std::uint8_t code) const;
  void search(int k);  // pair entries with k's list partners
  template <bool Gravity>
  void search_candidates(int k);
  template <bool Gravity, bool Shifted>
  int first_pass(int k, double horizon);  // the candidates past the cheap rejection
  int near_centre(int k);                 // the gathered candidates within reach of k's shell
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
  std::string check_list(int k) const;  // "" when k's list is that of its shell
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
  // A shell centre, padded to 4 doubles for loads of whole vectors.
  struct alignas(32) Centre {
    double x = 0, y = 0, z = 0, pad = 0;
    Vec3 r() const { return {x, y, z}; }
  };
  // The first pass of a search and the shell test of a new list, a few candidates at a time
  // (engine.cpp).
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
    // List entries 0..n-1 (slot << 5 | code), those from n up to the lane group's end read
    // as `pad` (the searching slot itself, unshifted: it never passes); shift4: 4 doubles per
    // code (CellGrid::image_shifts4), read only when Shifted.
    template <bool Gravity, bool Shifted>
    static int pass(const Probe& p, const SlotState* st, const std::uint32_t* entry, int n,
                    std::uint32_t pad, const double* shift4, Passed out);
    // The indices of the gathered candidates (slot[m], image code[m]) whose shell centre is
    // less than sqrt(reach2) from c; slot and code are padded to the lane group's end.
    template <bool Shifted>
    static int near(const Centre& c, const Centre* centre, const int* slot,
                    const std::uint8_t* code, const double* shift4, int n, double reach2,
                    int* out);
  };
  std::vector<double> t_last_;  // with the TC model only (t_c > 0)
  std::vector<int> id_;         // id_[k]: the particle in slot k
  std::vector<int> slot_;       // slot_[id]: the slot of particle id
  // Slot arrays: events.
  std::vector<double> t_exit_, t_floor_;  // t_floor_ with a floor only
  // Neighbour lists: the shell centres and the lists; the old list while a list is remade.
  std::vector<Centre> centre_;
  NeighbourLists lists_;
  std::vector<std::uint32_t> old_;
  double rho_ = 0.25;       // shell radius
  double rho_test_ = 0.25;  // the radius the list test uses: rho and a margin for round-off
  double reach2_ = 2.25;    // (d + 2 rho_test)^2
  std::vector<PairEntry> pairs_;         // kPairEntries per slot, sorted by time
  std::vector<std::uint8_t> truncated_;  // the slot's list has been full (see pair_bound)
  // Scratch: the candidates of a new list, their slots and the codes of their image shifts;
  // the list partners past the first pass of a search, with their invariants.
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
