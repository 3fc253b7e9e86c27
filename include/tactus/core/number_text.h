#pragma once
/// @file
/// A double as text that reads back to the same double (17 significant digits,
/// printf's %.17g): for command lines a program hands on and for error messages
/// that must show the exact value. Not for the control tick (it allocates).

#include <cstdio>
#include <string>

namespace tactus {

inline std::string ExactNumberText(double v) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%.17g", v);
  return std::string(buf, static_cast<std::size_t>(n));
}

}  // namespace tactus
