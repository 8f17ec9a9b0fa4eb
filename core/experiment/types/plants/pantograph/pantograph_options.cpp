// The pantograph's option-schema rows (thesis 5.3.2, chapter 6; SPEC.md 3.2). Values quoted
// are PantographParameters' defaults; masses and motor data are the project's plausible
// choices, not the thesis'.
#include "experiment/types/plants/pantograph/pantograph_options.h"

// See cart_pole_type.cpp: lupdate extracts the strings by this macro's name.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps::internal {

namespace {

using Kind = OptionEditorKind;

OptionEntry Length(const char* key, const char* label, const char* tooltip) {
  return {key, label, "m", tooltip, Kind::kNumber, 0};
}

// A position in the plane (may be negative).
OptionEntry Coordinate(const char* key, const char* label, const char* tooltip) {
  return {key, label, "m", tooltip, Kind::kNumber};
}

}  // namespace

const std::vector<std::string>& ControlLawNames() {
  static const std::vector<std::string> names = {"computed_torque", "plain_pd"};
  return names;
}

const std::vector<OptionEntry>& PantographOptionRows() {
  static const std::vector<OptionEntry> rows = {
      Length("plant.l1", QT_TRANSLATE_NOOP("OptionSchema", "Left proximal link"),
             QT_TRANSLATE_NOOP("OptionSchema", "l1, driven by motor 1 (thesis 5.3.2: 225.14 mm).")),
      Length("plant.l2", QT_TRANSLATE_NOOP("OptionSchema", "Right proximal link"),
             QT_TRANSLATE_NOOP("OptionSchema", "l2, driven by motor 2 (thesis 5.3.2: 225.14 mm).")),
      Length("plant.l3", QT_TRANSLATE_NOOP("OptionSchema", "Left distal link"),
             QT_TRANSLATE_NOOP("OptionSchema", "l3 (thesis 5.3.2: 225.14 mm).")),
      Length("plant.l4", QT_TRANSLATE_NOOP("OptionSchema", "Right distal link"),
             QT_TRANSLATE_NOOP("OptionSchema", "l4 (thesis 5.3.2: 225.14 mm).")),
      Length("plant.base", QT_TRANSLATE_NOOP("OptionSchema", "Base length"),
             QT_TRANSLATE_NOOP("OptionSchema",
                               "Distance between the motor axes (the thesis neglects it: 0).")),
      {"plant.proximal_mass_left",
       QT_TRANSLATE_NOOP("OptionSchema", "Left proximal mass"), "kg",
       QT_TRANSLATE_NOOP("OptionSchema", "Uniform bar (not in the thesis: 0.10 kg)."),
       Kind::kNumber, 0},
      {"plant.proximal_mass_right",
       QT_TRANSLATE_NOOP("OptionSchema", "Right proximal mass"), "kg",
       QT_TRANSLATE_NOOP("OptionSchema", "Uniform bar (not in the thesis: 0.10 kg)."),
       Kind::kNumber, 0},
      {"plant.distal_mass_left", QT_TRANSLATE_NOOP("OptionSchema", "Left distal mass"),
       "kg", QT_TRANSLATE_NOOP("OptionSchema", "Uniform bar (not in the thesis: 0.06 kg)."),
       Kind::kNumber, 0},
      {"plant.distal_mass_right",
       QT_TRANSLATE_NOOP("OptionSchema", "Right distal mass"), "kg",
       QT_TRANSLATE_NOOP("OptionSchema", "Uniform bar (not in the thesis: 0.06 kg)."),
       Kind::kNumber, 0},
      {"plant.end_effector_mass",
       QT_TRANSLATE_NOOP("OptionSchema", "End-effector mass"), "kg",
       QT_TRANSLATE_NOOP("OptionSchema", "Point mass of the handle and bearing at Q (0.02 kg)."),
       Kind::kNumber, 0},
      {"plant.motor_inertia", QT_TRANSLATE_NOOP("OptionSchema", "Motor inertia"),
       "kg m²",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Rotor and capstan reflected to each joint (1.35e-3 kg m²)."),
       Kind::kNumber, 0},
      {"plant.joint_friction", QT_TRANSLATE_NOOP("OptionSchema", "Joint friction"),
       "N m s/rad",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Viscous friction at each motor joint (0.002; the setup of 6.1 is "
                         "built for low friction)."),
       Kind::kNumber, 0},
      {"plant.torque_limit", QT_TRANSLATE_NOOP("OptionSchema", "Torque limit"), "N m",
       QT_TRANSLATE_NOOP("OptionSchema", "Each motor's torque saturates at +-this (1 N m)."),
       Kind::kNumber, 0},
      Coordinate("plant.workspace_x_min", QT_TRANSLATE_NOOP("OptionSchema", "Workspace x min"),
             QT_TRANSLATE_NOOP("OptionSchema",
                               "Leaving the workspace box is a failure (eq. 5.18: -150 mm).")),
      Coordinate("plant.workspace_x_max", QT_TRANSLATE_NOOP("OptionSchema", "Workspace x max"),
             QT_TRANSLATE_NOOP("OptionSchema", "Eq. (5.18): 150 mm.")),
      Coordinate("plant.workspace_y_min", QT_TRANSLATE_NOOP("OptionSchema", "Workspace y min"),
             QT_TRANSLATE_NOOP("OptionSchema", "Eq. (5.18): 25 mm below cw.")),
      Coordinate("plant.workspace_y_max", QT_TRANSLATE_NOOP("OptionSchema", "Workspace y max"),
             QT_TRANSLATE_NOOP("OptionSchema", "Eq. (5.18): 70 mm above cw.")),
      {"plant.reference_center_x", QT_TRANSLATE_NOOP("OptionSchema", "Circle centre x"),
       "m", QT_TRANSLATE_NOOP("OptionSchema", "cw, the circle's centre (0)."), Kind::kNumber},
      {"plant.reference_center_y", QT_TRANSLATE_NOOP("OptionSchema", "Circle centre y"),
       "m", QT_TRANSLATE_NOOP("OptionSchema", "cw (225.14 mm, the home point)."), Kind::kNumber},
      Length("plant.reference_radius", QT_TRANSLATE_NOOP("OptionSchema", "Circle radius"),
             QT_TRANSLATE_NOOP("OptionSchema", "Thesis 5.3.2: 20 mm.")),
      {"plant.reference_period", QT_TRANSLATE_NOOP("OptionSchema", "Circle period"), "s",
       QT_TRANSLATE_NOOP("OptionSchema", "One revolution per 2.5 s (thesis 5.3.2)."),
       Kind::kNumber, 0},
      {"plant.reference_ramp_time", QT_TRANSLATE_NOOP("OptionSchema", "Radius ramp"),
       "s",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "The radius grows over this time so the run starts at cw at rest "
                         "(0.5 s; 0 = none)."),
       Kind::kNumber, 0},
      {"plant.reference_phase", QT_TRANSLATE_NOOP("OptionSchema", "Circle phase"),
       "rad", QT_TRANSLATE_NOOP("OptionSchema", "Start angle on the circle, counter-clockwise."),
       Kind::kNumber},
      {"plant.singularity_margin",
       QT_TRANSLATE_NOOP("OptionSchema", "Singularity margin"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Failure when the five-bar's condition sine drops below this (0.1: "
                         "about 5.7 deg from a singularity)."),
       Kind::kNumber, 0, 1},
      {"plant.dt", QT_TRANSLATE_NOOP("OptionSchema", "Time step"), "s",
       QT_TRANSLATE_NOOP("OptionSchema", "Controller period: 1 kHz (thesis 5.3.3, 6.3)."),
       Kind::kNumber, 0},
      {"plant.model_mass_scale", QT_TRANSLATE_NOOP("OptionSchema", "Model mass scale"),
       "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "The computed-torque model's masses and inertias are the plant's "
                         "times this (1: the exact model)."),
       Kind::kNumber, 0},
      {"plant.model_friction_scale",
       QT_TRANSLATE_NOOP("OptionSchema", "Model friction scale"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "The model's friction is the plant's times this (0: no friction "
                         "compensation)."),
       Kind::kNumber, 0},
      {"plant.control_law", QT_TRANSLATE_NOOP("OptionSchema", "Control law"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "computed_torque: the action is a task acceleration fed through the "
                         "model (chapter 6); plain_pd: the action is a task force, tau = J^T a."),
       Kind::kChoice, kNoLimit, kNoLimit, false, false, &ControlLawNames()},
  };
  return rows;
}

}  // namespace bps::internal
