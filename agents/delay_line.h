// A fixed delay on a signal sampled every tick: what a subject perceives now is what
// happened `delay` seconds ago (visual ≈ 0.1 s, haptic ≈ 0.05 s). Before the delay has
// elapsed since the start, the first value is perceived.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace dyadsim::agents {

class DelayLine {
 public:
  DelayLine(double delay, double dt) : buf_(static_cast<size_t>(std::lround(delay / dt)) + 1, 0.0) {}
  // Pushes this tick's value and returns the value `delay` ago.
  double push(double v) {
    if (!primed_) {
      for (double& b : buf_) b = v;
      primed_ = true;
    }
    buf_[head_] = v;
    head_ = (head_ + 1) % buf_.size();
    return buf_[head_];  // the oldest: delay ticks back
  }
  size_t delay_ticks() const { return buf_.size() - 1; }

 private:
  std::vector<double> buf_;
  size_t head_ = 0;
  bool primed_ = false;
};

}  // namespace dyadsim::agents
