#pragma once
/// What each key of an experiment file means, for the views that show it (the workbench's
/// forms, help text): a label, the SI unit, the thesis' meaning, hints and the choices of the
/// enumerations, keyed by JSON path ("plant.pole_length", "algorithm.proposal_cov"). The
/// experiment structs and their JSON (experiment.h) stay the one source of keys and defaults;
/// this adds only presentation, so a key without an entry still gets a generic editor (label =
/// key), and tests/core/experiment/option_schema_test.cpp fails until it has one.
///
/// Strings are English; a Qt view translates them with the context kOptionSchemaContext
/// (QCoreApplication::translate), lupdate extracts them from option_schema.cpp.

#include <limits>
#include <string>
#include <vector>

namespace bps {

/// The translation context of every label, tooltip and unit here.
inline constexpr char kOptionSchemaContext[] = "OptionSchema";

/// How a form edits a value. kAuto: decided by the JSON value (number, string, array of
/// numbers, array of rows, object of [lower, upper]).
enum class OptionEditorKind {
  kAuto,
  kNumber,       ///< a real number
  kInteger,      ///< an int (iterations, particles, horizon)
  kUnsigned,     ///< an unsigned 64-bit integer (the seed)
  kText,         ///< free text (name, description)
  kTextList,     ///< an array of strings (groups)
  kChoice,       ///< one of OptionInfo::choices (types, resampling, baseline)
  kStateChoice,  ///< one of the plant's state names (fuzzy_pd's error_state)
  kVector,       ///< an array of numbers
  kMatrix,       ///< an array of rows
  kBox,          ///< {"state": [lower, upper], ...}
  kFlag,         ///< true or false (algorithm.adaptive)
};

inline constexpr double kNoLimit = std::numeric_limits<double>::quiet_NaN();

struct OptionInfo {
  std::string label;    ///< "Pole length"
  std::string unit;     ///< SI unit shown beside the editor ("m", "N s/m"); "" when none
  std::string tooltip;  ///< the meaning, with the thesis' symbol and value ("l in table 5.2")
  OptionEditorKind kind = OptionEditorKind::kAuto;
  /// Hints for the reader, inclusive unless the tooltip says otherwise; NaN when none. The
  /// rules themselves are ValidateExperiment's (a form shows its message).
  double minimum = kNoLimit;
  double maximum = kNoLimit;
  std::vector<std::string> choices;  ///< kChoice: the allowed values
  bool symmetric = false;  ///< a symmetric matrix: an editor mirrors (i, j) into (j, i)
  bool known = false;      ///< false: a generic entry for a path the schema does not know
  int order = std::numeric_limits<int>::max();  ///< position in the documented key order
};

/// A type of a section ("cart_pole" of "plant") and how to show it.
struct TypeInfo {
  std::string name;     ///< the JSON value, "cart_pole"
  std::string label;    ///< "Cart-pole"
  std::string tooltip;  ///< "Inverted pendulum on a cart, thesis 5.2.1"
};

/// The sections with a "type" key, in the order a form shows them: plant, policy, reward,
/// algorithm.
const std::vector<std::string>& OptionSections();

/// The entry for a JSON path: "horizon", "plant.pole_length". `section_type` (the section's
/// "type", e.g. "absolute" for "reward.failure") selects a type-specific entry where one
/// exists. Paths inside an option ("reward.Q[1][0]", "reward.box.phi[0]") give the option's
/// entry (OptionPathOf). An unknown path gives {label = its last key, known = false}.
OptionInfo DescribeOption(const std::string& path, const std::string& section_type = "");

/// The option an error field belongs to: drops indices and box state names, so
/// "reward.Q[1][0]" -> "reward.Q", "reward.box.phi[0]" -> "reward.box", "groups[2]" ->
/// "groups", "horizon" -> "horizon".
std::string OptionPathOf(const std::string& field);

/// The types a form offers for a section: every type the experiment reader accepts (so a type
/// appears as soon as the core registers it), in the schema's order, those without an entry
/// last with label = name. Empty for an unknown section.
std::vector<TypeInfo> SectionTypes(const std::string& section);

/// The types the schema describes for a section, including ones the core does not read yet
/// (e.g. a plant being added).
std::vector<TypeInfo> DescribedTypes(const std::string& section);

/// The unit of a plant state ("cart_pole", "phi") -> "rad"; "" when unknown.
std::string StateUnit(const std::string& plant_type, const std::string& state);

}  // namespace bps
