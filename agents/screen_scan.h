// What an agent can read off its screen about the coming fork, by looking ahead on it.
#pragma once

#include <optional>

#include "agents/agent.h"

namespace dyadsim::agents {

// The row time of the next fork at or after `from`, if one is visible on the screen
// (within the preview horizon). Scans in 10 ms rows, then refines to 1 µs.
inline std::optional<double> next_fork(const Screen& screen, double from) {
  const double end = screen.now() + screen.preview_horizon();
  if (screen.path(from).forked) return from;
  double lo = from;
  for (double t = from + 0.01; t <= end; t += 0.01) {
    if (screen.path(t).forked) {
      double hi = t;
      while (hi - lo > 1e-6) {
        const double mid = 0.5 * (lo + hi);
        (screen.path(mid).forked ? hi : lo) = mid;
      }
      return hi;
    }
    lo = t;
  }
  return std::nullopt;
}

}  // namespace dyadsim::agents
