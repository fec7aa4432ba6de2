// Summaries, t-tests and the exact binomial test; conventions in stats.h.
#include "analysis/stats.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/students_t.hpp>

namespace dyadsim::analysis {
namespace {

// R's t.test calls the data "essentially constant" when se < 10 ε · max |mean|: the
// spread is then rounding noise and t would be meaningless. We also treat se = 0 with
// zero means (0 / 0) the same way, hence ≤ below.
constexpr double kConstantRelTol = 10 * std::numeric_limits<double>::epsilon();
// Welch's test reports no d of its own (stats.h).
constexpr double kNoD = std::numeric_limits<double>::quiet_NaN();
// binom.test's relative tolerance when comparing an outcome's probability to the observed.
constexpr double kBinomialRelErr = 1 + 1e-7;

// Mean and sample SD of the finite values among value(0) … value(size − 1). The value
// is a callable so the paired test can summarise a[i] − b[i] without storing it.
template <typename ValueAt>
SampleStats moments(std::size_t size, ValueAt value) {
  SampleStats s;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const double v = value(i);
    if (!std::isfinite(v)) continue;
    sum += v;
    ++n;
  }
  s.n = static_cast<int>(n);
  if (n == 0) return s;
  s.mean = sum / static_cast<double>(n);
  if (n < 2) return s;

  // Second pass on the deviations: no cancellation, and an exact zero for constant data
  // whose mean is exact (otherwise a rounding-level SD, which t_test screens out).
  double squares = 0.0;
  for (std::size_t i = 0; i < size; ++i) {
    const double v = value(i);
    if (!std::isfinite(v)) continue;
    const double d = v - s.mean;
    squares += d * d;
  }
  s.sd = std::sqrt(squares / static_cast<double>(n - 1));
  return s;
}

SampleStats moments(std::span<const double> x) {
  return moments(x.size(), [x](std::size_t i) { return x[i]; });
}

// t = effect / se with df degrees of freedom, its two-sided p-value and the 95 % interval
// of the effect, or the undefined test (all NaN) when se is rounding noise relative to
// scale (the largest |mean|). Cohen's d is effect / sd_for_d.
TTest t_test(double effect, double se, double scale, double df, double sd_for_d) {
  if (!(se > kConstantRelTol * scale)) return {};  // also catches a NaN se
  const double t = effect / se;
  if (std::isnan(t) || std::isnan(df)) return {};  // overflowed means (inf − inf)

  // Upper tail from the complement form: 1 − cdf would lose every digit of a small p.
  const boost::math::students_t_distribution<double> dist(df);
  const double p = 2.0 * boost::math::cdf(boost::math::complement(dist, std::abs(t)));
  const double q = boost::math::quantile(boost::math::complement(dist, 0.025));  // t₀.₉₇₅(df)
  return {t, df, std::min(p, 1.0), effect, effect - q * se, effect + q * se, effect / sd_for_d};
}

std::string binomial_argument_error(int successes, int trials, double p0) {
  std::ostringstream out;
  out.precision(17);
  out << "binomial_test: successes = " << successes << ", trials = " << trials
      << ", p0 = " << p0 << ": need 0 <= successes <= trials and p0 in [0, 1]";
  return out.str();
}

}  // namespace

SampleStats summarize(std::span<const double> x) { return moments(x); }

TTest student_t_test(std::span<const double> a, std::span<const double> b) {
  const SampleStats sa = moments(a);
  const SampleStats sb = moments(b);
  if (sa.n < 2 || sb.n < 2) return {};
  const double na = sa.n;
  const double nb = sb.n;
  const double df = na + nb - 2.0;
  const double pooled = ((na - 1.0) * sa.sd * sa.sd + (nb - 1.0) * sb.sd * sb.sd) / df;
  const double se = std::sqrt(pooled * (1.0 / na + 1.0 / nb));
  return t_test(sa.mean - sb.mean, se, std::max(std::abs(sa.mean), std::abs(sb.mean)), df, std::sqrt(pooled));
}

TTest welch_t_test(std::span<const double> a, std::span<const double> b) {
  const SampleStats sa = moments(a);
  const SampleStats sb = moments(b);
  if (sa.n < 2 || sb.n < 2) return {};
  const double na = sa.n;
  const double nb = sb.n;
  // Variances of the two means; their sum is se², Satterthwaite matches its moments.
  const double va = sa.sd * sa.sd / na;
  const double vb = sb.sd * sb.sd / nb;
  const double se2 = va + vb;
  const double df = se2 * se2 / (va * va / (na - 1.0) + vb * vb / (nb - 1.0));
  return t_test(sa.mean - sb.mean, std::sqrt(se2), std::max(std::abs(sa.mean), std::abs(sb.mean)), df, kNoD);
}

TTest paired_t_test(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("paired_t_test: a has " + std::to_string(a.size()) +
                                " values but b has " + std::to_string(b.size()) +
                                ": sizes must match");
  }
  // A NaN or infinite value on either side makes the difference non-finite, so
  // moments() drops the pair.
  const SampleStats d = moments(a.size(), [a, b](std::size_t i) { return a[i] - b[i]; });
  if (d.n < 2) return {};
  const double n = d.n;
  return t_test(d.mean, d.sd / std::sqrt(n), std::abs(d.mean), n - 1.0, d.sd);
}

TTest one_sample_t_test(std::span<const double> x, double mu) {
  const SampleStats s = moments(x);
  if (s.n < 2) return {};
  const double n = s.n;
  return t_test(s.mean - mu, s.sd / std::sqrt(n), std::abs(s.mean), n - 1.0, s.sd);
}

BinomialTest binomial_test(int successes, int trials, double p0) {
  if (successes < 0 || successes > trials || !(p0 >= 0.0 && p0 <= 1.0)) {
    throw std::invalid_argument(binomial_argument_error(successes, trials, p0));
  }
  BinomialTest r;
  r.successes = successes;
  r.trials = trials;
  if (trials == 0) return r;  // nothing observed: n/a
  r.fraction = static_cast<double>(successes) / trials;

  // R's algorithm. The pmf rises to its mode near m = n p0 and falls after it, so the
  // outcomes no more likely than the observed x are two tails: the whole tail beyond x on
  // its own side of m, and on the other side the y outermost outcomes, counted by
  // comparing each probability there with the observed one.
  const boost::math::binomial_distribution<double> dist(trials, p0);
  const double x = successes;
  const double n = trials;
  const double m = n * p0;
  if (x == m) {
    r.p = 1.0;
    return r;
  }
  const double bound = boost::math::pdf(dist, x) * kBinomialRelErr;
  double p = 0.0;
  if (x < m) {
    int y = 0;  // outcomes k ≥ ceil(m) with P(k) ≤ P(x): they are n − y + 1 … n
    for (double k = std::ceil(m); k <= n; k += 1.0) {
      if (boost::math::pdf(dist, k) <= bound) ++y;
    }
    p = boost::math::cdf(dist, x);  // P(K ≤ x)
    if (y > 0) p += boost::math::cdf(boost::math::complement(dist, n - y));  // P(K > n − y)
  } else {
    int y = 0;  // outcomes k ≤ floor(m) with P(k) ≤ P(x): they are 0 … y − 1
    for (double k = 0.0; k <= std::floor(m); k += 1.0) {
      if (boost::math::pdf(dist, k) <= bound) ++y;
    }
    if (y > 0) p = boost::math::cdf(dist, y - 1.0);              // P(K ≤ y − 1)
    p += boost::math::cdf(boost::math::complement(dist, x - 1.0));  // P(K ≥ x), x ≥ 1
  }
  r.p = std::min(p, 1.0);
  return r;
}

std::string significance_marks(double p) {
  // NaN fails both comparisons and gets no mark.
  if (p < 0.005) return "**";
  if (p < 0.05) return "*";
  return "";
}

}  // namespace dyadsim::analysis
