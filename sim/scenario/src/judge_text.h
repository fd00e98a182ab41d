#pragma once
// How judges write numbers, times and names in their messages (the CLI's
// tests and the scenario summaries match these texts).
#include <cstdio>
#include <string>
#include <vector>

#include "drivers/sim_time.h"

namespace sim::text {

inline std::string fmt(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// "t=1.230 s"
inline std::string seconds(drivers::TimeNs t) { return "t=" + fmt(drivers::ns_to_seconds(t)) + " s"; }

// "'a', 'b'"
inline std::string quoted(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + ("'" + names[i] + "'");
  return out;
}

}  // namespace sim::text
