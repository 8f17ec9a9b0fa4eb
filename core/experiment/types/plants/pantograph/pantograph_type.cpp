#include "experiment/types/plants/pantograph/pantograph_type.h"

#include <algorithm>
#include <memory>

#include "experiment/experiment.h"
#include "experiment/json/value_checks.h"
#include "experiment/types/descriptors.h"
#include "experiment/types/number_fields.h"
#include "experiment/types/plants/pantograph/pantograph_options.h"
#include "experiment/types/registry.h"
#include "plants/pantograph/pantograph.h"

// See cart_pole_type.cpp: lupdate extracts the strings by this macro's name.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

namespace {

using internal::Json;
using P = PantographParameters;
using G = FiveBarGeometry;

std::string ControlLawName(PantographControlLaw law) {
  return law == PantographControlLaw::kPlainPd ? "plain_pd" : "computed_torque";
}

// A numeric field: a member of the parameters or of their geometry (exactly one pointer set).
// Keys are the field names, the geometry's l1, l2, l3, l4 and base flattened into the plant.
struct Field {
  const char* key;
  double P::*member = nullptr;
  double G::*geometry_member = nullptr;

  double& Of(P& p) const { return member != nullptr ? p.*member : p.geometry.*geometry_member; }
  double Of(const P& p) const {
    return member != nullptr ? p.*member : p.geometry.*geometry_member;
  }
};

// In declaration order, the order of the option rows.
const std::vector<Field>& Fields() {
  static const std::vector<Field> fields = {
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

class PantographType final : public PlantType {
 public:
  const char* name() const override { return "pantograph"; }
  TypeLabel label() const override {
    return {QT_TRANSLATE_NOOP("OptionSchema", "Pantograph"),
            QT_TRANSLATE_NOOP("OptionSchema",
                              "Planar five-bar manipulator tracking a circle, thesis 5.3.2 and "
                              "chapter 6.")};
  }
  const std::vector<OptionEntry>& options() const override {
    return internal::PantographOptionRows();
  }
  PlantSpec Read(const internal::ObjectFields& fields) const override {
    std::vector<std::string> keys = {"type", "control_law"};
    for (const Field& field : Fields()) keys.push_back(field.key);
    fields.RejectUnknownKeys(keys);
    P parameters;
    for (const Field& field : Fields()) {
      if (const Json* value = fields.Find(field.key)) {
        field.Of(parameters) = internal::ReadNumber(*value, fields.PathOf(field.key));
      }
    }
    if (const Json* value = fields.Find("control_law")) {
      const std::string path = fields.PathOf("control_law");
      const std::string law = internal::ReadString(*value, path);
      internal::CheckKnownName(law, internal::ControlLawNames(), "control law", path);
      parameters.control_law = law == "plain_pd" ? PantographControlLaw::kPlainPd
                                                 : PantographControlLaw::kComputedTorque;
    }
    return PlantSpec(name(), parameters);
  }
  void Write(const PlantSpec& spec, Json& json) const override {
    const P& parameters = spec.As<P>();
    for (const Field& field : Fields()) json[field.key] = field.Of(parameters);
    json["control_law"] = ControlLawName(parameters.control_law);
  }
  void Validate(const PlantSpec& spec) const override {
    const P& parameters = spec.As<P>();
    for (const Field& field : Fields()) {
      internal::CheckFiniteNumber(field.Of(parameters), std::string("plant.") + field.key);
    }
    if (parameters.control_law != PantographControlLaw::kComputedTorque &&
        parameters.control_law != PantographControlLaw::kPlainPd) {
      throw ExperimentError("plant.control_law", "must be computed_torque or plain_pd");
    }
    // The relations between fields (workspace, reference inside it, inertias) are the
    // parameters' own rules; IsValid names the field it refuses.
    std::string error;
    std::string field;
    if (parameters.IsValid(&error, &field)) return;
    std::string key = field;
    if (key.rfind("geometry.", 0) == 0) key.erase(0, 9);  // the geometry is flattened here
    const bool known = std::any_of(Fields().begin(), Fields().end(),
                                   [&key](const Field& entry) { return key == entry.key; });
    if (!known) throw ExperimentError("plant", error);
    const std::string problem = error.substr(error.find(':') + 1);
    throw ExperimentError("plant." + key,
                          problem.empty() || problem.front() != ' ' ? problem : problem.substr(1));
  }
  PlantDimensions Dimensions(const PlantSpec&) const override {
    return {PantographPlant::kStateDim, PantographPlant::kActionDim};
  }
  std::unique_ptr<Plant> Make(const PlantSpec& spec) const override {
    return std::make_unique<PantographPlant>(spec.As<P>());
  }
};

}  // namespace

const PlantType& PantographPlantType() {
  static const PantographType type;
  return type;
}

}  // namespace bps
