#include "experiment/experiment_defaults.h"

namespace bps::internal {

void CheckKnownType(const std::string& type, const std::vector<std::string>& known,
                    const std::string& what, const std::string& path) {
  for (const std::string& name : known) {
    if (name == type) return;
  }
  std::string list;
  for (const std::string& name : known) list += (list.empty() ? "" : ", ") + name;
  throw ExperimentError(path, "unknown " + what + " '" + type + "' (known: " + list + ")");
}

const std::vector<CartPoleField>& CartPoleFields() {
  using P = CartPoleParameters;
  static const std::vector<CartPoleField> fields = {
      {"pole_mass", &P::pole_mass},
      {"cart_mass", &P::cart_mass},
      {"pole_length", &P::pole_length},
      {"cart_friction", &P::cart_friction},
      {"gravity", &P::gravity},
      {"dt", &P::dt},
      {"initial_phi_half_width", &P::initial_phi_half_width},
      {"initial_p_half_width", &P::initial_p_half_width},
      {"initial_phi_dot_half_width", &P::initial_phi_dot_half_width},
      {"initial_p_dot_half_width", &P::initial_p_dot_half_width},
  };
  return fields;
}

const std::vector<PantographField>& PantographFields() {
  using P = PantographParameters;
  using G = FiveBarGeometry;
  static const std::vector<PantographField> fields = {
      {"l1", nullptr, &G::l1},
      {"l2", nullptr, &G::l2},
      {"l3", nullptr, &G::l3},
      {"l4", nullptr, &G::l4},
      {"base", nullptr, &G::base},
      {"proximal_mass_left", &P::proximal_mass_left},
      {"proximal_mass_right", &P::proximal_mass_right},
      {"distal_mass_left", &P::distal_mass_left},
      {"distal_mass_right", &P::distal_mass_right},
      {"end_effector_mass", &P::end_effector_mass},
      {"motor_inertia", &P::motor_inertia},
      {"joint_friction", &P::joint_friction},
      {"torque_limit", &P::torque_limit},
      {"workspace_x_min", &P::workspace_x_min},
      {"workspace_x_max", &P::workspace_x_max},
      {"workspace_y_min", &P::workspace_y_min},
      {"workspace_y_max", &P::workspace_y_max},
      {"reference_center_x", &P::reference_center_x},
      {"reference_center_y", &P::reference_center_y},
      {"reference_radius", &P::reference_radius},
      {"reference_period", &P::reference_period},
      {"reference_ramp_time", &P::reference_ramp_time},
      {"reference_phase", &P::reference_phase},
      {"singularity_margin", &P::singularity_margin},
      {"dt", &P::dt},
      {"model_mass_scale", &P::model_mass_scale},
      {"model_friction_scale", &P::model_friction_scale},
  };
  return fields;
}

std::string ControlLawName(PantographControlLaw law) {
  return law == PantographControlLaw::kPlainPd ? "plain_pd" : "computed_torque";
}

Eigen::MatrixXd CartPoleQ() {
  return Eigen::Vector4d(12.0, 1.25, 2.0, 0.25).asDiagonal();
}

Eigen::MatrixXd CartPoleC() { return Eigen::MatrixXd::Constant(1, 1, 0.01); }

std::vector<BoxBoundSpec> CartPoleRegionBox() {
  return {{"phi", -kCartPoleAngleLimit, kCartPoleAngleLimit},
          {"p", -kCartPolePositionLimit, kCartPolePositionLimit}};
}

std::vector<BoxBoundSpec> CartPoleAbsoluteBox() {
  // The thesis uses the absolute reward (eq. 5.9) in 5.1 for a controller of the pole angle
  // alone and gives no region; its weights ignore p. We end the episode when the pole falls
  // past the same 12 deg as the interval reward and leave the cart position free, since the
  // reward does not weigh it. A file can add "p" to the box.
  return {{"phi", -kCartPoleAngleLimit, kCartPoleAngleLimit}};
}

std::vector<double> CartPoleStateWeights() { return {3.0, 0.85, 0.0, 0.0}; }

std::vector<double> CartPoleActionWeights() { return {0.1}; }

Eigen::MatrixXd CartPoleProposalCov() {
  return Eigen::Vector4d(10.0, 1.0, 1.0, 1.0).asDiagonal();
}

Eigen::MatrixXd FuzzyProposalCov() {
  // The thesis tunes the fuzzy controller by gradients only and gives no Sigma_q. Near zero the
  // controller acts like the linear gain u = (C / E) k_e phi + (C / D) k_d phi_dot, i.e.
  // 6.4 k_e phi + 12.7 k_d phi_dot with the defaults; balancing gains of 15-40 N/rad and
  // 2-5 N s/rad mean k_e of 2-6 and k_d of 0.15-0.4. Steps of sd 1 and 0.32 cross that range
  // in a few accepted moves without leaping past it.
  return Eigen::Vector2d(1.0, 0.1).asDiagonal();
}

}  // namespace bps::internal
