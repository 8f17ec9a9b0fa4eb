#include "plants/pantograph/circle_reference.h"

#include <cmath>
#include <numbers>

namespace bps {

CircleReferencePoint CircleReference::Evaluate(double t) const {
  t = t > 0.0 ? t : 0.0;
  const double omega = 2.0 * std::numbers::pi / period;
  const double theta = phase + omega * t;
  const Eigen::Vector2d radial(std::cos(theta), std::sin(theta));
  const Eigen::Vector2d tangential(-radial.y(), radial.x());
  // rho and its first two time derivatives (the smoothstep S and S', S'' scaled by 1/T, 1/T^2).
  double rho = radius, rho_dot = 0.0, rho_dd = 0.0;
  if (t < ramp_time) {
    const double u = t / ramp_time;
    const double one_minus_u = 1.0 - u;
    rho = radius * u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
    rho_dot = radius * 30.0 * u * u * one_minus_u * one_minus_u / ramp_time;
    rho_dd = radius * 60.0 * u * one_minus_u * (1.0 - 2.0 * u) / (ramp_time * ramp_time);
  }
  // d/dt of rho (cos theta, sin theta), twice.
  CircleReferencePoint point;
  point.position = centre + rho * radial;
  point.velocity = rho_dot * radial + rho * omega * tangential;
  point.acceleration = (rho_dd - rho * omega * omega) * radial + 2.0 * rho_dot * omega * tangential;
  return point;
}

}  // namespace bps
