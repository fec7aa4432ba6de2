// The statistics of the paper's analysis: sample summaries, t-tests and the exact
// binomial test, with the significance marks of its figures (* p < 0.05, ** p < 0.005).
//
// Conventions, chosen to match R (t.test, binom.test) so results can be checked there:
//  - Non-finite entries (NaN, ±Inf) are missing values and are skipped; in a paired test a
//    pair is dropped when either value is missing.
//  - Two-sample statistics compare a against b: t = (mean(a) − mean(b)) / se, so t < 0
//    when a is smaller.
//  - Every p-value is two-sided and computed from the upper tail directly
//    (2 · Q(|t|), Boost.Math's complement form), never as 1 − CDF, so small p-values keep
//    their relative precision instead of rounding to 0.
//  - Degenerate samples do not throw: a test that is undefined returns NaN t, df and p
//    (the report prints "n/a"). A test is undefined when a group has fewer than 2 finite
//    values, or when the standard error vanishes: the data are constant up to rounding
//    (se ≤ 10 ε · the largest |mean|, R's "data are essentially constant"). With a single
//    zero-variance group the two-sample tests are still defined.
//  - Bad arguments (mismatched paired sizes, impossible binomial counts) are caller bugs
//    and throw std::invalid_argument naming the argument and its value.
#pragma once

#include <limits>
#include <span>
#include <string>

namespace dyadsim::analysis {

// Mean and sample standard deviation of the finite values of a sample (not summary.json:
// that is RunSummary, analysis/summary.h).
struct SampleStats {
  double mean = std::numeric_limits<double>::quiet_NaN();  // NaN when n = 0
  double sd = std::numeric_limits<double>::quiet_NaN();    // (n − 1) denominator; NaN when n < 2
  int n = 0;                                                // finite values counted
};

// Skips non-finite entries. Two passes (mean, then squared deviations): no cancellation
// from a running sum of squares.
SampleStats summarize(std::span<const double> x);

// A t statistic, its degrees of freedom and the two-sided p-value; all NaN when the test
// is undefined (see above). With them, as R's t.test gives and reviewers ask for: the
// difference tested (mean(a) − mean(b), or the mean paired difference, or mean − mu), its
// 95 % confidence interval (difference ± t₀.₉₇₅(df) · se, R's conf.int), and Cohen's d:
// the difference over the pooled SD for Student's test, over the SD of the differences
// for the paired test (d_z) and over the SD for one sample; NaN for Welch's test, whose
// effect size is Student's.
struct TTest {
  double t = std::numeric_limits<double>::quiet_NaN();
  double df = std::numeric_limits<double>::quiet_NaN();  // may be fractional (Welch)
  double p = std::numeric_limits<double>::quiet_NaN();   // two-sided, in [0, 1]
  double difference = std::numeric_limits<double>::quiet_NaN();
  double ci_low = std::numeric_limits<double>::quiet_NaN(), ci_high = std::numeric_limits<double>::quiet_NaN();
  double cohens_d = std::numeric_limits<double>::quiet_NaN();
};

// Two independent samples, equal variances assumed (R: t.test(a, b, var.equal = TRUE)):
// pooled variance s² = ((na − 1) va + (nb − 1) vb) / (na + nb − 2),
// se = s · sqrt(1/na + 1/nb), df = na + nb − 2.
TTest student_t_test(std::span<const double> a, std::span<const double> b);

// Two independent samples, unequal variances (R's default t.test(a, b)):
// se² = va/na + vb/nb, Welch–Satterthwaite
// df = se⁴ / ((va/na)² / (na − 1) + (vb/nb)² / (nb − 1)).
TTest welch_t_test(std::span<const double> a, std::span<const double> b);

// Paired samples (R: t.test(a, b, paired = TRUE)): the one-sample test of d[i] = a[i] − b[i]
// against 0 over the pairs where both values are finite. Throws std::invalid_argument if
// a and b differ in size (checked before dropping missing pairs).
TTest paired_t_test(std::span<const double> a, std::span<const double> b);

// One sample against a hypothesised mean mu (R: t.test(x, mu = mu)):
// t = (mean − mu) / (sd / sqrt(n)), df = n − 1.
TTest one_sample_t_test(std::span<const double> x, double mu);

// The exact binomial test of successes out of trials against success probability p0.
struct BinomialTest {
  int successes = 0;
  int trials = 0;
  double fraction = std::numeric_limits<double>::quiet_NaN();  // successes / trials; NaN if 0 trials
  double p = std::numeric_limits<double>::quiet_NaN();         // two-sided; NaN if 0 trials
};

// Two-sided exact test as R's binom.test: p is the total probability of the outcomes no
// more likely than the observed one, P(k) ≤ P(successes) · (1 + 1e-7); the relative
// tolerance keeps outcomes tied with the observed one (e.g. the mirror image when
// p0 = 0.5) from being lost to rounding. Capped at 1. Zero trials give NaN fraction and p.
// Throws std::invalid_argument unless 0 ≤ successes ≤ trials and p0 is in [0, 1].
BinomialTest binomial_test(int successes, int trials, double p0 = 0.5);

// The paper's marks: "**" if p < 0.005, "*" if p < 0.05, "" otherwise (and for NaN).
// The thresholds are strict: p = 0.005 gives "*", p = 0.05 gives "".
std::string significance_marks(double p);

}  // namespace dyadsim::analysis
