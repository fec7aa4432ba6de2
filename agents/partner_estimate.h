// Perception of the partner's intent: where does the partner want the handle to go?
//
// Physically coupled partners estimate each other's goal from the force they feel and
// the motion they make together (Takagi, Ganesh, Yoshioka, Kawato & Burdet 2017, "Physically
// interacting individuals estimate the partner's goal to enhance their movements", Nature
// Human Behaviour 1:0054). Here a subject assumes its partner is a hand like its own: an
// impedance of its own stiffness k around an intended position g. Through a stiff coupling
// (the handles move together) the partner's force is the opposite of the subject's own
// finger force f, so
//     g = x − f / k
// where x is the subject's own hand. Each tick this is measured, through the haptic
// delay, with the felt force's perceptual noise, and a Kalman filter over (g, ġ) with
// white-noise acceleration (a partner that starts and stops reaches) smooths it.
//
// Units SI. No trait is fitted to a finding here: the measurement noise is the subject's
// force acuity, the process noise the acceleration of a reach like the subject's own.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace dyadsim::agents {

class PartnerEstimate {
 public:
  // stiffness: N/m, the impedance the subject assumes for its partner (its own).
  // force_noise: N, SD of the felt force's perceptual noise (force acuity).
  // accel_sd: m/s², SD of the partner's goal acceleration (white noise), dt: s.
  PartnerEstimate(double stiffness, double force_noise, double accel_sd, double dt);

  // One tick: the subject's own hand position (m) and the force it feels (N, its own
  // finger force on the handle, + = rightward), both as perceived now (delayed).
  void update(double hand, double felt_force);

  double goal() const { return x_(0); }           // m, the partner's estimated intended position
  double goal_velocity() const { return x_(1); }  // m/s
  double goal_sd() const { return std::sqrt(P_(0, 0)); }  // m, its posterior SD

 private:
  double k_, r_, dt_;
  Eigen::Matrix2d F_, Q_, P_;
  Eigen::Vector2d x_;
  bool primed_ = false;
};

}  // namespace dyadsim::agents
