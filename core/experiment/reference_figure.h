#pragma once
/// A figure the literature reports for an experiment, shown beside the measured one (e.g.
/// thesis table 5.3: MCMC's IAE 1256.1 with the interval reward). JSON key "reference" of an
/// experiment, optional:
///   {"figure": "IAE phi+p+a (sum over steps)", "value": 1256.1, "unit": "",
///    "source": "thesis table 5.3"}
/// or, where the source reports no number, "note" instead of "value" ({"figure": ...,
/// "note": "did not converge", "unit": "", "source": ...}). figure and source are non-empty;
/// exactly one of value (finite) and note (non-empty) is given.

#include <optional>
#include <string>

namespace bps {

struct ReferenceFigure {
  std::string figure;           ///< what was measured, e.g. "IAE phi+p+a (sum over steps)"
  std::optional<double> value;  ///< the reported number, in `unit`
  std::string unit;             ///< "" when the source gives none, e.g. "mm"
  std::string note;             ///< instead of a value: "did not converge"
  std::string source;           ///< "thesis table 5.3"
};

/// Throws ExperimentError naming the field ("reference.source") unless the rules above hold.
void CheckReference(const ReferenceFigure& reference);

}  // namespace bps
