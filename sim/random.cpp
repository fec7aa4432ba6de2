#include "sim/random.h"

#include <Random123/philox.h>

#include <boost/random/normal_distribution.hpp>

namespace dyadsim::sim {

namespace {
using Philox = r123::Philox4x32;  // 10 rounds
}

Stream::Stream(const StreamKey& key) {
  key_ = {static_cast<std::uint32_t>(key.seed), static_cast<std::uint32_t>(key.seed >> 32)};
  // Counter word 0 counts blocks within the stream (low 32 bits); the others carry the
  // stream's identity. Word 3 mixes the purpose with the high bits of the block index.
  ctr_hi_ = {key.a, key.b, key.c ^ (static_cast<std::uint32_t>(key.purpose) << 24)};
  pos_ = Position{};
  refill();
}

void Stream::refill() {
  Philox gen;
  Philox::ctr_type ctr = {{static_cast<std::uint32_t>(pos_.block), ctr_hi_[0], ctr_hi_[1],
                           ctr_hi_[2] ^ static_cast<std::uint32_t>(pos_.block >> 32)}};
  Philox::key_type key = {{key_[0], key_[1]}};
  const auto out = gen(ctr, key);
  for (int i = 0; i < 4; ++i) block_[i] = out[i];
}

std::uint32_t Stream::next_u32() {
  if (pos_.used >= 4) {
    ++pos_.block;
    pos_.used = 0;
    refill();
  }
  return block_[pos_.used++];
}

double Stream::uniform() {
  const std::uint64_t hi = next_u32() >> 5;  // 27 bits
  const std::uint64_t lo = next_u32() >> 6;  // 26 bits
  return static_cast<double>((hi << 26) | lo) * 0x1.0p-53;
}

double Stream::normal() { return boost::random::normal_distribution<double>{}(*this); }

std::uint32_t Stream::below(std::uint32_t n) {
  // Largest multiple of n that fits in 2^32; draws above it are rejected.
  const std::uint64_t limit = (std::uint64_t{1} << 32) - ((std::uint64_t{1} << 32) % n);
  for (;;) {
    const std::uint64_t v = next_u32();
    if (v < limit) return static_cast<std::uint32_t>(v % n);
  }
}

}  // namespace dyadsim::sim
