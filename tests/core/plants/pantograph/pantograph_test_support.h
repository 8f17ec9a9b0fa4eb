#pragma once
// Helpers shared by the pantograph tests (pantograph_test.cpp, pantograph_dynamics_test.cpp).

#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "plants/pantograph/pantograph.h"

namespace bps::pantograph_test {

inline constexpr double kPi = 3.14159265358979323846;  // not <numbers>: moc parses the tests
inline constexpr double kL = 0.22514;                  // the thesis' link length (m)
using State = std::array<double, PantographPlant::kStateDim>;
using P = PantographPlant;

// A general five-bar (unequal links, 80 mm base) tracking the same circle about (0, 0.30) m.
inline PantographParameters GeneralParameters() {
  PantographParameters p;
  p.geometry = {0.20, 0.18, 0.26, 0.25, 0.08};
  p.reference_center_y = 0.30;
  p.workspace_x_min = -0.10;
  p.workspace_x_max = 0.10;
  p.workspace_y_min = 0.25;
  p.workspace_y_max = 0.36;
  return p;
}

// No friction, no control (plain PD with a = 0 applies tau = 0), and a box that never ends
// the run: the free linkage, for the conservation tests.
inline PantographParameters Free(PantographParameters p) {
  p.joint_friction = 0.0;
  p.control_law = PantographControlLaw::kPlainPd;
  p.workspace_x_min = p.workspace_y_min = -1.0;
  p.workspace_x_max = p.workspace_y_max = 1.0;
  return p;
}

inline State MakeState(const PantographPlant& plant, double q1, double q2, double w1, double w2,
                       double t = 0.0) {
  State s;
  plant.MakeState(q1, q2, w1, w2, t, s.data());
  return s;
}

// Joint configurations about a plant's home: a 5 x 5 grid of +-0.15 rad, with rates.
inline std::vector<State> StatesAboutHome(const PantographPlant& plant) {
  std::vector<State> states;
  const Eigen::Vector2d home = plant.HomeAngles();
  for (int i = -2; i <= 2; ++i) {
    for (int j = -2; j <= 2; ++j) {
      states.push_back(MakeState(plant, home.x() + 0.075 * i, home.y() + 0.075 * j, 0.9 - 0.4 * j,
                                 -1.2 + 0.3 * i));
    }
  }
  return states;
}

// Runs `steps` steps from s with a = policy(s); returns the states (s first) and stops at the
// first failure, which is then the last entry.
inline std::vector<State> Run(const PantographPlant& plant, State s, int steps,
                              const std::function<Eigen::Vector2d(const State&)>& policy,
                              bool* failed = nullptr) {
  Rng rng(1);
  std::vector<State> states{s};
  if (failed) *failed = false;
  for (int k = 0; k < steps; ++k) {
    const Eigen::Vector2d a = policy(s);
    State next;
    const bool ok = plant.Step(s.data(), a.data(), next.data(), rng);
    states.push_back(next);
    s = next;
    if (!ok) {
      if (failed) *failed = true;
      break;
    }
  }
  return states;
}

// a = Kp e + Kd e_dot per axis.
struct Gains {
  double kp_x, kp_y, kd_x, kd_y;
  Eigen::Vector2d operator()(const State& s) const {
    return {kp_x * s[P::kEx] + kd_x * s[P::kExDot], kp_y * s[P::kEy] + kd_y * s[P::kEyDot]};
  }
};

}  // namespace bps::pantograph_test
