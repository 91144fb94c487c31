#include "io/start_profile.h"

#include <cmath>
#include <filesystem>

#include "io/errors.h"
#include "io/h5_file.h"

namespace io {

std::string start_profile_path(const RunFile& run, const std::string& run_file) {
  const std::filesystem::path p(run.start_profile);
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(run_file).parent_path() / p).lexically_normal().string();
}

core::StartProfile read_start_profile(const std::string& fields_file, const std::string& run_file) {
  const auto where = run_file + ": key start.profile: " + fields_file;
  if (!std::filesystem::exists(fields_file))
    throw InputError(where + ": no such file (run the S_d it names first)");
  const H5Reader h5(fields_file);
  core::StartProfile p;
  p.z = h5.doubles("profiles/z");
  p.phi = h5.doubles("profiles/phi");
  p.T = h5.doubles("profiles/T");
  if (p.z.size() < 2 || p.phi.size() != p.z.size() || p.T.size() != p.z.size())
    throw InputError(where + ": datasets profiles/z, phi and T must have one equal length >= 2");
  const double dz = p.z[1] - p.z[0];
  for (std::size_t j = 1; j < p.z.size(); ++j)
    if (!(std::abs(p.z[j] - p.z[j - 1] - dz) <= 1e-9 * std::max(1.0, std::abs(p.z[j]))))
      throw InputError(where + ": dataset profiles/z must be evenly spaced");
  for (std::size_t j = 0; j < p.z.size(); ++j)
    if (!std::isfinite(p.phi[j]) || p.phi[j] < 0 || p.phi[j] > core::kMaxSlabPhi ||
        !std::isfinite(p.T[j]) || p.T[j] < 0)
      throw InputError(where + ": profiles/phi and T at slab " + std::to_string(j) +
                       " must be finite with phi in [0, 0.9069] (one hexagonal layer) and T >= 0");
  double sum = 0;
  for (double x : p.phi) sum += x;
  if (!(sum > 0)) throw InputError(where + ": dataset profiles/phi holds no particles");
  return p;
}

}  // namespace io
