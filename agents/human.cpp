#include "agents/human.h"

#include <algorithm>
#include <cmath>

#include "agents/screen_scan.h"

namespace dyadsim::agents {

namespace {

constexpr double kCorrectionLeak = 1.0;   // 1/s: the visual correction forgets slowly
constexpr double kForkRescan = 0.1;       // s: how often to look for a fork when none is visible
constexpr double kWanderTime = 0.3;       // s: correlation time of the intent's wander
// Under conflict, "the cursor comes its way" is judged on the seen cursor's speed over the
// last kMotionWindow: more than kComingSpeed toward its side (twice the cursor's BODY
// wander, a fifth of the peak speed of a half-second reach, 1.875·25 mm / 0.5 s) counts as
// the partner giving way.
constexpr double kMotionWindow = 0.05;    // s
constexpr double kComingSpeed = 0.02;     // m/s

double branch(const PathSample& p, int side) { return !p.forked ? p.centre : (side < 0 ? p.left : p.right); }

}  // namespace

Human::Human(const HumanTraits& traits, const HumanContext& ctx, sim::Stream rng)
    : traits_(traits),
      ctx_(ctx),
      rng_(rng),
      seen_cursor_(traits.visual_delay, ctx.dt),
      seen_cursor_before_(traits.visual_delay + kMotionWindow, ctx.dt),
      felt_force_(traits.haptic_delay, ctx.dt),
      felt_hand_(traits.haptic_delay, ctx.dt),
      // The partner is assumed to reach like the subject itself: the goal's acceleration
      // is of the order of the peak of a minimum-jerk reach over X_MAX in its own
      // movement time, 10/√3 · X_MAX / T².
      partner_(traits.stiffness, traits.force_acuity,
               10.0 / std::sqrt(3.0) * ctx.x_max / (traits.movement_time * traits.movement_time), ctx.dt) {}

std::string_view Human::mode() const {
  switch (state_) {
    case State::kTrack: return "track";
    case State::kWaiting: return "waiting";
    case State::kLeading: return "leading";
    case State::kFollowing: return "following";
    case State::kDone: return "done";
    case State::kTrackingBranch: return "tracking branch";
  }
  return "?";
}

double Human::Reach::at(double t) const {
  const double T = duration, tau = std::clamp(t - t0, 0.0, T), d = x1 - x0;
  // x(τ) = x0 + v0·τ + c3·τ³ + c4·τ⁴ + c5·τ⁵ with x, x', x'' matching (x0, v0, 0) at τ = 0
  // and (x1, 0, 0) at τ = T.
  const double c3 = (10.0 * d - 6.0 * v0 * T) / (T * T * T), c4 = (-15.0 * d + 8.0 * v0 * T) / (T * T * T * T),
               c5 = (6.0 * d - 3.0 * v0 * T) / (T * T * T * T * T);
  return x0 + tau * (v0 + tau * tau * (c3 + tau * (c4 + tau * c5)));
}

void Human::move_to(int side, double t, const Observation& obs, double duration) {
  side_ = side;
  reach_ = Reach{.x0 = obs.hand_position, .v0 = obs.hand_velocity, .x1 = side * ctx_.x_max, .t0 = t, .duration = duration};
  yield_timer_ = 0.0;
}

double Human::intended_position(double t, const Screen& screen) {
  const PathSample ahead = screen.path(t + traits_.lead);
  if (state_ == State::kTrackingBranch) return branch(ahead, side_);
  if (state_ == State::kLeading || state_ == State::kFollowing || state_ == State::kDone) {
    if (reach_ && !reach_->done(t)) {
      // A follower goes with its partner: it aims at least as far as the partner's
      // estimated goal (up to its branch), so it does not hold back a partner who is
      // faster than its own catch-up reach (Takagi et al. 2017: partners move toward the
      // goal they estimate for each other).
      if (state_ != State::kFollowing) return reach_->at(t);
      const double partner = std::clamp(side_ * partner_goal_now(), 0.0, ctx_.x_max);
      return side_ * std::max(side_ * reach_->at(t), partner);
    }
    // Arrived, it holds its branch: at X_MAX until the branch has opened there (before and
    // during the opening, as the visual correction below), then the branch as drawn.
    return t + traits_.lead < fork_ + screen.choice_geometry().fork_transition ? side_ * ctx_.x_max
                                                                              : branch(ahead, side_);
  }
  const double centre = ahead.forked ? 0.5 * (ahead.left + ahead.right) : ahead.centre;
  // Waiting without information, the subject has no goal of its own: it goes where it
  // estimates the partner wants to go (within the branches), so it does not resist a
  // partner who knows the way. Informed, it holds the centre until it decides.
  if (state_ == State::kWaiting && side_ == 0)
    return centre + std::clamp(partner_goal_now() - centre, -ctx_.x_max, ctx_.x_max);
  return centre;  // undecided: between the branches
}

// The estimate is of the partner's goal a haptic delay ago; the subject's command takes an
// activation time to act. A forward model bridges both (Miall & Wolpert 1996): the goal
// extrapolated by its estimated velocity over the subject's own delays.
double Human::partner_goal_now() const {
  return partner_.goal() + partner_.goal_velocity() * (traits_.haptic_delay + traits_.activation_tau);
}

double Human::act(const Observation& obs) {
  const double t = obs.time, dt = ctx_.dt;
  const Screen& screen = *obs.screen;
  const double cursor = seen_cursor_.push(obs.cursor);
  const double cursor_before = seen_cursor_before_.push(obs.cursor);  // the same, kMotionWindow earlier
  // Touch: the force on the finger, with the noise of force perception, and the hand's
  // own position, both through the haptic delay; from them, the partner's goal.
  const double felt = felt_force_.push(obs.handle_force + traits_.force_acuity * rng_.normal());
  const double felt_hand = felt_hand_.push(obs.hand_position);
  if (!ctx_.told_alone) partner_.update(felt_hand, felt);

  switch (state_) {
    case State::kTrack: {
      // Look for the next fork on the screen; the CHOICE starts the straight part before it.
      const ChoiceGeometry choice = screen.choice_geometry();
      if (fork_ <= t && std::fmod(t, kForkRescan) < dt) {
        const std::optional<double> f = next_fork(screen, t);
        fork_ = f && *f > t ? *f : 0.0;
      }
      if (fork_ > t && t >= fork_ - choice.straight) {
        cursor_at_start_ = cursor;
        const double draw = std::max(0.05, rng_.normal(traits_.start_mean, traits_.start_sd));
        start_time_ = fork_ - choice.straight + draw;
        const Side told = screen.highlight(fork_ + 0.5 * choice.fork_transition);  // a row inside the fork
        side_ = told == Side::kLeft ? -1 : told == Side::kRight ? 1 : 0;
        if (ctx_.told_alone) {
          // Alone, there is nobody to tell or to wait for: the subject picks its branch
          // (its highlight, or either one without information) and tracks it as drawn,
          // as it tracks a BODY part. The initiative process below is the dyad's.
          if (side_ == 0) side_ = rng_.bernoulli(0.5) ? 1 : -1;
          set_state(State::kTrackingBranch, told != Side::kNone ? "alone, informed" : "alone, no information: own choice");
          break;
        }
        if (side_ == 0) start_time_ += traits_.uninformed_wait;
        set_state(State::kWaiting, side_ ? "choice ahead, informed" : "choice ahead, no information");
      }
      break;
    }
    case State::kWaiting: {
      // Partner initiative: its estimated goal has left the centre line, and goes beyond
      // where the subject itself aims (a partner that only follows the subject's own
      // wander is not taking an initiative). Without information the subject aims where
      // the partner goes, so then only the centre line counts.
      // (The estimate as felt, without the forward model's extrapolation: a velocity
      // estimate amplifies noise, and the BODY part just before the CHOICE leaves speed
      // in it.)
      const double centre = screen.path(t).centre, felt_goal = partner_.goal();
      const double off_centre = felt_goal - centre, off_own = felt_goal - (side_ == 0 ? centre : intent_);
      // Both beyond the threshold, on the same side: the smaller of the two counts.
      const double goal = off_centre * off_own <= 0.0                    ? 0.0
                          : std::abs(off_centre) < std::abs(off_own) ? off_centre
                                                                     : off_own;
      const int partner = std::abs(goal) > traits_.detect_fraction * ctx_.x_max ? (goal > 0 ? 1 : -1) : 0;
      if (partner != 0) {
        // The partner took the initiative before the subject did: it joins the movement
        // under way with a quick catch-up reach, also against its own highlight. The first
        // to move decides (the paper's 1C predicts the dyad's choice); conflicts arise when
        // both have started before either notices the other, and the yield rule settles them.
        move_to(partner, t, obs, traits_.follow_time);
        set_state(State::kFollowing, side_ == 0         ? "partner initiative, no information"
                                     : partner == side_ ? "partner initiative, own side"
                                                        : "partner initiative against own side: gives way");
      } else if (t >= start_time_) {
        const bool informed = side_ != 0;
        move_to(informed ? side_ : (rng_.bernoulli(0.5) ? 1 : -1), t, obs, traits_.movement_time);
        set_state(State::kLeading, informed ? "start time" : "no information: own choice");
      }
      break;
    }
    case State::kLeading:
    case State::kFollowing: {
      // Conflict: the cursor does not come its way although it keeps pushing hard toward
      // its side: it gives way (once, and then it is done negotiating).
      const bool arrived = (cursor - cursor_at_start_) * side_ >= traits_.detect_fraction * ctx_.x_max;
      const bool coming = (cursor - cursor_before) * side_ > kComingSpeed * kMotionWindow;
      const bool stuck = !arrived && !coming;
      yield_timer_ = stuck && felt * side_ > traits_.yield_force ? yield_timer_ + dt : 0.0;
      if (yield_timer_ >= traits_.yield_time) {
        move_to(-side_, t, obs, traits_.follow_time);
        set_state(State::kDone, "yielded under force");
      }
      [[fallthrough]];
    }
    case State::kDone:
    case State::kTrackingBranch:
      if (!screen.path(t).forked && t > fork_) {
        reach_.reset();
        set_state(State::kTrack, "choice over");
      }
      break;
  }

  // The seen tracking error (the path under the cursor, as seen a visual delay ago). During
  // a reach the subject aims at its branch, not at the path it is leaving: no correction.
  const bool reaching = reach_ && !reach_->done(t);
  if (!reaching) {
    const PathSample under = screen.path(t - traits_.visual_delay);
    const bool committed = state_ == State::kLeading || state_ == State::kFollowing || state_ == State::kDone;
    // Committed, it aims at its branch: where the branch will be, from the commitment (also
    // before the fork: it does not pull back to the centre line it has left on purpose) to
    // the end of the fork's opening, the branch itself afterwards (hold and merge).
    const double seen_at = t - traits_.visual_delay;
    double target = under.forked ? 0.5 * (under.left + under.right) : under.centre;
    if (committed)
      target = seen_at < fork_ + screen.choice_geometry().fork_transition ? side_ * ctx_.x_max : branch(under, side_);
    if (state_ == State::kTrackingBranch) target = branch(under, side_);
    correction_ += dt * (traits_.feedback_gain * (target - cursor) - kCorrectionLeak * correction_);
  }

  // Equilibrium-point control: the intent (the neural command) passes through muscle
  // activation; the hand's impedance acts on it mechanically, without that lag (a lagged
  // stiffness would be unstable). The elastic force is limited, the damping is not.
  // Exact discretization of an Ornstein-Uhlenbeck wander of SD intent_noise.
  const double a = std::exp(-dt / kWanderTime);
  wander_ = a * wander_ + traits_.intent_noise * std::sqrt(1.0 - a * a) * rng_.normal();
  intent_ = intended_position(t, screen) + correction_ + wander_;
  equilibrium_ += (1.0 - std::exp(-dt / traits_.activation_tau)) * (intent_ - equilibrium_);
  double f = std::clamp(traits_.stiffness * (equilibrium_ - obs.hand_position), -traits_.force_limit,
                        traits_.force_limit);
  f += (traits_.noise_floor + traits_.noise_fraction * std::abs(f)) * rng_.normal();
  force_ = f - traits_.damping * obs.hand_velocity;
  return force_;
}

}  // namespace dyadsim::agents
