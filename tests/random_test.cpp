#include "sim/random.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>
#include <vector>

namespace dyadsim::sim {
namespace {

constexpr int kDraws = 200000;
// Each moment within 5 of its standard errors over kDraws draws (a correct generator
// misses by more with probability < 1e-6); each standard error is the statistic's SD
// over one draw, divided by sqrt(kDraws).
constexpr double kZ = 5.0;
double tol(double sd_one_draw) { return kZ * sd_one_draw / std::sqrt(double(kDraws)); }

TEST(Stream, SameKeySameDraws) {
  Stream a({.seed = 7, .a = 1, .b = 2, .c = 3, .purpose = StreamPurpose::kTest});
  Stream b({.seed = 7, .a = 1, .b = 2, .c = 3, .purpose = StreamPurpose::kTest});
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next_u32(), b.next_u32()) << "draw " << i;
}

TEST(Stream, EveryKeyFieldChangesTheStream) {
  const StreamKey base{.seed = 7, .a = 1, .b = 2, .c = 3, .purpose = StreamPurpose::kTest};
  std::vector<StreamKey> keys(6, base);
  keys[1].seed = 8;
  keys[2].a = 9;
  keys[3].b = 9;
  keys[4].c = 9;
  keys[5].purpose = StreamPurpose::kTask;
  std::set<std::uint32_t> firsts;
  for (const auto& k : keys) firsts.insert(Stream(k).next_u32());
  EXPECT_EQ(firsts.size(), keys.size());
}

TEST(Stream, UniformAndNormalMoments) {
  Stream s({.seed = 42});
  double su = 0, su2 = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < kDraws; ++i) {
    const double u = s.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    su2 += u * u;
    const double n = s.normal();
    sn += n;
    sn2 += n * n;
  }
  // U(0, 1): SD 1/√12; (u − ½)² has SD √(1/80 − 1/144). N(0, 1): SD 1; n² has SD √2.
  EXPECT_NEAR(su / kDraws, 0.5, tol(std::sqrt(1.0 / 12.0)));
  EXPECT_NEAR(su2 / kDraws - std::pow(su / kDraws, 2), 1.0 / 12.0, tol(std::sqrt(1.0 / 80.0 - 1.0 / 144.0)));
  EXPECT_NEAR(sn / kDraws, 0.0, tol(1.0));
  EXPECT_NEAR(sn2 / kDraws, 1.0, tol(std::sqrt(2.0)));
}

// The shape, not only two moments: the fraction of draws beyond 1, 2, 3 and 4 SD is the
// normal's erfc(k/√2), and each side holds half of it (a ziggurat with a wrong table or tail
// misses these).
TEST(Stream, NormalHasTheNormalsTails) {
  Stream s({.seed = 5});
  std::array<int, 4> beyond{}, above{};
  for (int i = 0; i < kDraws; ++i) {
    const double n = s.normal();
    for (int k = 1; k <= 4; ++k) {
      beyond[k - 1] += std::abs(n) > k;
      above[k - 1] += n > k;
    }
  }
  for (int k = 1; k <= 4; ++k) {
    const double p = std::erfc(k / std::sqrt(2.0));
    EXPECT_NEAR(beyond[k - 1] / double(kDraws), p, tol(std::sqrt(p * (1 - p)))) << "beyond " << k << " SD";
    EXPECT_NEAR(above[k - 1] / double(kDraws), p / 2, tol(std::sqrt(p / 2 * (1 - p / 2)))) << "above " << k << " SD";
  }
}

TEST(Stream, BelowIsUniformOverItsRange) {
  Stream s({.seed = 3});
  std::vector<int> counts(3, 0);
  for (int i = 0; i < kDraws; ++i) ++counts[s.below(3)];
  // Each count is binomial: a fraction with SD √(⅓·⅔) per draw.
  for (int c : counts) EXPECT_NEAR(c / double(kDraws), 1.0 / 3.0, tol(std::sqrt(2.0 / 9.0)));
}

TEST(Stream, PositionReplaysTheSameDraws) {
  Stream s({.seed = 11});
  for (int i = 0; i < 5; ++i) s.normal();  // stops inside a block of four words
  const Stream::Position p = s.position();
  std::vector<double> first;
  for (int i = 0; i < 9; ++i) first.push_back(s.normal());
  s.set_position(p);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(s.normal(), first[i]) << "draw " << i;
}

}  // namespace
}  // namespace dyadsim::sim
