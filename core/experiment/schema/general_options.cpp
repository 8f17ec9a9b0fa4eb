// The option schema's general rows: the top-level keys, each section's "type" and the keys
// that several types of a section share. Each type's own rows are its descriptor's
// (experiment/types/). Labels, units and tooltips are marked for lupdate; the Qt side
// translates them with kOptionSchemaContext.
#include "experiment/schema/general_options.h"

#include <stdexcept>

// lupdate extracts QT_TRANSLATE_NOOP(context, text) by name; the core has no Qt, so here the
// macro is the identity.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps::internal {

namespace {

using Kind = OptionEditorKind;

}  // namespace

const OptionEntry& GeneralOptionRow(const std::string& path) {
  for (const OptionEntry& row : GeneralOptionRows()) {
    if (path == row.path) return row;
  }
  throw std::logic_error("no general option row '" + path + "'");
}

const std::vector<OptionEntry>& GeneralOptionRows() {
  static const std::vector<OptionEntry> rows = {
      {"name", QT_TRANSLATE_NOOP("OptionSchema", "Name"), "",
       QT_TRANSLATE_NOOP("OptionSchema", "The experiment's name (a preset's file stem)."),
       Kind::kText},
      {"description", QT_TRANSLATE_NOOP("OptionSchema", "Description"), "",
       QT_TRANSLATE_NOOP("OptionSchema", "One line saying what the experiment shows."),
       Kind::kText},
      {"groups", QT_TRANSLATE_NOOP("OptionSchema", "Comparison groups"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Comma-separated groups this experiment belongs to; the comparison "
                         "view runs every member of a group side by side."),
       Kind::kTextList},
      {"reference", QT_TRANSLATE_NOOP("OptionSchema", "Reference"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "The published figure the comparison shows beside the measured one: "
                         "figure (what it measures), value (or note, e.g. \"did not "
                         "converge\"), unit and source (e.g. thesis table 5.3)."),
       Kind::kAuto},
      {"horizon", QT_TRANSLATE_NOOP("OptionSchema", "Horizon"),
       QT_TRANSLATE_NOOP("OptionSchema", "steps"),
       QT_TRANSLATE_NOOP("OptionSchema",
                         "n, time steps per episode (thesis 5.2: n = 1000 at dt = 0.01 s)."),
       Kind::kInteger, 1},
      {"gamma", QT_TRANSLATE_NOOP("OptionSchema", "Discount"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "gamma in the return R = sum_t gamma^(t-1) r_t, in (0, 1] "
                         "(thesis 5.2: 0.99; 5.1: 0.9)."),
       Kind::kNumber, 0, 1, false, true},
      {"kappa", QT_TRANSLATE_NOOP("OptionSchema", "Inverse temperature"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "kappa > 0 of the pseudo-posterior pi(theta) ~ mu(theta) "
                         "E[exp(kappa R)] (SPEC.md 2; the thesis fixes 1). A smaller kappa "
                         "flattens the target so that the chain moves."),
       Kind::kNumber, 0, kNoLimit, false, true},
      {"seed", QT_TRANSLATE_NOOP("OptionSchema", "Seed"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Seeds the run's random generator: same seed, same chain."),
       Kind::kUnsigned, 0},


      {"plant.type", QT_TRANSLATE_NOOP("OptionSchema", "Plant"), "",
       QT_TRANSLATE_NOOP("OptionSchema", "The system to control."), Kind::kChoice},

      {"policy.type", QT_TRANSLATE_NOOP("OptionSchema", "Policy"), "",
       QT_TRANSLATE_NOOP("OptionSchema", "How theta maps a state to an action."), Kind::kChoice},
      {"policy.sigma", QT_TRANSLATE_NOOP("OptionSchema", "Exploration noise"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "sigma, standard deviation of the Gaussian action noise, in the "
                         "action's unit (N for the cart-pole; thesis 5.2: variance 4, sigma 2; "
                         "test runs are noise-free)."),
       Kind::kNumber, 0, kNoLimit, false, true},

      {"reward.type", QT_TRANSLATE_NOOP("OptionSchema", "Reward"), "",
       QT_TRANSLATE_NOOP("OptionSchema", "The per-step reward r(s, a)."), Kind::kChoice},
      {"reward.box", QT_TRANSLATE_NOOP("OptionSchema", "Allowed region"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "[lower, upper] per state; leave a row empty for no bound. Interval "
                         "reward: 0 inside, the outside reward elsewhere (eq. 5.12: |phi| <= "
                         "12 deg, |p| <= 1.5 m); absolute and bounded quadratic: leaving it "
                         "ends the episode with the failure reward."),
       Kind::kBox},
      {"reward.failure", QT_TRANSLATE_NOOP("OptionSchema", "Failure reward"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Reward of the step that fails (leaves the region or the plant's "
                         "limits); the episode then ends (eq. 5.18: -1e8)."),
       Kind::kNumber},

      {"algorithm.type", QT_TRANSLATE_NOOP("OptionSchema", "Algorithm"), "",
       QT_TRANSLATE_NOOP("OptionSchema", "How theta is searched for."), Kind::kChoice},
      {"algorithm.initial_theta", QT_TRANSLATE_NOOP("OptionSchema", "Initial theta"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "theta^(0), where the chain or the gradient ascent starts."),
       Kind::kVector},
  };
  return rows;
}

}  // namespace bps::internal
