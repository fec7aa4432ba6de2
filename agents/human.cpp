#include "agents/human.h"

#include <algorithm>
#include <cmath>

#include "agents/screen_scan.h"

namespace dyadsim::agents {

namespace {

constexpr double kChoiceLead = 1.0;       // s: the CHOICE starts 1 s before the fork (paper)
constexpr double kCorrectionLeak = 1.0;   // 1/s: the visual correction forgets slowly
constexpr double kForkRescan = 0.1;       // s: how often to look for a fork when none is visible
constexpr double kWanderTime = 0.3;       // s: correlation time of the intent's wander
// Touch adapts: a steady force fades from perception (slowly adapting afferents still
// decay over a fraction of a second), so a partner's initiative is felt as a change of the
// handle force against its recent level, not against its level at the CHOICE start. This
// keeps the partners' slow tug of BODY tracking from reading as an initiative.
constexpr double kForceAdaptation = 0.5;  // s: time constant of that recent level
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
      felt_force_(traits.haptic_delay, ctx.dt) {}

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
    if (reach_ && !reach_->done(t)) return reach_->at(t);
    // Arrived, it holds its branch: at X_MAX until the branch has opened there (before and
    // during the opening, as the visual correction below), then the branch as drawn.
    return t + traits_.lead < fork_ + 1.0 ? side_ * ctx_.x_max : branch(ahead, side_);
  }
  return ahead.forked ? 0.5 * (ahead.left + ahead.right) : ahead.centre;  // undecided: between the branches
}

double Human::act(const Observation& obs) {
  const double t = obs.time, dt = ctx_.dt;
  const Screen& screen = *obs.screen;
  const double cursor = seen_cursor_.push(obs.cursor);
  const double cursor_before = seen_cursor_before_.push(obs.cursor);  // the same, kMotionWindow earlier
  const double felt = felt_force_.push(obs.handle_force);

  switch (state_) {
    case State::kTrack: {
      // Look for the next fork on the screen; the CHOICE starts 1 s before it.
      if (fork_ <= t && std::fmod(t, kForkRescan) < dt) {
        const std::optional<double> f = next_fork(screen, t);
        fork_ = f && *f > t ? *f : 0.0;
      }
      if (fork_ > t && t >= fork_ - kChoiceLead) {
        cursor_at_start_ = cursor;
        felt_level_ = felt;
        const double draw = std::max(0.05, rng_.normal(traits_.start_mean, traits_.start_sd));
        start_time_ = fork_ - kChoiceLead + draw;
        const Side told = screen.highlight(fork_ + 0.2);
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
      // Partner initiative, seen on the cursor or felt through the handle: its side.
      const double moved = cursor - cursor_at_start_;
      int partner = 0;
      bool partner_seen = false;
      std::string_view how;
      const double speed = (cursor - cursor_before) / kMotionWindow;  // seen cursor speed
      if (!ctx_.told_alone && (std::abs(moved) > traits_.detect_fraction * ctx_.x_max ||
                               (std::abs(speed) > traits_.detect_speed && moved * speed > 0))) {
        partner = moved > 0 ? 1 : -1;
        partner_seen = true;
        how = "partner initiative seen";
      } else if (!ctx_.told_alone && std::abs(felt - felt_level_) > traits_.detect_force) {
        // A pull by the partner shows as a change of the force it holds the handle with.
        partner = felt > felt_level_ ? -1 : 1;
        how = "partner initiative felt";
      }
      felt_level_ += dt / kForceAdaptation * (felt - felt_level_);
      if (partner != 0 && (side_ == 0 || partner == side_)) {
        // The partner goes where it would go, or it has no information: it joins the
        // movement under way with a quick catch-up reach.
        move_to(partner, t, obs, traits_.follow_time);
        set_state(State::kFollowing, how);
      } else if (partner_seen) {
        // The cursor goes against what its screen shows: it insists on its side at once.
        // The conflict is settled by the yield rule below, not by who saw whom. A push
        // only felt against its side is not acted upon (force alone is ambiguous: its own
        // intent's wander changes it too); its impedance resists it meanwhile.
        move_to(side_, t, obs, traits_.movement_time);
        set_state(State::kLeading, "partner initiative seen against own side: insists");
      } else if (t >= start_time_) {  // (also when a push was felt against its side)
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
      if (!screen.path(t).forked && t > fork_ + 0.5) {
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
    // the first second after the fork, the branch itself afterwards (hold and merge).
    const double seen_at = t - traits_.visual_delay;
    double target = under.forked ? 0.5 * (under.left + under.right) : under.centre;
    if (committed) target = seen_at < fork_ + 1.0 ? side_ * ctx_.x_max : branch(under, side_);
    if (state_ == State::kTrackingBranch) target = branch(under, side_);
    correction_ += dt * (traits_.feedback_gain * (target - cursor) - kCorrectionLeak * correction_);
  }

  // Equilibrium-point control: the intent (the neural command) passes through muscle
  // activation; the hand's impedance acts on it mechanically, without that lag (a lagged
  // stiffness would be unstable). The elastic force is limited, the damping is not.
  // Exact discretization of an Ornstein-Uhlenbeck wander of SD intent_noise.
  const double a = std::exp(-dt / kWanderTime);
  wander_ = a * wander_ + traits_.intent_noise * std::sqrt(1.0 - a * a) * rng_.normal();
  const double intent = intended_position(t, screen) + correction_ + wander_;
  equilibrium_ += (1.0 - std::exp(-dt / traits_.activation_tau)) * (intent - equilibrium_);
  double f = std::clamp(traits_.stiffness * (equilibrium_ - obs.hand_position), -traits_.force_limit,
                        traits_.force_limit);
  f += (traits_.noise_floor + traits_.noise_fraction * std::abs(f)) * rng_.normal();
  force_ = f - traits_.damping * obs.hand_velocity;
  return force_;
}

}  // namespace dyadsim::agents
