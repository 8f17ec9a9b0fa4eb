// PantographParameters: its validity check and the quantities derived from it.

#include <cmath>
#include <numbers>
#include <string>

#include "plants/pantograph/pantograph.h"

namespace bps {

namespace {

// Sets *error to "name: message" and returns false, so that checks read as one line each.
// "name: message" into `error`, the bare name ("geometry.l1", "dt") into `field`.
bool Fail(std::string* error, std::string* field, const char* name, const std::string& message) {
  if (error) *error = std::string(name) + ": " + message;
  if (field) *field = name;
  return false;
}

bool Finite(double x) { return std::isfinite(x); }

}  // namespace

FiveBarMassProperties PantographParameters::MassProperties(double scale) const {
  const FiveBarGeometry& g = geometry;
  // Uniform bars: a proximal bar of mass m and length l has m l^2 / 3 about its motor axis, a
  // distal bar its centre of mass at l / 2 and m l^2 / 12 about it.
  FiveBarMassProperties m;
  m.proximal_inertia_left = scale * (proximal_mass_left * g.l1 * g.l1 / 3.0 + motor_inertia);
  m.proximal_inertia_right = scale * (proximal_mass_right * g.l2 * g.l2 / 3.0 + motor_inertia);
  m.distal_mass_left = scale * distal_mass_left;
  m.distal_mass_right = scale * distal_mass_right;
  m.distal_com_left = 0.5 * g.l3;
  m.distal_com_right = 0.5 * g.l4;
  m.distal_inertia_left = scale * distal_mass_left * g.l3 * g.l3 / 12.0;
  m.distal_inertia_right = scale * distal_mass_right * g.l4 * g.l4 / 12.0;
  m.end_effector_mass = scale * end_effector_mass;
  return m;
}

CircleReference PantographParameters::Reference() const {
  CircleReference reference;
  reference.centre = {reference_center_x, reference_center_y};
  reference.radius = reference_radius;
  reference.period = reference_period;
  reference.ramp_time = reference_ramp_time;
  reference.phase = reference_phase;
  return reference;
}

bool PantographParameters::IsValid(std::string* error, std::string* field_name) const {
  const FiveBarGeometry& g = geometry;
  const struct {
    const char* name;
    double value;
  } lengths[] = {
      {"geometry.l1", g.l1}, {"geometry.l2", g.l2}, {"geometry.l3", g.l3}, {"geometry.l4", g.l4}};
  for (const auto& length : lengths) {
    if (!(length.value > 0.0) || !Finite(length.value)) {
      return Fail(error, field_name, length.name, "must be a positive length (m)");
    }
  }
  if (!(g.base >= 0.0) || !Finite(g.base)) return Fail(error, field_name, "geometry.base", "must be >= 0 (m)");
  const struct {
    const char* name;
    double value;
  } non_negative[] = {
      {"proximal_mass_left", proximal_mass_left},   {"proximal_mass_right", proximal_mass_right},
      {"distal_mass_left", distal_mass_left},       {"distal_mass_right", distal_mass_right},
      {"end_effector_mass", end_effector_mass},     {"motor_inertia", motor_inertia},
      {"joint_friction", joint_friction},           {"reference_radius", reference_radius},
      {"reference_ramp_time", reference_ramp_time}, {"model_friction_scale", model_friction_scale}};
  for (const auto& field : non_negative) {
    if (!(field.value >= 0.0) || !Finite(field.value)) {
      return Fail(error, field_name, field.name, "must be finite and >= 0");
    }
  }
  const FiveBarMassProperties mass = MassProperties();
  if (!(mass.proximal_inertia_left > 0.0) || !(mass.proximal_inertia_right > 0.0)) {
    // T >= 1/2 (I1 q1_dot^2 + I2 q2_dot^2), so positive proximal inertias make M_a positive
    // definite; without them it can be singular.
    return Fail(error, field_name, "motor_inertia",
                "the proximal links and motors must have a positive inertia (a mass or a "
                "motor inertia > 0)");
  }
  if (!(torque_limit > 0.0)) return Fail(error, field_name, "torque_limit", "must be > 0 (N m)");
  if (!(dt > 0.0) || !Finite(dt)) return Fail(error, field_name, "dt", "must be > 0 (s)");
  if (!(reference_period > 0.0) || !Finite(reference_period)) {
    return Fail(error, field_name, "reference_period", "must be > 0 (s)");
  }
  if (!Finite(reference_phase)) return Fail(error, field_name, "reference_phase", "must be finite (rad)");
  if (!(model_mass_scale > 0.0) || !Finite(model_mass_scale)) {
    return Fail(error, field_name, "model_mass_scale", "must be > 0");
  }
  if (!(singularity_margin >= 0.0 && singularity_margin < 1.0)) {
    return Fail(error, field_name, "singularity_margin", "must be in [0, 1)");
  }
  if (!(workspace_x_min < workspace_x_max) || !Finite(workspace_x_min) ||
      !Finite(workspace_x_max)) {
    return Fail(error, field_name, "workspace_x_max", "must be finite and > workspace_x_min");
  }
  if (!(workspace_y_min < workspace_y_max) || !Finite(workspace_y_min) ||
      !Finite(workspace_y_max)) {
    return Fail(error, field_name, "workspace_y_max", "must be finite and > workspace_y_min");
  }
  if (!Finite(reference_center_x) || !Finite(reference_center_y)) {
    return Fail(error, field_name, "reference_center_x", "the centre must be finite (m)");
  }
  // The reference stays in the disc of its radius about the centre (the ramp is a spiral
  // inside it). The box is convex, so the circle inside the box puts the disc inside; the
  // reach and the singularity margin are checked on the centre and on rings of the disc.
  if (reference_center_x - reference_radius < workspace_x_min ||
      reference_center_x + reference_radius > workspace_x_max ||
      reference_center_y - reference_radius < workspace_y_min ||
      reference_center_y + reference_radius > workspace_y_max) {
    return Fail(error, field_name, "reference_radius", "the reference circle leaves the workspace box");
  }
  constexpr int kAngles = 64;
  for (double fraction : {0.0, 0.5, 1.0}) {
    for (int i = 0; i < kAngles; ++i) {
      const double angle = 2.0 * std::numbers::pi * i / kAngles;
      const Eigen::Vector2d x(reference_center_x + fraction * reference_radius * std::cos(angle),
                              reference_center_y + fraction * reference_radius * std::sin(angle));
      double q1 = 0.0, q2 = 0.0;
      if (!FiveBarInverseKinematics(g, x, &q1, &q2)) {
        return Fail(error, field_name, "reference_center_x", "the reference is out of the linkage's reach");
      }
      if (!(FiveBarConditionSine(g, q1, q2) > singularity_margin)) {
        return Fail(error, field_name, "reference_center_x",
                    "the reference passes within singularity_margin of a singularity");
      }
    }
  }
  return true;
}

}  // namespace bps
