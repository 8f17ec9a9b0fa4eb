#pragma once
/// Internal to the option schema: its general rows ("horizon", "plant.type", "policy.sigma",
/// "reward.box", ...), in the documented order; a type's own rows come from its descriptor.

#include <string>
#include <vector>

#include "experiment/schema/option_entry.h"

namespace bps::internal {

const std::vector<OptionEntry>& GeneralOptionRows();
/// The general row of `path` ("gamma"); std::logic_error for a path without one.
const OptionEntry& GeneralOptionRow(const std::string& path);

}  // namespace bps::internal
