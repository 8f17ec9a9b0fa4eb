#pragma once
/// The pantograph in an experiment file (thesis 5.3.2 and chapter 6, SPEC.md 3.2): "plant":
/// {"type": "pantograph", "l1", "l2", "l3", "l4", "base" (the geometry), every other numeric
/// PantographParameters field by name, "control_law": "computed_torque" | "plain_pd"}, each with
/// PantographParameters' default. It has no reward or proposal defaults.

namespace bps {

class PlantType;
const PlantType& PantographPlantType();

}  // namespace bps
