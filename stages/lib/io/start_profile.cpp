#include "io/start_profile.h"

#include <filesystem>

#include "io/errors.h"
#include "io/fields_h5.h"

namespace io {

std::string start_profile_path(const RunFile& run, const std::string& run_file) {
  const std::filesystem::path p(run.start_profile);
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(run_file).parent_path() / p).lexically_normal().string();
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
