#pragma once
/// The pantograph's circular reference (thesis 5.3.2: radius 20 mm about cw, one revolution per
/// 2.5 s), with a smooth start.
///
///   x_ref(t) = centre + rho(t) (cos theta, sin theta),   theta = phase + 2 pi t / period,
///
/// counter-clockwise. The thesis homes the end effector to cw before every run, so a circle
/// that started at full radius would ask for a 20 mm step at t = 0. Instead the radius grows
/// from 0 to `radius` over `ramp_time` along the quintic smoothstep
///
///   rho(t) = radius S(t / ramp_time),   S(u) = 10 u^3 - 15 u^4 + 6 u^5  (S = 1 for u >= 1),
///
/// whose value, rate and acceleration vanish at u = 0 and whose rate and acceleration vanish at
/// u = 1: the reference leaves cw at rest and joins the circle without a jump in position,
/// velocity or acceleration (the path is a short outward spiral). ramp_time = 0 gives the bare
/// circle, which starts at centre + radius (cos phase, sin phase) with speed 2 pi radius / period.

#include <Eigen/Core>

namespace bps {

struct CircleReferencePoint {
  Eigen::Vector2d position;      ///< m
  Eigen::Vector2d velocity;      ///< m/s
  Eigen::Vector2d acceleration;  ///< m/s^2
};

struct CircleReference {
  Eigen::Vector2d centre{0.0, 0.22514};  ///< m, the thesis' cw
  double radius = 0.02;                  ///< m
  double period = 2.5;                   ///< s per revolution (> 0)
  double ramp_time = 0.5;                ///< s for the radius to grow from 0 (>= 0)
  double phase = 0.0;                    ///< rad, the angle of the point at t = 0

  /// Position, velocity and acceleration at time t (s); t < 0 is treated as t = 0.
  CircleReferencePoint Evaluate(double t) const;
};

}  // namespace bps
