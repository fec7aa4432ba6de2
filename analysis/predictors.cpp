#include "analysis/predictors.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace dyadsim::analysis {

namespace {

// Index of the window sample at time t (s from the CHOICE start), clamped to the window.
size_t index_at(const ChoiceWindow& w, double t) {
  const double k = std::round((t - w.t0) / w.dt);
  return static_cast<size_t>(std::clamp(k, 0.0, static_cast<double>(w.size() - 1)));
}

bool correct(double value, Side chosen) { return chosen != Side::kNone && side_of(value) == chosen; }

double accuracy(const std::vector<const ChoiceRecord*>& s, Predictor p, double a, double b) {
  if (s.empty()) return kNaN;
  int right = 0;
  for (const ChoiceRecord* r : s) right += correct(predictor_value(*r, p, a, b), r->chosen);
  return static_cast<double>(right) / static_cast<double>(s.size());
}

// The grid's windows, t_stop first so that ties go to the earliest decision.
std::vector<std::pair<double, double>> windows(Predictor p, double t_max, double step) {
  std::vector<std::pair<double, double>> out;
  const int n = static_cast<int>(std::floor(t_max / step + 1e-9));
  for (int j = 1; j <= n; ++j)
    for (int i = 0; i < (uses_t_start(p) ? j : 1); ++i) out.emplace_back(i * step, j * step);
  return out;
}

std::pair<double, double> best_window(const std::vector<const ChoiceRecord*>& s, Predictor p, double t_max,
                                      double step, double* best_acc) {
  std::pair<double, double> best{0.0, t_max};
  double acc = -1.0;
  for (const auto& [a, b] : windows(p, t_max, step)) {
    const double x = accuracy(s, p, a, b);
    if (x > acc) acc = x, best = {a, b};
  }
  if (best_acc) *best_acc = acc;
  return best;
}

}  // namespace

std::string_view to_string(Predictor p) {
  switch (p) {
    case Predictor::kXT: return "XT";
    case Predictor::kXM: return "XM";
    case Predictor::kVT: return "VT";
    case Predictor::kVM: return "VM";
    case Predictor::kFM: return "FM";
    case Predictor::kSRMS: return "SRMS";
  }
  return "?";
}

std::string_view unit_suffix(Predictor p) {
  switch (p) {
    case Predictor::kXT:
    case Predictor::kXM: return "m";
    case Predictor::kVT:
    case Predictor::kVM: return "m_s";
    case Predictor::kFM: return "N";
    case Predictor::kSRMS: return "m2";
  }
  return "?";
}

bool uses_t_start(Predictor p) { return p != Predictor::kXT && p != Predictor::kVT; }

double predictor_value(const ChoiceRecord& r, Predictor p, double t_start, double t_stop) {
  const ChoiceWindow& w = r.window;
  if (w.size() == 0) return kNaN;
  const size_t a = index_at(w, t_start), b = index_at(w, t_stop);
  const double n = static_cast<double>(b - a + 1);
  auto mean = [&](auto&& f) {
    double s = 0.0;
    for (size_t k = a; k <= b; ++k) s += f(k);
    return s / n;
  };
  switch (p) {
    case Predictor::kXT: return w.cursor[b];
    case Predictor::kVT: return w.cursor_velocity[b];
    case Predictor::kXM: return mean([&](size_t k) { return w.cursor[k]; });
    case Predictor::kVM: return mean([&](size_t k) { return w.cursor_velocity[k]; });
    case Predictor::kFM:
      return mean([&](size_t k) { return w.force[0][k] + (r.partners == 2 ? w.force[1][k] : 0.0); });
    case Predictor::kSRMS: {
      const double xm = mean([&](size_t k) { return w.cursor[k]; });
      return mean([&](size_t k) {
        const double d = w.cursor[k] - xm;
        return d * std::abs(d);
      });
    }
  }
  return kNaN;
}

PredictorFit fit_predictor(const std::vector<const ChoiceRecord*>& s, Predictor p, double t_max, double step) {
  PredictorFit f;
  f.predictor = p;
  f.n = static_cast<int>(s.size());
  if (s.empty()) return f;
  std::tie(f.t_start, f.t_stop) = best_window(s, p, t_max, step, &f.accuracy);

  // Leave one dyad out: fit on the others, count the held-out dyad's right predictions.
  std::map<std::pair<int, int>, std::vector<const ChoiceRecord*>> by_dyad;
  for (const ChoiceRecord* r : s) by_dyad[{r->replication, r->dyad}].push_back(r);
  if (by_dyad.size() < 2) return f;
  int right = 0;
  for (const auto& [key, held_out] : by_dyad) {
    std::vector<const ChoiceRecord*> train;
    for (const ChoiceRecord* r : s)
      if (std::make_pair(r->replication, r->dyad) != key) train.push_back(r);
    const auto [a, b] = best_window(train, p, t_max, step, nullptr);
    for (const ChoiceRecord* r : held_out) right += correct(predictor_value(*r, p, a, b), r->chosen);
  }
  f.cv_accuracy = static_cast<double>(right) / static_cast<double>(s.size());
  return f;
}

FirstCrossing first_crossing(const std::vector<const ChoiceRecord*>& s, double fraction, double x_max,
                             double until) {
  FirstCrossing fc;
  fc.threshold_fraction = fraction;
  fc.n = static_cast<int>(s.size());
  const double x_th = fraction * x_max;
  int right = 0;
  double time_sum = 0.0;
  for (const ChoiceRecord* r : s) {
    const ChoiceWindow& w = r->window;
    double t = kNaN;
    Side side = Side::kNone;
    for (int p = 0; p < r->partners; ++p)
      for (size_t k = 0; k < w.size() && !(w.time(k) >= t); ++k)
        if (std::abs(w.position[p][k]) > x_th) {
          t = w.time(k);
          side = side_of(w.position[p][k]);
          break;
        }
    if (std::isnan(t) || t > until) continue;
    ++fc.crossed;
    time_sum += t;
    right += r->chosen != Side::kNone && side == r->chosen;
  }
  if (fc.n > 0) fc.accuracy = static_cast<double>(right) / fc.n;
  if (fc.crossed > 0) fc.mean_time = time_sum / fc.crossed;
  return fc;
}

AccuracyCurve accuracy_vs_time(const std::vector<const ChoiceRecord*>& s, double fraction, double x_max,
                               double t_max, double step) {
  AccuracyCurve c;
  const int n = static_cast<int>(std::floor(t_max / step + 1e-9));
  for (int j = 1; j <= n; ++j) {
    const double t = j * step;
    c.time.push_back(t);
    for (size_t i = 0; i < kAllPredictors.size(); ++i) {
      double best = kNaN;
      for (int a = 0; a < (uses_t_start(kAllPredictors[i]) ? j : 1); ++a) {
        const double x = accuracy(s, kAllPredictors[i], a * step, t);
        if (!(x <= best)) best = x;
      }
      c.predictors[i].push_back(best);
    }
    c.first_crossing.push_back(first_crossing(s, fraction, x_max, t).accuracy);
  }
  return c;
}

}  // namespace dyadsim::analysis
