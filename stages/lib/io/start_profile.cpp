#include "io/start_profile.h"

#include <filesystem>

#include "core/number_text.h"
#include "io/errors.h"
#include "io/fields_h5.h"
#include "io/run_h5.h"

namespace io {

namespace {

// `name` as written in run_file: relative to its folder unless absolute.
std::string beside(const std::string& run_file, const std::string& name) {
  const std::filesystem::path p(name);
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(run_file).parent_path() / p).lexically_normal().string();
}

// The particles and the box must be the source's: the key of the first one that differs.
void require_same_particles(const RunFile& run, const StartRun& s, const std::string& run_file) {
  const auto& p = run.params;
  const auto& r = s.record;
  auto differs = [&](const std::string& key, const std::string& mine, const std::string& theirs) {
    throw InputError(run_file + ": key " + key + ": " + mine + " differs from " + theirs + " of " +
                     s.file +
                     " (start_from keeps the particles and the box: scene, system.N, system.d, "
                     "system.l or system.L and run.z_top must be those of the run started from)");
  };
  if (r.scene != core::scene_name(p.scene)) differs("scene", core::scene_name(p.scene), r.scene);
  if (r.N != p.system.N) differs("system.N", std::to_string(p.system.N), std::to_string(r.N));
  if (r.d != p.system.d)
    differs("system.d", core::number_text(p.system.d, 12), core::number_text(r.d, 12));
  if (p.scene == core::Scene::box) {
    if (r.L != p.system.L)
      differs("system.L", core::number_text(p.system.L, 12), core::number_text(r.L, 12));
    return;
  }
  if (r.l != p.system.l)
    differs("system.l", core::number_text(p.system.l, 12), core::number_text(r.l, 12));
  if (r.z_top != p.run.z_top)
    differs("run.z_top", core::number_text(p.run.z_top, 12), core::number_text(r.z_top, 12));
}

}  // namespace

std::string start_profile_path(const RunFile& run, const std::string& run_file) {
  return beside(run_file, run.start_profile);
}

StartRun read_start_run(const RunFile& run, const std::string& run_file) {
  StartRun s;
  s.file = beside(run_file, run.start_from);
  const auto where = run_file + ": key start_from: " + s.file + ": ";
  if (!std::filesystem::exists(s.file)) {
    if (std::filesystem::exists(s.file + ".ckpt"))
      throw InputError(where + "the run is not finished (only its checkpoint " + s.file +
                       ".ckpt exists: complete it with simulate --resume first)");
    throw InputError(where + "no such file (run it first)");
  }
  try {
    s.record = read_run_h5(s.file);
    s.source = run_file_of(s.record, s.file);
  } catch (const InputError& e) {
    throw InputError(run_file + ": key start_from: " + e.what());
  }
  if (s.record.snapshots.empty()) throw InputError(where + "holds no final state (no snapshot)");
  require_same_particles(run, s, run_file);
  return s;
}

core::StartProfile read_start_profile(const std::string& fields_file, const std::string& run_file) {
  const auto where = run_file + ": key start.profile: ";
  if (!std::filesystem::exists(fields_file))
    throw InputError(where + fields_file + ": no such file (run the S_d it names first)");
  core::FieldsRecord f;
  try {
    f = read_fields_h5(fields_file, FieldsParts::profiles);
  } catch (const InputError& e) {
    throw InputError(where + e.what());
  }
  core::StartProfile p;
  p.z = f.profiles.z;
  p.phi = f.profiles.phi.value;
  p.T = f.profiles.T.value;
  double sum = 0;
  for (double x : p.phi) sum += x;
  if (!(sum > 0))
    throw InputError(where + fields_file + ": dataset profiles/phi holds no particles");
  return p;
}

}  // namespace io
