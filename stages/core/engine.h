// The event-driven engine for smooth inelastic hard spheres (SPEC section 3).
//
// Composed per scene from the parts it uses: gravity (parabolic flight along -z), periodic x and
// y (and z in the box), the exact sinusoidal floor, pair collisions through a cell list, the TC
// model. Lazy updates: each particle keeps the time of its stored state; each owns one event
// slot (its earliest pair collision, cell crossing or floor contact) in an indexed heap, and a
// pair event carries the partner's collision counter, so events made stale by the partner's
// later collisions are recognised in O(1) when they come up. Slot N belongs to the caller
// (sampling, ticks): run_until(t) processes events until that slot is due.
//
// Times here are local: the caller re-bases them at every tick (rebase) so they stay small.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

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
  double floor_A = 0, floor_omega = 0, floor_phase = 0;
  bool flat_floor = false;  // Floor's flat approximation (issue 7's speed-error study)
  double z_top = 0;         // top of the cell grid (leidenfrost); cells above are open-ended
};

struct Particle {
  Vec3 r, v;                  // state at local time t
  double t = 0;               // time of the stored state (lazy update)
  double t_last = -1e300;     // time of the last collision (TC model)
  std::uint32_t counter = 0;  // number of velocity changes, for stale-event detection
  int cell = 0;
};

enum class EventKind : std::uint8_t { none, pair, cell, floor };
const char* event_kind_name(EventKind kind);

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
  Engine(const EngineConfig& config, std::vector<Particle> particles);

  int size() const { return static_cast<int>(p_.size()); }
  double now() const { return now_; }
  const EngineConfig& config() const { return cfg_; }
  const Floor& floor() const { return floor_; }

  // Processes events until the caller's slot (time t_sys) is the earliest; then now() = t_sys.
  void run_until(double t_sys);

  // Processes the single earliest event (for tests and debugging); returns its slot, or -1
  // when the earliest entry is the caller's slot.
  int step();
  // Puts the caller's slot at local time t_sys without processing anything, so that step()
  // can walk the events before it (the slot starts at time 0, where step() would stop at once).
  void schedule_caller(double t_sys) { queue_.update(size(), t_sys); }

  // Free flight of every particle to local time t (t >= every event processed so far).
  void synchronise(double t);
  // Shifts all local times by -shift (after synchronise(shift)) and sets the floor's epoch.
  void rebase(double shift, double t_epoch);
  // Rebuilds the cell lists in index order and predicts every event anew, none beyond t_limit.
  void predict_all(double t_limit);

  Vec3 position_at(int i, double t) const;
  Vec3 velocity_at(int i, double t) const;
  const std::vector<Particle>& particles() const { return p_; }

  double dissipated() const { return dissipated_.value(); }  // D: lost in pair collisions
  double floor_work() const { return floor_work_.value(); }  // W: net work of the floor
  double virial() const { return virial_.value(); }          // sum of r_ij . dp_i (box pressure)
  const EventCounts& counts() const { return counts_; }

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

  const Event& event(int i) const { return ev_[i]; }
  const EventQueue& queue() const { return queue_; }

 private:
  void process(int i);
  void advance(int i, double t);
  void predict(int i);
  void move_cell(int i, int axis, int side);
  void insert_cell(int i, int cell);
  void remove_cell(int i);
  int cell_of(const Vec3& r) const;
  Vec3 separation(const Vec3& a, const Vec3& b) const;  // minimum image of a - b
  void check_particle(int i) const;
  template <class F>
  void for_each_neighbour(int i, F&& f) const;

  EngineConfig cfg_;
  std::vector<Particle> p_;
  std::vector<Event> ev_;
  EventQueue queue_;
  Floor floor_;
  double now_ = 0;
  double t_limit_ = kNever;
  double sigma2_ = 1;
  // Cell grid: n_[a] cells of width w_[a] along axis a; z starts at z0_ (leidenfrost).
  int n_[3] = {1, 1, 1};
  double w_[3] = {1, 1, 1};
  double z0_ = 0;
  std::vector<int> head_, next_, prev_;
  CompensatedSum dissipated_, floor_work_, virial_;
  EventCounts counts_;
  ProfileSampler* sampler_ = nullptr;
  bool validate_ = false;
};

}  // namespace core
