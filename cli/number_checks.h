/// @file number_checks.h
/// @brief Option checks for numbers with a bound on one side: CLI11's PositiveNumber and
/// NonNegativeNumber print the other side as DBL_MAX, a 309-digit number, and let NaN through.
/// These name the value and the bound only, and refuse NaN and infinity:
///   "--film-blur-px: -1 is not a finite number >= 0"
#pragma once

#include <cmath>
#include <string>

#include <CLI/CLI.hpp>

namespace rivulet::cli {

/// Finite and > 0 (`positive`) or >= 0.
inline CLI::Validator finite_number_from_zero(bool positive) {
  const std::string bound = positive ? "> 0" : ">= 0";
  return CLI::Validator(
      [positive, bound](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) ||
            (positive ? !(value > 0) : !(value >= 0))) {
          return text + " is not a finite number " + bound;
        }
        return "";
      },
      positive ? "POSITIVE" : "NONNEGATIVE");  // CLI11's names, so --help reads as before
}

inline CLI::Validator positive_number() {
  return finite_number_from_zero(true);
}
inline CLI::Validator non_negative_number() {
  return finite_number_from_zero(false);
}

}  // namespace rivulet::cli
