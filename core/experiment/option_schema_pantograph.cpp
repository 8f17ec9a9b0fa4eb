// The option schema's rows for the pantograph (thesis 5.3.2, chapter 6; SPEC.md 3.2), its
// task-space PD policy and the adaptive PD algorithm (Alg. 9). Values quoted are
// PantographParameters' and AdaptivePdOptions' defaults; masses and motor data are the
// project's plausible choices, not the thesis'.
#include "experiment/option_schema_table.h"

// See option_schema_table.cpp: lupdate extracts the strings by this macro's name.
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

const std::vector<OptionEntry>& PantographEntries() {
  static const std::vector<OptionEntry> entries = {
      Length("plant[pantograph].l1", QT_TRANSLATE_NOOP("OptionSchema", "Left proximal link"),
             QT_TRANSLATE_NOOP("OptionSchema", "l1, driven by motor 1 (thesis 5.3.2: 225.14 mm).")),
      Length("plant[pantograph].l2", QT_TRANSLATE_NOOP("OptionSchema", "Right proximal link"),
             QT_TRANSLATE_NOOP("OptionSchema", "l2, driven by motor 2 (thesis 5.3.2: 225.14 mm).")),
      Length("plant[pantograph].l3", QT_TRANSLATE_NOOP("OptionSchema", "Left distal link"),
             QT_TRANSLATE_NOOP("OptionSchema", "l3 (thesis 5.3.2: 225.14 mm).")),
      Length("plant[pantograph].l4", QT_TRANSLATE_NOOP("OptionSchema", "Right distal link"),
             QT_TRANSLATE_NOOP("OptionSchema", "l4 (thesis 5.3.2: 225.14 mm).")),
      Length("plant[pantograph].base", QT_TRANSLATE_NOOP("OptionSchema", "Base length"),
             QT_TRANSLATE_NOOP("OptionSchema",
                               "Distance between the motor axes (the thesis neglects it: 0).")),
      {"plant[pantograph].proximal_mass_left",
       QT_TRANSLATE_NOOP("OptionSchema", "Left proximal mass"), "kg",
       QT_TRANSLATE_NOOP("OptionSchema", "Uniform bar (not in the thesis: 0.10 kg)."),
       Kind::kNumber, 0},
      {"plant[pantograph].proximal_mass_right",
       QT_TRANSLATE_NOOP("OptionSchema", "Right proximal mass"), "kg",
       QT_TRANSLATE_NOOP("OptionSchema", "Uniform bar (not in the thesis: 0.10 kg)."),
       Kind::kNumber, 0},
      {"plant[pantograph].distal_mass_left", QT_TRANSLATE_NOOP("OptionSchema", "Left distal mass"),
       "kg", QT_TRANSLATE_NOOP("OptionSchema", "Uniform bar (not in the thesis: 0.06 kg)."),
       Kind::kNumber, 0},
      {"plant[pantograph].distal_mass_right",
       QT_TRANSLATE_NOOP("OptionSchema", "Right distal mass"), "kg",
       QT_TRANSLATE_NOOP("OptionSchema", "Uniform bar (not in the thesis: 0.06 kg)."),
       Kind::kNumber, 0},
      {"plant[pantograph].end_effector_mass",
       QT_TRANSLATE_NOOP("OptionSchema", "End-effector mass"), "kg",
       QT_TRANSLATE_NOOP("OptionSchema", "Point mass of the handle and bearing at Q (0.02 kg)."),
       Kind::kNumber, 0},
      {"plant[pantograph].motor_inertia", QT_TRANSLATE_NOOP("OptionSchema", "Motor inertia"),
       "kg m²",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Rotor and capstan reflected to each joint (1.35e-3 kg m²)."),
       Kind::kNumber, 0},
      {"plant[pantograph].joint_friction", QT_TRANSLATE_NOOP("OptionSchema", "Joint friction"),
       "N m s/rad",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Viscous friction at each motor joint (0.002; the setup of 6.1 is "
                         "built for low friction)."),
       Kind::kNumber, 0},
      {"plant[pantograph].torque_limit", QT_TRANSLATE_NOOP("OptionSchema", "Torque limit"), "N m",
       QT_TRANSLATE_NOOP("OptionSchema", "Each motor's torque saturates at +-this (1 N m)."),
       Kind::kNumber, 0},
      Coordinate("plant[pantograph].workspace_x_min", QT_TRANSLATE_NOOP("OptionSchema", "Workspace x min"),
             QT_TRANSLATE_NOOP("OptionSchema",
                               "Leaving the workspace box is a failure (eq. 5.18: -150 mm).")),
      Coordinate("plant[pantograph].workspace_x_max", QT_TRANSLATE_NOOP("OptionSchema", "Workspace x max"),
             QT_TRANSLATE_NOOP("OptionSchema", "Eq. (5.18): 150 mm.")),
      Coordinate("plant[pantograph].workspace_y_min", QT_TRANSLATE_NOOP("OptionSchema", "Workspace y min"),
             QT_TRANSLATE_NOOP("OptionSchema", "Eq. (5.18): 25 mm below cw.")),
      Coordinate("plant[pantograph].workspace_y_max", QT_TRANSLATE_NOOP("OptionSchema", "Workspace y max"),
             QT_TRANSLATE_NOOP("OptionSchema", "Eq. (5.18): 70 mm above cw.")),
      {"plant[pantograph].reference_center_x", QT_TRANSLATE_NOOP("OptionSchema", "Circle centre x"),
       "m", QT_TRANSLATE_NOOP("OptionSchema", "cw, the circle's centre (0)."), Kind::kNumber},
      {"plant[pantograph].reference_center_y", QT_TRANSLATE_NOOP("OptionSchema", "Circle centre y"),
       "m", QT_TRANSLATE_NOOP("OptionSchema", "cw (225.14 mm, the home point)."), Kind::kNumber},
      Length("plant[pantograph].reference_radius", QT_TRANSLATE_NOOP("OptionSchema", "Circle radius"),
             QT_TRANSLATE_NOOP("OptionSchema", "Thesis 5.3.2: 20 mm.")),
      {"plant[pantograph].reference_period", QT_TRANSLATE_NOOP("OptionSchema", "Circle period"), "s",
       QT_TRANSLATE_NOOP("OptionSchema", "One revolution per 2.5 s (thesis 5.3.2)."),
       Kind::kNumber, 0},
      {"plant[pantograph].reference_ramp_time", QT_TRANSLATE_NOOP("OptionSchema", "Radius ramp"),
       "s",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "The radius grows over this time so the run starts at cw at rest "
                         "(0.5 s; 0 = none)."),
       Kind::kNumber, 0},
      {"plant[pantograph].reference_phase", QT_TRANSLATE_NOOP("OptionSchema", "Circle phase"),
       "rad", QT_TRANSLATE_NOOP("OptionSchema", "Start angle on the circle, counter-clockwise."),
       Kind::kNumber},
      {"plant[pantograph].singularity_margin",
       QT_TRANSLATE_NOOP("OptionSchema", "Singularity margin"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Failure when the five-bar's condition sine drops below this (0.1: "
                         "about 5.7 deg from a singularity)."),
       Kind::kNumber, 0, 1},
      {"plant[pantograph].dt", QT_TRANSLATE_NOOP("OptionSchema", "Time step"), "s",
       QT_TRANSLATE_NOOP("OptionSchema", "Controller period: 1 kHz (thesis 5.3.3, 6.3)."),
       Kind::kNumber, 0},
      {"plant[pantograph].model_mass_scale", QT_TRANSLATE_NOOP("OptionSchema", "Model mass scale"),
       "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "The computed-torque model's masses and inertias are the plant's "
                         "times this (1: the exact model)."),
       Kind::kNumber, 0},
      {"plant[pantograph].model_friction_scale",
       QT_TRANSLATE_NOOP("OptionSchema", "Model friction scale"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "The model's friction is the plant's times this (0: no friction "
                         "compensation)."),
       Kind::kNumber, 0},
      {"plant[pantograph].control_law", QT_TRANSLATE_NOOP("OptionSchema", "Control law"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "computed_torque: the action is a task acceleration fed through the "
                         "model (chapter 6); plain_pd: the action is a task force, tau = J^T a."),
       Kind::kChoice},

      {"policy[task_space_pd].sigma", QT_TRANSLATE_NOOP("OptionSchema", "Exploration noise"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "sigma of the Gaussian noise on the task-space command (m/s² with "
                         "computed torque, N with plain PD); test runs are noise-free."),
       Kind::kNumber, 0},

      {"algorithm[adaptive_pd].iterations", QT_TRANSLATE_NOOP("OptionSchema", "Runs"), "",
       QT_TRANSLATE_NOOP("OptionSchema", "Largest number of runs of Algorithm 9 (200)."),
       Kind::kInteger, 1},
      {"algorithm[adaptive_pd].eta", QT_TRANSLATE_NOOP("OptionSchema", "Adaptation rate"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "eta of the MIT rule theta += eta e de/dtheta per time step "
                         "(Alg. 9: 0.001)."),
       Kind::kNumber, 0},
      {"algorithm[adaptive_pd].error_unit", QT_TRANSLATE_NOOP("OptionSchema", "Error unit"), "m",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "The errors enter the update in this unit (1e-4 m = 0.1 mm), which "
                         "sets eta's scale."),
       Kind::kNumber, 0},
      {"algorithm[adaptive_pd].epsilon", QT_TRANSLATE_NOOP("OptionSchema", "Cost tolerance"),
       "mm² s",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Stop when J = 1/2 sum |e|^2 dt changes by less than this between runs."),
       Kind::kNumber, 0},
      {"algorithm[adaptive_pd].delta", QT_TRANSLATE_NOOP("OptionSchema", "Error tolerance"), "mm",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Stop when the mean |e| changes by less than this between runs."),
       Kind::kNumber, 0},
      {"algorithm[adaptive_pd].gain_floor", QT_TRANSLATE_NOOP("OptionSchema", "Gain floor"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Every gain is kept >= this (the projection of adaptive control)."),
       Kind::kNumber},
  };
  return entries;
}

}  // namespace bps::internal
