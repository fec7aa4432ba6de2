#include "scenarios/task.h"

#include "scenarios/table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <ostream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace dyadsim::scenarios {

namespace {

constexpr std::array<DecisionType, 3> kDecisionTypes = {DecisionType::kSame, DecisionType::kOne,
                                                        DecisionType::kOppo};

// Quintic smoothstep (min-jerk position profile): 0 → 1 on u ∈ [0, 1], zero velocity and
// acceleration at both ends.
double smoothstep5(double u) { return u * u * u * (10.0 + u * (-15.0 + 6.0 * u)); }

Highlight opposite(Highlight h) {
  return h == Highlight::kLeft ? Highlight::kRight : Highlight::kLeft;
}

Highlight draw_side(sim::Stream& rng) {
  return rng.bernoulli(0.5) ? Highlight::kLeft : Highlight::kRight;
}

// Decision types of a trial's choices; see DecisionScheme in the header.
std::vector<DecisionType> draw_decision_types(const TaskParams& p, sim::Stream& rng) {
  const int n = p.choices_per_trial;
  const auto& w = p.decision_weights;
  const double total = w[0] + w[1] + w[2];
  std::vector<DecisionType> types;
  types.reserve(static_cast<std::size_t>(n));

  if (p.decision_scheme == DecisionScheme::kIndependent) {
    for (int i = 0; i < n; ++i) {
      const double u = rng.uniform() * total;
      double cumulative = 0.0;
      std::size_t pick = 3;
      for (std::size_t k = 0; k < 3; ++k) {
        if (w[k] <= 0.0) continue;
        cumulative += w[k];
        pick = k;  // the last positive weight catches rounding at the top end
        if (u < cumulative) break;
      }
      types.push_back(kDecisionTypes[pick]);
    }
    return types;
  }

  // Balanced: largest-remainder quotas. The order in which equal remainders are served is
  // a random permutation, so no type is favoured when N is not a multiple of 3.
  std::array<int, 3> count{};
  std::array<double, 3> remainder{};
  int assigned = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const double quota = n * w[k] / total;
    count[k] = static_cast<int>(std::floor(quota));
    remainder[k] = quota - count[k];
    assigned += count[k];
  }
  std::array<std::size_t, 3> order = {0, 1, 2};
  for (std::size_t i = order.size() - 1; i > 0; --i) {
    std::swap(order[i], order[rng.below(static_cast<std::uint32_t>(i + 1))]);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const bool pa = w[a] > 0.0;
    const bool pb = w[b] > 0.0;
    if (pa != pb) return pa;  // a zero weight never gets a leftover seat
    return remainder[a] > remainder[b];
  });
  for (std::size_t i = 0; assigned < n; i = (i + 1) % order.size(), ++assigned) {
    ++count[order[i]];
  }
  for (std::size_t k = 0; k < 3; ++k) {
    types.insert(types.end(), static_cast<std::size_t>(count[k]), kDecisionTypes[k]);
  }
  // Fisher-Yates shuffle.
  for (std::size_t i = types.size(); i > 1; --i) {
    std::swap(types[i - 1], types[rng.below(static_cast<std::uint32_t>(i))]);
  }
  return types;
}

// What each subject is told for one choice of the given type.
std::array<Highlight, 2> draw_highlights(DecisionType type, sim::Stream& rng) {
  switch (type) {
    case DecisionType::kSame: {
      const Highlight side = draw_side(rng);
      return {side, side};
    }
    case DecisionType::kOppo: {
      const Highlight first = draw_side(rng);  // subject 0's side
      return {first, opposite(first)};
    }
    case DecisionType::kOne: {
      const std::uint32_t informed = rng.below(2);
      const Highlight side = draw_side(rng);
      std::array<Highlight, 2> h = {Highlight::kNone, Highlight::kNone};
      h[informed] = side;
      return h;
    }
  }
  return {Highlight::kNone, Highlight::kNone};
}

}  // namespace

std::string_view to_string(DecisionType t) {
  switch (t) {
    case DecisionType::kSame: return "SAME";
    case DecisionType::kOne: return "ONE";
    case DecisionType::kOppo: return "OPPO";
  }
  return "?";
}

std::string_view to_string(Highlight h) {
  switch (h) {
    case Highlight::kNone: return "none";
    case Highlight::kLeft: return "left";
    case Highlight::kRight: return "right";
  }
  return "?";
}

std::string_view to_string(SegmentKind k) {
  switch (k) {
    case SegmentKind::kBody: return "BODY";
    case SegmentKind::kChoice: return "CHOICE";
  }
  return "?";
}

std::string_view to_string(CursorColour c) {
  switch (c) {
    case CursorColour::kGreen: return "green";
    case CursorColour::kOrange: return "orange";
    case CursorColour::kRed: return "red";
  }
  return "?";
}

std::string_view to_string(DecisionScheme s) {
  switch (s) {
    case DecisionScheme::kBalanced: return "balanced";
    case DecisionScheme::kIndependent: return "independent";
  }
  return "?";
}

std::optional<DecisionType> decision_type_from_string(std::string_view s) {
  for (DecisionType t : kDecisionTypes) {
    if (to_string(t) == s) return t;
  }
  return std::nullopt;
}

std::optional<DecisionScheme> decision_scheme_from_string(std::string_view s) {
  for (DecisionScheme d : {DecisionScheme::kBalanced, DecisionScheme::kIndependent}) {
    if (to_string(d) == s) return d;
  }
  return std::nullopt;
}

// The ranges are declared once, in task.h's visit_fields; here the rules across fields.
void TaskParams::validate() const {
  sim::check_fields(*this, "task.");
  if (!(red_above >= green_below))
    sim::reject("task.red_above", red_above, ">= task.green_below = " + sim::format_number(green_below) + " m");
  const double total = decision_weights[0] + decision_weights[1] + decision_weights[2];
  if (!(total > 0.0)) sim::reject("task.decision_weights", total, "of positive sum (SAME + ONE + OPPO)");
  if (!(body_duration() > 0.0))
    sim::reject("task.choices_per_trial", choices_per_trial,
                "such that choices_per_trial * " + sim::format_number(choice_duration()) +
                    " s of CHOICE parts leave room for BODY parts in task.trial_duration = " +
                    sim::format_number(trial_duration) + " s");
}

Task Task::generate(const TaskParams& params, const sim::StreamKey& key) {
  params.validate();
  sim::Stream rng(key);
  Task task;
  task.params_ = params;
  task.body_duration_ = params.body_duration();

  const int n = params.choices_per_trial;
  const std::vector<DecisionType> types = draw_decision_types(params, rng);
  const double body = task.body_duration_;
  const double period = body + params.choice_duration();
  task.choices_.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Choice c;
    c.index = i;
    // Each boundary from its index, not by accumulation, so no rounding drift.
    c.start = body + i * period;
    c.fork = c.start + params.choice_straight;
    c.hold_start = c.fork + params.fork_transition;
    c.merge_start = c.hold_start + params.branch_hold;
    c.end = c.start + params.choice_duration();
    c.type = types[static_cast<std::size_t>(i)];
    c.highlight = draw_highlights(c.type, rng);
    task.choices_.push_back(c);
  }

  // BODY CHOICE BODY ... CHOICE BODY.
  task.segments_.reserve(static_cast<std::size_t>(2 * n + 1));
  for (int i = 0; i <= n; ++i) {
    Segment b;
    b.start = i == 0 ? 0.0 : task.choices_[static_cast<std::size_t>(i - 1)].end;
    b.kind = SegmentKind::kBody;
    b.sign = rng.bernoulli(0.5) ? -1.0 : 1.0;
    task.segments_.push_back(b);
    if (i == n) break;
    Segment c;
    c.start = task.choices_[static_cast<std::size_t>(i)].start;
    c.kind = SegmentKind::kChoice;
    c.choice = i;
    task.segments_.push_back(c);
  }
  task.segment_starts_.reserve(task.segments_.size());
  for (const Segment& s : task.segments_) task.segment_starts_.push_back(s.start);
  return task;
}

const Task::Segment* Task::segment_at(double t) const {
  if (!(t >= 0.0 && t < params_.trial_duration)) return nullptr;
  const auto it = std::upper_bound(segment_starts_.begin(), segment_starts_.end(), t);
  return &segments_[static_cast<std::size_t>(it - segment_starts_.begin() - 1)];
}

PathPoint Task::at(double t) const {
  PathPoint p;
  const Segment* seg = segment_at(t);
  if (seg == nullptr) return p;  // straight centre line outside the trial
  p.kind = seg->kind;

  if (seg->kind == SegmentKind::kBody) {
    // The last BODY part may be a little shorter than body_duration_ by rounding; the bump
    // is defined on the nominal duration so it stays the same for every part.
    const double u = (t - seg->start) / body_duration_;
    const double x =
        seg->sign * params_.body_amplitude * 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * u));
    p.centre = p.left = p.right = x;
    return p;
  }

  const Choice& c = choices_[static_cast<std::size_t>(seg->choice)];
  p.choice = seg->choice;
  if (t < c.fork || t >= c.end) return p;  // straight at the centre
  double s = 1.0;                          // fraction of x_max reached by the branches
  if (t < c.hold_start) {
    s = smoothstep5((t - c.fork) / params_.fork_transition);
  } else if (t >= c.merge_start) {
    s = 1.0 - smoothstep5(std::min(1.0, (t - c.merge_start) / params_.merge_transition));
  }
  p.forked = true;
  p.left = -params_.x_max * s;
  p.right = params_.x_max * s;
  return p;
}

std::optional<int> Task::choice_at(double t) const {
  const Segment* seg = segment_at(t);
  if (seg == nullptr || seg->kind != SegmentKind::kChoice) return std::nullopt;
  return seg->choice;
}

Highlight Task::highlight(int subject, double t) const {
  if (subject < 0 || subject > 1) return Highlight::kNone;
  const PathPoint p = at(t);
  if (!p.forked) return Highlight::kNone;
  return choices_[static_cast<std::size_t>(p.choice)].highlight[static_cast<std::size_t>(subject)];
}

double Task::closest_path(double x, double t) const {
  const PathPoint p = at(t);
  if (!p.forked) return p.centre;
  return std::abs(x - p.left) < std::abs(x - p.right) ? p.left : p.right;
}

CursorColour Task::colour_for(double cursor_x, double t) const {
  const double d = std::abs(cursor_x - closest_path(cursor_x, t));
  if (d < params_.green_below) return CursorColour::kGreen;
  if (d < params_.red_above) return CursorColour::kOrange;
  return CursorColour::kRed;
}

void write_path_csv(const Task& task, double dt, std::ostream& out) {
  if (!std::isfinite(dt) || !(dt > 0.0)) {
    throw std::invalid_argument("write_path_csv: dt must be finite and > 0 (got " +
                                sim::format_number(dt) + ")");
  }
  // Rows with i·dt < trial_duration; the small slack keeps 120 / 0.001 at 120000 rows
  // whichever way the division rounds.
  const auto rows =
      static_cast<long long>(std::ceil(task.params().trial_duration / dt - 1e-9));
  // The same names as samples.csv for the same things (docs/data.md).
  Table t;
  t.rows = static_cast<std::size_t>(rows);
  auto time = [dt](std::size_t r) { return tick_time(static_cast<std::int64_t>(r), dt); };
  auto at = [&task, time](std::size_t r) { return task.at(time(r)); };
  t.add_real("time_s", time);
  // + 0.0: a centre of -0 reads 0, as it always has in this file.
  t.add_real("path_centre_m", [at](std::size_t r) { return at(r).centre + 0.0; });
  t.add_real("path_left_m", [at](std::size_t r) { return at(r).left + 0.0; });
  t.add_real("path_right_m", [at](std::size_t r) { return at(r).right + 0.0; });
  t.add_text("segment", [at](std::size_t r) { return to_string(at(r).kind); });
  t.add_integer("choice", [at](std::size_t r) { return at(r).choice; }, -1);
  t.add_text("decision_type", [&task, at](std::size_t r) -> std::string_view {
    const int c = at(r).choice;
    return c < 0 ? std::string_view{} : to_string(task.choices()[static_cast<std::size_t>(c)].type);
  });
  for (int slot = 0; slot < 2; ++slot)
    t.add_text("h" + std::to_string(slot) + "_highlight",
               [&task, time, slot](std::size_t r) { return to_string(task.highlight(slot, time(r))); });
  write_csv(t, out);
}

}  // namespace dyadsim::scenarios
