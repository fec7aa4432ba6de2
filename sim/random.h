// Counter-based random streams (Random123 Philox4x32-10).
//
// Every random draw in dyadsim comes from a Stream keyed by the scenario seed and a tuple
// of integers naming who draws and for what (run, dyad, trial, purpose...). A stream's
// n-th draw depends only on that key and n, never on how many other streams exist or on
// which thread runs: results are identical whatever --jobs is. The uniform transform is
// written here and the normal is Boost.Random's (its own code, the same with any standard
// library, Debian 12's Boost 1.74), because <random>'s distributions differ between
// standard libraries.
#pragma once

#include <array>
#include <cstdint>

namespace dyadsim::sim {

// Names the purpose of a stream, so that two consumers never share draws by accident.
enum class StreamPurpose : std::uint32_t {
  kForceSensorNoise = 1,
  kTask = 2,
  kProtocol = 3,
  kAgent = 4,
  kRobot = 5,
  kTraits = 6,  // a subject's traits: the same person in every trial
  kTest = 99,
};

struct StreamKey {
  std::uint64_t seed = 0;    // the scenario seed
  std::uint32_t a = 0;       // e.g. replication or run index
  std::uint32_t b = 0;       // e.g. dyad index
  std::uint32_t c = 0;       // e.g. trial or handle index
  StreamPurpose purpose = StreamPurpose::kTest;
};

class Stream {
 public:
  explicit Stream(const StreamKey& key);

  std::uint32_t next_u32();
  // Uniform on [0, 1): 53 random bits.
  double uniform();
  // Uniform on [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Standard normal: Boost.Random's ziggurat (Marsaglia & Tsang 2000) on this stream's
  // words, about two words per draw.
  double normal();
  double normal(double mean, double sd) { return mean + sd * normal(); }
  // Bernoulli trial with probability p.
  bool bernoulli(double p) { return uniform() < p; }
  // Uniform integer in [0, n), n > 0 (rejection sampling, no modulo bias).
  std::uint32_t below(std::uint32_t n);

  // The stream's position, for snapshots: restoring it replays the same draws.
  struct Position {
    std::uint64_t block = 0;
    std::uint32_t used = 0;  // words of the current block already drawn
  };
  Position position() const { return pos_; }

  // A uniform random bit generator of 32-bit words, for Boost.Random's distributions.
  using result_type = std::uint32_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return 0xffffffffu; }
  result_type operator()() { return next_u32(); }
  void set_position(const Position& p) { pos_ = p; refill(); }

 private:
  void refill();

  std::array<std::uint32_t, 2> key_{};
  std::array<std::uint32_t, 3> ctr_hi_{};  // counter words 1..3, fixed per stream
  std::array<std::uint32_t, 4> block_{};   // the current output block
  Position pos_{};
};

}  // namespace dyadsim::sim
