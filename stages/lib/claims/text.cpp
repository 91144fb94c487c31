#include "claims/text.h"

#include <cmath>

#include "core/number_text.h"

namespace claims {

std::string fmt(double x, int digits) {
  if (!std::isfinite(x)) return std::isnan(x) ? "n/a" : (x > 0 ? "inf" : "-inf");
  return core::number_text(x, digits);
}

std::string pm(double x, double err, int digits) {
  return fmt(x, digits) + " ± " + fmt(err, 2);
}

std::string family_label(const std::string& family) {
  return family == "quasi_elastic" ? "quasi-elastic" : family;
}

}  // namespace claims
