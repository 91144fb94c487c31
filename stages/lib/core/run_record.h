// Everything one simulation records, in memory; io/run_h5 writes it as RUN.h5 (H5MD layout,
// see ARCHITECTURE.md) and reads it back. Units as in docs/PHYSICS.md section 1.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace core {

// Observables sampled every dt_ts over the whole run (equilibration included; t_eq says where
// the measurement window starts). All vectors have the same length.
struct TimeSeries {
  std::vector<double> time;
  std::vector<std::int64_t> step;         // events processed before the sample
  std::vector<double> z_cm;               // (1/N) sum z_i
  std::vector<double> kinetic_energy;     // K = sum m v^2 / 2
  std::vector<double> potential_energy;   // U = sum m g z
  std::vector<double> dissipated_energy;  // D(t): cumulative loss in pair collisions
  std::vector<double> floor_work;         // W(t): cumulative net work of the floor
  std::vector<double> floor_z;            // z_w(t)
};

// A full configuration: positions, velocities and periodic images, N x 3, row-major (x, y, z
// per particle). position + image * (box edges) is the unwrapped position, continuous in time
// (H5MD's image element); image is 0 along an axis that is not periodic, and empty for a record
// made without images (io::write_run_h5 then writes no image element).
struct Snapshot {
  double time = 0;
  std::int64_t step = 0;
  std::vector<double> position;  // x in [0, l), y in [0, l), z above the floor
  std::vector<double> velocity;
  std::vector<std::int32_t> image;
};

// Profile sums over the measurement window, stored per block of dt_block
// (docs/PHYSICS.md section 4). Slab k covers [z_lo + k dz, z_lo + (k+1) dz),
// k = 0 .. n_slabs-1. Every [block][slab] array is row-major with n_blocks * n_slabs entries
// (volume_v: n_blocks * n_slabs * 3).
// The sums run over the samples of the block (one sample every dt_prof) and over particles:
//   volume        sum V_i(slab)                 exact sphere-slab volume (spherical caps)
//   volume_v      sum V_i(slab) v_i             (3 components)
//   volume_v2     sum V_i(slab) |v_i|^2
//   centre_mass   sum m_i over particles whose centre lies in the slab
//   kinetic_flux  sum m_i v_z,i^2 over particles whose centre lies in the slab
// and over pair collisions during the block (not per sample):
//   collision_flux  sum of the z-impulse carried upward across the slab's lower edge
//                   (the impulse J_z given to the upper partner, for every edge between the
//                   two centres); divided by block_duration it is the collisional flux.
struct ProfileBlocks {
  double z_lo = 0;
  double dz = 0;
  int n_slabs = 0;
  std::vector<double> block_t0;        // start time of each block
  std::vector<double> block_duration;  // length of each block
  std::vector<std::int64_t> block_samples;
  std::vector<double> volume, volume_v, volume_v2, centre_mass, kinetic_flux, collision_flux;
  std::int64_t samples_above_top = 0;  // particle samples with centre above the last slab
  int n_blocks() const { return static_cast<int>(block_t0.size()); }
};

// Where a run came from besides its RUN.json (RUN.h5 root attributes, written when set): the
// run whose final state it started from (RUN.json start_from), and the window it was continued
// from (simulate --extend).
struct RunOrigin {
  std::string start_from;  // that RUN.h5, as the RUN.json names it (resolved)
  std::string start_from_run_json, start_from_code_version;
  double start_from_t_end = 0;
  double extended_from_t_meas = 0;  // > 0 when continued from that window
  std::string extended_from_code_version;
  // The RUN.json's departures from its family's scaling, as JSON {"system.N": {"value": 151,
  // "scaled": 150}, ...} (io::scaling_departures); empty when it has none.
  std::string departures;
};

struct RunRecord {
  std::string run_json;  // the full RUN.json the run was started from
  std::uint64_t seed = 0;
  std::string code_version;
  std::string scene;  // "leidenfrost", "box", "ball"
  double d = 1, l = 0, L = 0, z_top = 0, mass = 1, g = 1;
  std::int64_t N = 0;
  double t_eq = 0, t_meas = 0, t_end = 0;
  double wall_s = 0;
  double energy_balance_rel_err = 0;
  std::map<std::string, std::int64_t> events;  // counts by kind: "pair", "floor", "cell", ...
  std::int64_t event_count(const std::string& kind) const {
    const auto it = events.find(kind);
    return it == events.end() ? 0 : it->second;
  }
  std::int64_t event_total() const {
    std::int64_t n = 0;
    for (const auto& [kind, count] : events) n += count;
    return n;
  }
  RunOrigin origin;
  TimeSeries series;
  // The initial state (t = 0) first, then every dt_snap, and the final state last.
  std::vector<Snapshot> snapshots;
  ProfileBlocks profiles;  // empty outside the leidenfrost scene
};

}  // namespace core
