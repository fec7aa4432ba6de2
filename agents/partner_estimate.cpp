#include "agents/partner_estimate.h"

#include <cmath>

namespace dyadsim::agents {

namespace {
// (m/s)²: the goal's speed before anything is known of it, about the peak speed of a
// half-second reach over the 25 mm of X_MAX (1.875 · 0.025 / 0.5 ≈ 0.1 m/s).
constexpr double kVelocityVariance = 0.1 * 0.1;
}  // namespace

PartnerEstimate::PartnerEstimate(double stiffness, double force_noise, double accel_sd, double dt)
    : k_(stiffness), r_(std::pow(force_noise / stiffness, 2)), dt_(dt) {
  F_ << 1.0, dt, 0.0, 1.0;
  // Discrete white-noise acceleration: Q = σa² [dt⁴/4, dt³/2; dt³/2, dt²].
  const double q = accel_sd * accel_sd;
  Q_ << q * std::pow(dt, 4) / 4, q * std::pow(dt, 3) / 2, q * std::pow(dt, 3) / 2, q * dt * dt;
  x_.setZero();
  P_.setZero();
}

void PartnerEstimate::update(double hand, double felt_force) {
  const double y = hand - felt_force / k_;  // m, the measured partner goal
  if (!primed_) {
    // Start at the first measurement, as uncertain as one measurement.
    x_ << y, 0.0;
    P_ << r_, 0.0, 0.0, kVelocityVariance;
    primed_ = true;
    return;
  }
  x_ = F_ * x_;
  P_ = F_ * P_ * F_.transpose() + Q_;
  // Scalar measurement of the goal: H = [1 0].
  const double s = P_(0, 0) + r_;
  const Eigen::Vector2d gain = P_.col(0) / s;
  x_ += gain * (y - x_(0));
  P_ -= gain * P_.row(0);
}

}  // namespace dyadsim::agents
