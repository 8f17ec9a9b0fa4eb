#pragma once
/// Internal to the pantograph's descriptor: its option-schema rows, "plant.l1" ... 
/// "plant.control_law", in PantographParameters' order.

#include <string>
#include <vector>

#include "experiment/schema/option_entry.h"

namespace bps::internal {

const std::vector<OptionEntry>& PantographOptionRows();
/// "computed_torque", "plain_pd": the values of "plant.control_law".
const std::vector<std::string>& ControlLawNames();

}  // namespace bps::internal
