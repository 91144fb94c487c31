// Decimal text of a double, the one number formatter of every stage: error messages, CSV
// tables, provenance strings and the report. printf's "%.*g" with `digits` significant digits;
// the default 17 reads back bit for bit. Non-finite values print as printf prints them ("nan",
// "-nan", "inf", "-inf"). (A std::ostream with precision(digits) prints the same text.)
#pragma once
#include <cstdio>
#include <string>

namespace core {

inline std::string number_text(double x, int digits = 17) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", digits, x);
  return b;
}

}  // namespace core
