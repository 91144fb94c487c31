// The report's text of numbers and names, shared by the claims and the program that draws them.
#pragma once
#include <string>

namespace claims {

// A number (core::number_text, `digits` significant digits) with the report's words for
// non-finite values: "n/a" (NaN), "inf", "-inf".
std::string fmt(double x, int digits = 4);
// "x ± err", the error with two significant digits.
std::string pm(double x, double err, int digits = 4);
// A family's name as prose ("quasi_elastic" -> "quasi-elastic").
std::string family_label(const std::string& family);

}  // namespace claims
