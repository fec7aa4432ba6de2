// The analysis statistics against R (the sleep data set, binom.test), against closed
// forms, and on the degenerate samples the report prints as "n/a".
#include "analysis/stats.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace dyadsim::analysis {
namespace {

// Identities evaluated in double (means, SDs, t of small exact data): a few roundings.
constexpr double kExactTol = 1e-12;
// A p-value from Boost against a closed form or a reference sum, relative: both sides
// are accurate to a few ε, far below this.
constexpr double kPValueRelTol = 1e-10;
// R's print.htest shows the statistic and df to max(1, digits − 2) = 5 significant digits
// and the p-value to max(1, digits − 3) = 4 (format.pval), with the default digits = 7.
constexpr int kRStatisticDigits = 5;
constexpr int kRPValueDigits = 4;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// R's `sleep` data: extra sleep (h) of 10 patients under drug 1 and drug 2.
constexpr std::array<double, 10> kSleep1{0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
constexpr std::array<double, 10> kSleep2{1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};

// Passes when `actual` rounds to R's printed value at `digits` significant digits, i.e.
// lies within half a unit of its last printed digit (plus rounding slack).
::testing::AssertionResult MatchesPrinted(double actual, double printed, int digits) {
  const double last_digit =
      std::pow(10.0, std::floor(std::log10(std::abs(printed))) - (digits - 1));
  const double error = std::abs(actual - printed);
  if (error <= 0.5 * last_digit * (1.0 + 1e-9)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "actual " << actual << " does not print as " << printed << " at " << digits
         << " significant digits (off by " << error / last_digit << " units)";
}

void ExpectUndefined(const TTest& r) {
  EXPECT_TRUE(std::isnan(r.t)) << r.t;
  EXPECT_TRUE(std::isnan(r.df)) << r.df;
  EXPECT_TRUE(std::isnan(r.p)) << r.p;
}

// ---- summarize -------------------------------------------------------------------------

TEST(Summarize, MeanAndSampleSdOfKnownData) {
  // Sum 40 over 8 values; squared deviations 9+1+1+1+0+0+4+16 = 32, over n − 1 = 7.
  const std::vector<double> x{2, 4, 4, 4, 5, 5, 7, 9};
  const SampleStats s = summarize(x);
  EXPECT_EQ(s.n, 8);
  EXPECT_NEAR(s.mean, 5.0, kExactTol);
  EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7.0), kExactTol);

  // R: mean(sleep$extra[1:10]) = 0.75, sd = 1.789010; group 2: 2.33, 2.002249.
  const SampleStats g1 = summarize(kSleep1);
  EXPECT_NEAR(g1.mean, 0.75, kExactTol);
  EXPECT_TRUE(MatchesPrinted(g1.sd, 1.789010, 7));
  const SampleStats g2 = summarize(kSleep2);
  EXPECT_NEAR(g2.mean, 2.33, kExactTol);
  EXPECT_TRUE(MatchesPrinted(g2.sd, 2.002249, 7));
}

TEST(Summarize, SkipsNonFiniteValues) {
  const std::vector<double> clean{2, 4, 4, 4, 5, 5, 7, 9};
  const std::vector<double> dirty{kNaN, 2, 4, kInf, 4, 4, kNaN, 5, 5, -kInf, 7, 9, kNaN};
  const SampleStats a = summarize(clean);
  const SampleStats b = summarize(dirty);
  EXPECT_EQ(b.n, 8);
  // Same values in the same order: bitwise the same result.
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.sd, b.sd);
}

TEST(Summarize, DegenerateSamplesGiveNaN) {
  const SampleStats empty = summarize({});
  EXPECT_EQ(empty.n, 0);
  EXPECT_TRUE(std::isnan(empty.mean));
  EXPECT_TRUE(std::isnan(empty.sd));

  const std::vector<double> only_nan{kNaN, kNaN};
  const SampleStats none = summarize(only_nan);
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.mean));
  EXPECT_TRUE(std::isnan(none.sd));

  const std::vector<double> single{kNaN, 3.5};
  const SampleStats one = summarize(single);
  EXPECT_EQ(one.n, 1);
  EXPECT_EQ(one.mean, 3.5);
  EXPECT_TRUE(std::isnan(one.sd));

  // Constant data with an exact mean: the two-pass SD is exactly zero. (With 0.1, the
  // rounded sum makes the mean 0.10000000000000002 and the SD ~1e-17: rounding noise the
  // t-tests treat as constant, see ZeroVarianceInBothGroupsGivesNaN.)
  const std::vector<double> constant{0.5, 0.5, 0.5};
  EXPECT_EQ(summarize(constant).sd, 0.0);
  const std::vector<double> tenths{0.1, 0.1, 0.1};
  EXPECT_LT(summarize(tenths).sd, 1e-16);
}

// ---- t-tests against R -----------------------------------------------------------------

TEST(TTest, WelchMatchesR) {
  // t.test(extra ~ group, data = sleep): t = -1.8608, df = 17.776, p-value = 0.07939.
  const TTest r = welch_t_test(kSleep1, kSleep2);
  EXPECT_TRUE(MatchesPrinted(r.t, -1.8608, kRStatisticDigits));
  EXPECT_TRUE(MatchesPrinted(r.df, 17.776, kRStatisticDigits));
  EXPECT_TRUE(MatchesPrinted(r.p, 0.07939, kRPValueDigits));
}

TEST(TTest, StudentMatchesR) {
  // t.test(extra ~ group, data = sleep, var.equal = TRUE): t = -1.8608, df = 18,
  // p-value = 0.07919. (Equal group sizes: pooled and Welch se coincide, only df differs.)
  const TTest r = student_t_test(kSleep1, kSleep2);
  EXPECT_TRUE(MatchesPrinted(r.t, -1.8608, kRStatisticDigits));
  EXPECT_EQ(r.df, 18.0);
  EXPECT_TRUE(MatchesPrinted(r.p, 0.07919, kRPValueDigits));
}

TEST(TTest, PairedMatchesR) {
  // t.test(extra[1:10], extra[11:20], paired = TRUE): t = -4.0621, df = 9, p = 0.002833.
  const TTest r = paired_t_test(kSleep1, kSleep2);
  EXPECT_TRUE(MatchesPrinted(r.t, -4.0621, kRStatisticDigits));
  EXPECT_EQ(r.df, 9.0);
  EXPECT_TRUE(MatchesPrinted(r.p, 0.002833, kRPValueDigits));
}

TEST(TTest, OneSampleMatchesR) {
  // t.test(extra[1:10], mu = 0): t = 1.3257, df = 9, p-value = 0.2176.
  const TTest r = one_sample_t_test(kSleep1, 0.0);
  EXPECT_TRUE(MatchesPrinted(r.t, 1.3257, kRStatisticDigits));
  EXPECT_EQ(r.df, 9.0);
  EXPECT_TRUE(MatchesPrinted(r.p, 0.2176, kRPValueDigits));
}

TEST(TTest, ConfidenceIntervalsMatchR) {
  // The same calls' "95 percent confidence interval" and mean difference (R prints them to
  // 7 significant digits).
  const TTest student = student_t_test(kSleep1, kSleep2);
  EXPECT_NEAR(student.difference, 0.75 - 2.33, 1e-12);
  EXPECT_TRUE(MatchesPrinted(student.ci_low, -3.363874, 7));
  EXPECT_TRUE(MatchesPrinted(student.ci_high, 0.203874, 6));
  const TTest welch = welch_t_test(kSleep1, kSleep2);
  EXPECT_TRUE(MatchesPrinted(welch.ci_low, -3.3654832, 8));
  EXPECT_TRUE(MatchesPrinted(welch.ci_high, 0.2054832, 7));
  const TTest paired = paired_t_test(kSleep1, kSleep2);
  EXPECT_NEAR(paired.difference, -1.58, 1e-12);
  EXPECT_TRUE(MatchesPrinted(paired.ci_low, -2.4598858, 8));
  EXPECT_TRUE(MatchesPrinted(paired.ci_high, -0.7001142, 7));
  const TTest one = one_sample_t_test(kSleep1, 0.0);
  EXPECT_TRUE(MatchesPrinted(one.ci_low, -0.5297804, 7));
  EXPECT_TRUE(MatchesPrinted(one.ci_high, 2.0297804, 8));
}

TEST(TTest, CohensDIsTheDifferenceInSdUnitsOfTheTest) {
  // Student: d = t · sqrt(1/na + 1/nb) (the pooled SD); paired: d_z = t / sqrt(n) (the SD
  // of the differences); Welch gives none. Sleep: pooled SD sqrt((1.789010² + 2.002249²) / 2).
  const TTest student = student_t_test(kSleep1, kSleep2);
  EXPECT_NEAR(student.cohens_d, student.t * std::sqrt(0.2), 1e-12);
  EXPECT_TRUE(MatchesPrinted(student.cohens_d, -1.58 / std::sqrt((1.789010 * 1.789010 + 2.002249 * 2.002249) / 2), 6));
  const TTest paired = paired_t_test(kSleep1, kSleep2);
  EXPECT_NEAR(paired.cohens_d, paired.t / std::sqrt(10.0), 1e-12);
  EXPECT_TRUE(std::isnan(welch_t_test(kSleep1, kSleep2).cohens_d));
  // Undefined test, undefined effect.
  const std::vector<double> one_value{1.0};
  EXPECT_TRUE(std::isnan(student_t_test(one_value, kSleep2).cohens_d));
  EXPECT_TRUE(std::isnan(student_t_test(one_value, kSleep2).ci_low));
}

// ---- t-tests: formulas and conventions -------------------------------------------------

TEST(TTest, TwoSampleFormulasOnExactData) {
  // a = {1,2,3}, b = {4,5,6}: means 2 and 5, both variances 1, so se = sqrt(1/3 + 1/3)
  // for both tests, and Welch df = (2/3)² / (2 · (1/3)² / 2) = 4 = na + nb − 2.
  const std::vector<double> a{1, 2, 3};
  const std::vector<double> b{4, 5, 6};
  const double t = -3.0 / std::sqrt(2.0 / 3.0);
  const TTest welch = welch_t_test(a, b);
  const TTest student = student_t_test(a, b);
  EXPECT_NEAR(welch.t, t, kExactTol);
  EXPECT_NEAR(welch.df, 4.0, kExactTol);
  EXPECT_NEAR(student.t, t, kExactTol);
  EXPECT_EQ(student.df, 4.0);
  EXPECT_NEAR(welch.p, student.p, kPValueRelTol * student.p);
}

TEST(TTest, SignFollowsAMinusB) {
  const TTest ab = welch_t_test(kSleep1, kSleep2);
  const TTest ba = welch_t_test(kSleep2, kSleep1);
  EXPECT_LT(ab.t, 0.0);  // group 1 sleeps less
  EXPECT_EQ(ba.t, -ab.t);
  EXPECT_EQ(ba.df, ab.df);
  EXPECT_EQ(ba.p, ab.p);

  const TTest pab = paired_t_test(kSleep1, kSleep2);
  const TTest pba = paired_t_test(kSleep2, kSleep1);
  EXPECT_EQ(pba.t, -pab.t);
  EXPECT_EQ(pba.p, pab.p);
  EXPECT_LT(student_t_test(kSleep1, kSleep2).t, 0.0);
}

TEST(TTest, PairedIsOneSampleOnDifferences) {
  std::array<double, 10> d{};
  for (size_t i = 0; i < d.size(); ++i) d[i] = kSleep1[i] - kSleep2[i];
  const TTest paired = paired_t_test(kSleep1, kSleep2);
  const TTest one = one_sample_t_test(d, 0.0);
  EXPECT_EQ(paired.t, one.t);
  EXPECT_EQ(paired.df, one.df);
  EXPECT_EQ(paired.p, one.p);
}

TEST(TTest, PValueMatchesClosedFormsOfTheTailOneAndTwoDf) {
  // df = 1 (Cauchy): two-sided p = (2/π) atan(1/|t|). x = {1, 3}, mu = 0: mean 2,
  // sd = sqrt(2), se = 1, t = 2.
  const std::vector<double> two{1, 3};
  const TTest c = one_sample_t_test(two, 0.0);
  EXPECT_NEAR(c.t, 2.0, kExactTol);
  EXPECT_EQ(c.df, 1.0);
  const double p1 = 2.0 / std::numbers::pi * std::atan(1.0 / 2.0);
  EXPECT_NEAR(c.p, p1, kPValueRelTol * p1);

  // df = 2: p = 1 − |t| / s with s = sqrt(2 + t²), written without cancellation as
  // 2 / (s (s + |t|)). A huge t checks the tail keeps its digits: 1 − cdf would give 0.
  const std::vector<double> three{1.0, 1.0 + 1e-9, 1.0 + 2e-9};
  const TTest r = one_sample_t_test(three, 0.0);
  EXPECT_EQ(r.df, 2.0);
  EXPECT_GT(r.t, 1e9);
  const double s = std::sqrt(2.0 + r.t * r.t);
  const double p2 = 2.0 / (s * (s + r.t));
  EXPECT_GT(r.p, 0.0);
  EXPECT_LT(r.p, 1e-17);
  EXPECT_NEAR(r.p, p2, kPValueRelTol * p2);
}

TEST(TTest, ZeroEffectGivesPOne) {
  const TTest r = welch_t_test(kSleep1, kSleep1);
  EXPECT_EQ(r.t, 0.0);
  EXPECT_EQ(r.p, 1.0);
}

// ---- t-tests: missing values and degenerate samples ------------------------------------

TEST(TTest, SkipsNonFiniteValues) {
  std::vector<double> a(kSleep1.begin(), kSleep1.end());
  std::vector<double> b(kSleep2.begin(), kSleep2.end());
  a.insert(a.begin() + 3, kNaN);
  b.push_back(kInf);
  b.insert(b.begin(), kNaN);
  const TTest clean = welch_t_test(kSleep1, kSleep2);
  const TTest dirty = welch_t_test(a, b);
  EXPECT_EQ(dirty.t, clean.t);
  EXPECT_EQ(dirty.df, clean.df);
  EXPECT_EQ(dirty.p, clean.p);
  EXPECT_EQ(student_t_test(a, b).p, student_t_test(kSleep1, kSleep2).p);
  std::vector<double> x(kSleep1.begin(), kSleep1.end());
  x.push_back(kNaN);
  EXPECT_EQ(one_sample_t_test(x, 0.0).p, one_sample_t_test(kSleep1, 0.0).p);
}

TEST(TTest, PairedDropsPairsWithAMissingValue) {
  // NaN in a[2] and b[7]: both pairs go, the other 8 remain.
  std::array<double, 10> a = kSleep1;
  std::array<double, 10> b = kSleep2;
  a[2] = kNaN;
  b[7] = kNaN;
  std::vector<double> a8, b8;
  for (size_t i = 0; i < a.size(); ++i) {
    if (i == 2 || i == 7) continue;
    a8.push_back(a[i]);
    b8.push_back(b[i]);
  }
  const TTest dropped = paired_t_test(a, b);
  const TTest reference = paired_t_test(a8, b8);
  EXPECT_EQ(dropped.df, 7.0);
  EXPECT_EQ(dropped.t, reference.t);
  EXPECT_EQ(dropped.p, reference.p);
}

TEST(TTest, PairedSizesMustMatch) {
  const std::vector<double> nine(kSleep2.begin(), kSleep2.begin() + 9);
  EXPECT_THROW(paired_t_test(kSleep1, nine), std::invalid_argument);
}

TEST(TTest, TooFewValuesGiveNaN) {
  const std::vector<double> one{1.0, kNaN};
  const std::vector<double> empty;
  ExpectUndefined(welch_t_test(one, kSleep2));
  ExpectUndefined(welch_t_test(kSleep1, empty));
  ExpectUndefined(student_t_test(one, kSleep2));
  ExpectUndefined(student_t_test(empty, empty));
  ExpectUndefined(one_sample_t_test(one, 0.0));
  ExpectUndefined(one_sample_t_test(empty, 0.0));
  const std::vector<double> a{1.0, 2.0, kNaN};
  const std::vector<double> b{0.5, kNaN, 3.0};  // a single complete pair
  ExpectUndefined(paired_t_test(a, b));
  ExpectUndefined(paired_t_test(empty, empty));
}

TEST(TTest, ZeroVarianceInBothGroupsGivesNaN) {
  const std::vector<double> ones{1, 1, 1};
  const std::vector<double> twos{2, 2, 2, 2};
  const std::vector<double> zeros{0, 0, 0};
  ExpectUndefined(welch_t_test(ones, twos));
  ExpectUndefined(student_t_test(ones, twos));
  ExpectUndefined(welch_t_test(zeros, zeros));  // 0 / 0
  ExpectUndefined(one_sample_t_test(ones, 0.0));
  // Differences all exactly 1: constant.
  const std::vector<double> a{2, 3, 4};
  const std::vector<double> b{1, 2, 3};
  ExpectUndefined(paired_t_test(a, b));
  // Constant up to rounding (0.1 is inexact): still "essentially constant", as in R.
  const std::vector<double> tenths{0.1, 0.1, 0.1};
  ExpectUndefined(one_sample_t_test(tenths, 0.0));
}

TEST(TTest, ZeroVarianceInOneGroupIsStillDefined) {
  // b constant: Welch se² = va/na alone and df = na − 1; pooled df = na + nb − 2.
  const std::vector<double> twos{2, 2, 2, 2};
  const TTest welch = welch_t_test(kSleep1, twos);
  EXPECT_TRUE(std::isfinite(welch.t));
  EXPECT_NEAR(welch.df, 9.0, kExactTol);
  EXPECT_NEAR(welch.t, (0.75 - 2.0) / (summarize(kSleep1).sd / std::sqrt(10.0)), kExactTol);
  const TTest student = student_t_test(kSleep1, twos);
  EXPECT_TRUE(std::isfinite(student.p));
  EXPECT_EQ(student.df, 12.0);
}

// ---- binomial test ---------------------------------------------------------------------

// The definition, summed term by term with its own pmf (lgamma in long double, not
// Boost): p = Σ P(k) over the k with P(k) ≤ P(x) (1 + 1e-7), for 0 < p0 < 1.
double ReferenceBinomialP(int x, int n, double p0) {
  const auto pmf = [n, p0](int k) {
    const long double log_choose = std::lgamma(static_cast<long double>(n) + 1) -
                                   std::lgamma(static_cast<long double>(k) + 1) -
                                   std::lgamma(static_cast<long double>(n - k) + 1);
    return std::exp(log_choose + k * std::log(static_cast<long double>(p0)) +
                    (n - k) * std::log1p(-static_cast<long double>(p0)));
  };
  const long double bound = pmf(x) * (1 + 1e-7L);
  long double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const long double pk = pmf(k);
    if (pk <= bound) sum += pk;
  }
  return static_cast<double>(std::min(sum, 1.0L));
}

TEST(BinomialTest, SevenOfTwentyMatchesR) {
  // binom.test(7, 20): p-value = 0.2632. By symmetry of Bin(20, 1/2) the outcomes no more
  // likely than 7 are k ≤ 7 and k ≥ 13 (P(13) = P(7) exactly, kept by the tolerance), so
  // p = 2 · Σ_{k=0}^{7} C(20, k) / 2²⁰
  //   = 2 · (1 + 20 + 190 + 1140 + 4845 + 15504 + 38760 + 77520) / 1048576
  //   = 275960 / 1048576 = 0.263176…
  const BinomialTest r = binomial_test(7, 20);
  EXPECT_EQ(r.successes, 7);
  EXPECT_EQ(r.trials, 20);
  EXPECT_EQ(r.fraction, 0.35);
  const double exact = 275960.0 / 1048576.0;
  EXPECT_NEAR(r.p, exact, kPValueRelTol * exact);
  EXPECT_NEAR(ReferenceBinomialP(7, 20, 0.5), exact, kPValueRelTol * exact);
  EXPECT_TRUE(MatchesPrinted(r.p, 0.2632, kRPValueDigits));
}

TEST(BinomialTest, SixtySixOfHundredMatchesTheExactSum) {
  // binom.test(66, 100): p = 2 · Σ_{k=0}^{34} C(100, k) / 2¹⁰⁰ = 0.0017899…, which R prints
  // as "p-value = 0.00179" (0.001790 at 4 digits). The brief quoted 0.001759; that is not
  // this sum (no x gives it: x = 65 → 0.003518, 67 → 0.000874), so it was mistyped, and
  // the exact sum is what we check.
  const BinomialTest r = binomial_test(66, 100);
  const double reference = ReferenceBinomialP(66, 100, 0.5);
  EXPECT_NEAR(r.p, reference, kPValueRelTol * reference);
  EXPECT_TRUE(MatchesPrinted(reference, 0.001790, kRPValueDigits));
  EXPECT_TRUE(MatchesPrinted(r.p, 0.001790, kRPValueDigits));
  EXPECT_EQ(r.fraction, 0.66);
}

TEST(BinomialTest, AsymmetricNullMatchesTheDefinition) {
  // Both branches of R's algorithm (observed below and above n p0), with no mirror ties.
  struct Case { int x, n; double p0; };
  for (const Case c : {Case{3, 10, 0.1}, Case{0, 10, 0.1}, Case{1, 10, 0.3}, Case{9, 12, 0.4},
                       Case{2, 40, 0.25}, Case{30, 40, 0.6}, Case{20, 200, 0.05}}) {
    const double reference = ReferenceBinomialP(c.x, c.n, c.p0);
    EXPECT_NEAR(binomial_test(c.x, c.n, c.p0).p, reference, kPValueRelTol * reference)
        << c.x << " of " << c.n << " vs p0 = " << c.p0;
  }
}

TEST(BinomialTest, ObservedAtTheExpectedCountGivesOne) {
  EXPECT_EQ(binomial_test(10, 20).p, 1.0);
  EXPECT_EQ(binomial_test(3, 10, 0.3).p, 1.0);
}

TEST(BinomialTest, CertainNullsGiveZeroOrOne) {
  EXPECT_EQ(binomial_test(0, 10, 0.0).p, 1.0);
  EXPECT_EQ(binomial_test(1, 10, 0.0).p, 0.0);
  EXPECT_EQ(binomial_test(10, 10, 1.0).p, 1.0);
  EXPECT_EQ(binomial_test(9, 10, 1.0).p, 0.0);
}

TEST(BinomialTest, ZeroTrialsGiveNaN) {
  const BinomialTest r = binomial_test(0, 0);
  EXPECT_EQ(r.trials, 0);
  EXPECT_TRUE(std::isnan(r.fraction));
  EXPECT_TRUE(std::isnan(r.p));
}

TEST(BinomialTest, ImpossibleArgumentsThrow) {
  EXPECT_THROW(binomial_test(-1, 5), std::invalid_argument);
  EXPECT_THROW(binomial_test(6, 5), std::invalid_argument);
  EXPECT_THROW(binomial_test(0, -1), std::invalid_argument);
  EXPECT_THROW(binomial_test(3, 5, 1.5), std::invalid_argument);
  EXPECT_THROW(binomial_test(3, 5, -0.1), std::invalid_argument);
  EXPECT_THROW(binomial_test(3, 5, kNaN), std::invalid_argument);
}

// ---- significance marks ----------------------------------------------------------------

TEST(SignificanceMarks, PaperThresholdsAreStrict) {
  EXPECT_EQ(significance_marks(0.0), "**");
  EXPECT_EQ(significance_marks(0.001), "**");
  EXPECT_EQ(significance_marks(0.004999), "**");
  EXPECT_EQ(significance_marks(0.005), "*");
  EXPECT_EQ(significance_marks(0.03), "*");
  EXPECT_EQ(significance_marks(0.049999), "*");
  EXPECT_EQ(significance_marks(0.05), "");
  EXPECT_EQ(significance_marks(0.5), "");
  EXPECT_EQ(significance_marks(1.0), "");
  EXPECT_EQ(significance_marks(kNaN), "");
}

TEST(SignificanceMarks, UndefinedTestsGetNoMark) {
  const std::vector<double> one{1.0};
  EXPECT_EQ(significance_marks(welch_t_test(one, kSleep2).p), "");
  EXPECT_EQ(significance_marks(paired_t_test(kSleep1, kSleep2).p), "**");  // p = 0.002833
}

}  // namespace
}  // namespace dyadsim::analysis
