#pragma once
/// Changing a section's type in the form ("algorithm": pmmh -> enac): the section is rebuilt
/// from the defaults of the new type, keeping as much of the rest of the experiment as still
/// fits. Pure document logic (no widgets), so it is tested on its own.
///
/// Attempts, first valid wins:
///  1. the section becomes {"type": T} (the old type's keys dropped; the reader fills the
///     defaults), everything else unchanged;
///  2. for a plant or policy change also without the keys whose size follows the plant's or
///     the policy's dimensions elsewhere (reward Q, C, weights, box; algorithm proposal_cov,
///     prior_mean, prior_cov, initial_theta; fuzzy_pd state names), which then take defaults;
///  3. for a type without defaults (the linear-Gaussian plant needs A, B, ...), each preset
///     using type T in turn: its section as a template in the document of 1; for a plant, also
///     the preset's document with the user's top-level values and other sections put back
///     wherever they still fit (as they are, or without the keys of 2).
/// When none is valid, the document with the first preset's section (every key of the type,
/// so the form can show and mark them), or else that of 2 or 1, is returned with the reason.

#include <QJsonObject>
#include <QString>

#include "experiment/experiment.h"

namespace bps::widgets {

struct TypeSwitch {
  QJsonObject document;        ///< the new document; valid when ok
  bool ok = false;
  bps::Experiment experiment;  ///< the parsed document when ok
  QString error;               ///< when !ok: the check's whole message
  QString field;               ///< when !ok: the JSON path it names
};

/// `section` is "plant", "policy", "reward" or "algorithm".
TypeSwitch SwitchSectionType(const QJsonObject& document, const QString& section,
                             const QString& type);

}  // namespace bps::widgets
