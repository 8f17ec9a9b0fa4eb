// The experiment form (widgets/forms) driven as a user would, offscreen: a preset fills the
// editors; an invalid value (gamma 1.5, horizon 0, a non-positive-definite Sigma_q, text in a
// matrix cell) makes the form invalid with a message naming the field and marks that editor,
// and fixing it restores validity; choosing another type rebuilds the section from the new
// type's defaults; the experiment read back from the form equals the preset.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QtTest>

#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "forms/experiment_form.h"
#include "forms/experiment_json.h"
#include "forms/option_editor.h"
#include "forms/preset_picker.h"
#include "forms/table_editors.h"
#include "support/experiment_access.h"

// The typed-section accessors (PmmhOf, CartPoleOf, ...).
using namespace bps::testing;

namespace bps::widgets {
namespace {

Experiment Preset(const std::string& name) { return ParseExperiment(*PresetJson(name)); }

template <typename Editor>
Editor* EditorAs(const ExperimentForm& form, const QString& path) {
  return qobject_cast<Editor*>(form.editor(path));
}

// Replaces a line edit's text by typing, which emits textEdited per character as a user does.
void Type(QLineEdit* edit, const QString& text) {
  edit->selectAll();
  QTest::keyClick(edit, Qt::Key_Backspace);
  QTest::keyClicks(edit, text);
}

// The reward box's bound on `state`, if any.
std::optional<BoxBoundSpec> BoundOf(const Experiment& experiment, const std::string& state) {
  for (const BoxBoundSpec& bound : BoxOf(experiment)) {
    if (bound.state == state) return bound;
  }
  return std::nullopt;
}

// The last validityChanged: (valid, reason).
std::pair<bool, QString> LastValidity(const QSignalSpy& spy) {
  const QList<QVariant> arguments = spy.last();
  return {arguments.at(0).toBool(), arguments.at(1).toString()};
}

// The editors that carry an error mark.
QStringList Marked(const ExperimentForm& form, const QStringList& paths) {
  QStringList marked;
  for (const QString& path : paths) {
    if (form.editor(path) != nullptr && form.editor(path)->has_error()) marked << path;
  }
  return marked;
}

const QStringList kSomePaths = {"name", "horizon", "gamma", "kappa", "seed", "plant.pole_length",
                                "policy.sigma", "reward.Q", "algorithm.proposal_cov",
                                "algorithm.iterations"};

}  // namespace

class ExperimentFormTest : public QObject {
  Q_OBJECT

 private slots:
  void LoadingAPresetFillsTheEditors() {
    ExperimentForm form;
    PresetPicker picker;
    picker.SetForm(&form);
    QSignalSpy changed(&form, &ExperimentForm::experimentChanged);
    QSignalSpy loaded(&picker, &PresetPicker::presetLoaded);
    QVERIFY(picker.LoadPreset("cartpole-quadratic-n10"));
    QCOMPARE(loaded.count(), 1);
    QCOMPARE(changed.count(), 1);
    QVERIFY(form.is_valid());
    QVERIFY(!picker.LoadPreset("no-such-preset"));

    auto* pole = EditorAs<NumberEditor>(form, "plant.pole_length");
    QVERIFY(pole != nullptr);
    QCOMPARE(pole->line_edit()->text(), QString("0.6"));
    // The unit is shown beside the value, the thesis' meaning in the tooltip.
    const QList<QLabel*> labels = pole->findChildren<QLabel*>();
    QVERIFY(std::any_of(labels.begin(), labels.end(),
                        [](QLabel* label) { return label->text() == "m"; }));
    QVERIFY(pole->toolTip().contains("table 5.2"));
    QCOMPARE(EditorAs<IntegerEditor>(form, "horizon")->spin_box()->value(), 1000);
    QCOMPARE(EditorAs<IntegerEditor>(form, "algorithm.particles")->spin_box()->value(), 10);
    QCOMPARE(EditorAs<ChoiceEditor>(form, "algorithm.type")->combo_box()->currentData(),
             QVariant("pmmh"));
    QCOMPARE(EditorAs<ChoiceEditor>(form, "algorithm.resampling")->combo_box()->count(), 4);
    QTableWidget* sigma_q = EditorAs<MatrixEditor>(form, "algorithm.proposal_cov")->table();
    QCOMPARE(sigma_q->rowCount(), 4);
    QCOMPARE(sigma_q->columnCount(), 4);
    QCOMPARE(sigma_q->item(0, 0)->text(), QString("10"));
    QCOMPARE(sigma_q->item(0, 1)->text(), QString("0"));
    // Every key of the document has its editor.
    const QJsonObject document = form.document();
    for (auto it = document.begin(); it != document.end(); ++it) {
      if (!it.value().isObject()) {
        QVERIFY2(form.editor(it.key()) != nullptr, qPrintable(it.key()));
        continue;
      }
      const QJsonObject section = it.value().toObject();
      for (auto key = section.begin(); key != section.end(); ++key) {
        const QString path = it.key() + "." + key.key();
        QVERIFY2(form.editor(path) != nullptr, qPrintable(path));
      }
    }
  }

  void RoundTripGivesThePresetBack() {
    for (const PresetInfo& preset : ListPresets()) {
      ExperimentForm form;
      const Experiment expected = Preset(preset.name);
      form.SetExperiment(expected);
      const Experiment read_back = ParseExperimentObject(form.document());
      QCOMPARE(ExperimentToJson(read_back), ExperimentToJson(expected));
      QCOMPARE(ExperimentToJson(form.experiment()), ExperimentToJson(expected));
    }
  }

  void InvalidGammaIsMarkedAndFixingItRestoresValidity() {
    ExperimentForm form;
    form.SetExperiment(Preset(DefaultPresetName()));
    QSignalSpy validity(&form, &ExperimentForm::validityChanged);
    QSignalSpy changed(&form, &ExperimentForm::experimentChanged);
    auto* gamma = EditorAs<NumberEditor>(form, "gamma");
    Type(gamma->line_edit(), "1.5");
    QVERIFY(!validity.isEmpty());
    auto [valid, reason] = LastValidity(validity);
    QVERIFY(!valid);
    QVERIFY2(reason.startsWith("gamma: ") && reason.contains("1.5"), qPrintable(reason));
    QCOMPARE(Marked(form, kSomePaths), QStringList{"gamma"});
    QVERIFY(gamma->toolTip().startsWith(reason));
    QVERIFY(!form.is_valid());
    QCOMPARE(form.problem(), reason);

    changed.clear();
    Type(gamma->line_edit(), "0.9");
    std::tie(valid, reason) = LastValidity(validity);
    QVERIFY(valid);
    QVERIFY(reason.isEmpty());
    QVERIFY(Marked(form, kSomePaths).isEmpty());
    QVERIFY(!gamma->toolTip().contains("1.5"));
    QVERIFY(!changed.isEmpty());
    QCOMPARE(changed.last().at(0).value<Experiment>().gamma, 0.9);
    QCOMPARE(form.experiment().gamma, 0.9);
  }

  void ZeroHorizonIsMarked() {
    ExperimentForm form;
    form.SetExperiment(Preset(DefaultPresetName()));
    QSignalSpy validity(&form, &ExperimentForm::validityChanged);
    auto* horizon = EditorAs<IntegerEditor>(form, "horizon");
    horizon->spin_box()->setValue(0);
    auto [valid, reason] = LastValidity(validity);
    QVERIFY(!valid);
    QVERIFY2(reason.startsWith("horizon: "), qPrintable(reason));
    QCOMPARE(Marked(form, kSomePaths), QStringList{"horizon"});
    horizon->spin_box()->setValue(250);
    QVERIFY(LastValidity(validity).first);
    QCOMPARE(form.experiment().horizon, 250);
  }

  void NonPositiveDefiniteProposalIsMarked() {
    ExperimentForm form;
    form.SetExperiment(Preset(DefaultPresetName()));
    QSignalSpy validity(&form, &ExperimentForm::validityChanged);
    auto* sigma_q = EditorAs<MatrixEditor>(form, "algorithm.proposal_cov");
    sigma_q->SetCell(1, 1, -1.0);
    auto [valid, reason] = LastValidity(validity);
    QVERIFY(!valid);
    QVERIFY2(reason.startsWith("algorithm.proposal_cov"), qPrintable(reason));
    QCOMPARE(Marked(form, kSomePaths), QStringList{"algorithm.proposal_cov"});
    sigma_q->SetCell(1, 1, 2.0);
    QVERIFY(LastValidity(validity).first);
    QCOMPARE(PmmhOf(form.experiment()).mh.proposal_cov(1, 1), 2.0);

    // A covariance is symmetric: editing (0, 1) sets (1, 0) too, and the result is valid
    // (diag(10, 2, 1, 1) with 0.5 off the diagonal is still positive definite).
    sigma_q->SetCell(0, 1, 0.5);
    QCOMPARE(sigma_q->table()->item(1, 0)->text(), QString("0.5"));
    QVERIFY(LastValidity(validity).first);
    QCOMPARE(PmmhOf(form.experiment()).mh.proposal_cov(1, 0), 0.5);

    // Text that is no number is caught before the check, naming the cell.
    sigma_q->table()->item(2, 2)->setText("abc");
    std::tie(valid, reason) = LastValidity(validity);
    QVERIFY(!valid);
    QVERIFY2(reason.startsWith("algorithm.proposal_cov: [2][2]"), qPrintable(reason));
    QVERIFY(sigma_q->has_error());
  }

  void ErrorFieldsInsideAnOptionMarkIt() {
    ExperimentForm form;
    form.SetExperiment(Preset(DefaultPresetName()));
    QCOMPARE(form.EditorFor("reward.Q[1][0]"), form.editor("reward.Q"));
    QCOMPARE(form.EditorFor("algorithm.initial_theta[3]"), form.editor("algorithm.initial_theta"));
    QCOMPARE(form.EditorFor("algorithm"), form.editor("algorithm.type"));
    QVERIFY(form.EditorFor("") == nullptr);
  }

  void SwitchingPmmhToEnacRebuildsTheAlgorithm() {
    ExperimentForm form;
    form.SetExperiment(Preset(DefaultPresetName()));
    QSignalSpy validity(&form, &ExperimentForm::validityChanged);
    QVERIFY(form.editor("algorithm.particles") != nullptr);
    QVERIFY(EditorAs<ChoiceEditor>(form, "algorithm.type")->Choose("enac"));
    QVERIFY(LastValidity(validity).first);
    QCOMPARE(form.experiment().algorithm.type(), std::string("enac"));
    // The PMMH keys are gone, the gradient keys hold their defaults (thesis 5.2: 500 x 100).
    QVERIFY(form.editor("algorithm.particles") == nullptr);
    QVERIFY(form.editor("algorithm.proposal_cov") == nullptr);
    QCOMPARE(EditorAs<IntegerEditor>(form, "algorithm.iterations")->spin_box()->value(), 500);
    QCOMPARE(EditorAs<IntegerEditor>(form, "algorithm.episodes")->spin_box()->value(), 100);
    QCOMPARE(EditorAs<NumberEditor>(form, "algorithm.eps")->line_edit()->text(), QString("0.1"));
    // Back to PMMH: its defaults, not the preset's values.
    QVERIFY(EditorAs<ChoiceEditor>(form, "algorithm.type")->Choose("pmmh"));
    QCOMPARE(EditorAs<IntegerEditor>(form, "algorithm.particles")->spin_box()->value(), 1);
    QCOMPARE(PmmhOf(form.experiment()).mh.iterations, 5000);
    QCOMPARE(PmmhOf(form.experiment()).mh.proposal_cov(0, 0), 10.0);
  }

  void SwitchingThePolicyResizesTheAlgorithm() {
    ExperimentForm form;
    form.SetExperiment(Preset(DefaultPresetName()));
    QVERIFY(EditorAs<ChoiceEditor>(form, "policy.type")->Choose("fuzzy_pd"));
    QVERIFY(form.is_valid());
    // theta = (k_e, k_d): the fuzzy controller's proposal default diag(1, 0.1).
    QCOMPARE(PmmhOf(form.experiment()).mh.proposal_cov.rows(), 2);
    QCOMPARE(EditorAs<MatrixEditor>(form, "algorithm.proposal_cov")->table()->rowCount(), 2);
    QComboBox* error_state = EditorAs<ChoiceEditor>(form, "policy.error_state")->combo_box();
    QCOMPARE(error_state->currentData(), QVariant("phi"));
    QCOMPARE(error_state->count(), 4);  // the cart-pole's phi, phi_dot, p, p_dot
  }

  void SwitchingToAPlantWithoutDefaultsUsesItsPreset() {
    ExperimentForm form;
    Experiment start = Preset(DefaultPresetName());
    start.name = "mine";
    form.SetExperiment(start);
    QVERIFY(EditorAs<ChoiceEditor>(form, "plant.type")->Choose("linear_gaussian"));
    QVERIFY2(form.is_valid(), qPrintable(form.problem()));
    QCOMPARE(form.experiment().plant.type(), std::string("linear_gaussian"));
    QCOMPARE(form.experiment().name, std::string("mine"));
    QCOMPARE(EditorAs<MatrixEditor>(form, "plant.A")->table()->rowCount(), 2);
    QVERIFY(form.editor("plant.pole_length") == nullptr);
  }

  // Fuzzy PD on the linear-Gaussian plant has no valid default (its states are s1, s2): the
  // form keeps the choice, shows every fuzzy key, marks the state and says why; choosing the
  // plant's states makes it valid.
  void AnInvalidCombinationKeepsTheFormAndSaysWhy() {
    ExperimentForm form;
    form.SetExperiment(Preset("linear-gaussian-example"));
    QSignalSpy validity(&form, &ExperimentForm::validityChanged);
    QVERIFY(EditorAs<ChoiceEditor>(form, "policy.type")->Choose("fuzzy_pd"));
    auto [valid, reason] = LastValidity(validity);
    QVERIFY(!valid);
    QVERIFY2(reason.startsWith("policy.error_state") && reason.contains("s1"), qPrintable(reason));
    QVERIFY(form.editor("policy.error_state")->has_error());
    QCOMPARE(form.experiment().policy.type(), std::string("linear_gaussian"));  // last valid
    QVERIFY(EditorAs<ChoiceEditor>(form, "policy.error_state")->Choose("s1"));
    QVERIFY(!LastValidity(validity).first);
    QVERIFY(form.editor("policy.rate_state")->has_error());
    QVERIFY(EditorAs<ChoiceEditor>(form, "policy.rate_state")->Choose("s2"));
    QVERIFY2(LastValidity(validity).first, qPrintable(LastValidity(validity).second));
    QCOMPARE(form.experiment().policy.type(), std::string("fuzzy_pd"));
    QCOMPARE(FuzzyOf(form.experiment()).rate_state, std::string("s2"));
  }

  void BoxRowsAreTheStatesAndEmptyRowsAreUnbounded() {
    ExperimentForm form;
    form.SetExperiment(Preset("cartpole-interval-n1"));
    auto* box = EditorAs<BoxEditor>(form, "reward.box");
    QVERIFY(box != nullptr);
    QCOMPARE(box->states(), QStringList({"phi", "phi_dot", "p", "p_dot"}));
    // Angles in degrees: the preset's |phi| <= 12 deg reads 12, not 0.20943951023931953.
    QCOMPARE(box->table()->verticalHeaderItem(0)->text(), QString("phi (deg)"));
    QCOMPARE(box->table()->item(0, 1)->text(), QString("12"));
    QCOMPARE(box->table()->verticalHeaderItem(2)->text(), QString("p (m)"));
    QVERIFY(box->table()->item(1, 0)->text().isEmpty());  // phi_dot unbounded
    box->table()->item(2, 0)->setText("");
    box->table()->item(2, 1)->setText("");
    QVERIFY(form.is_valid());
    QCOMPARE(RewardBox(form.experiment()).size(), std::size_t{1});
    box->table()->item(2, 0)->setText("2");
    box->table()->item(2, 1)->setText("1");  // lower above upper
    QVERIFY(!form.is_valid());
    QVERIFY2(form.problem().startsWith("reward.box.p"), qPrintable(form.problem()));
    QVERIFY(box->has_error());
    // A bound typed in degrees is stored in radians.
    box->table()->item(2, 0)->setText("-1");
    box->table()->item(0, 1)->setText("9");
    QVERIFY(form.is_valid());
    const std::optional<BoxBoundSpec> phi = BoundOf(form.experiment(), "phi");
    QVERIFY(phi.has_value());
    QCOMPARE(phi->upper, 9.0 * M_PI / 180.0);
    // Untouched: the stored double itself, not one converted there and back.
    QVERIFY(phi->lower == BoundOf(Preset("cartpole-interval-n1"), "phi")->lower);
  }

  void AnglesAreShownInDegreesAndStoredInRadiansExactly() {
    ExperimentForm form;
    const Experiment preset = Preset("cartpole-quadratic-n1");
    form.SetExperiment(preset);
    auto* spread = EditorAs<NumberEditor>(form, "plant.initial_phi_half_width");
    QVERIFY(spread != nullptr);
    // pi/18 rad is shown as a person types it, not as 0.17453292519943295.
    QCOMPARE(spread->line_edit()->text(), QString("10"));
    const QList<QLabel*> labels = spread->findChildren<QLabel*>();
    QVERIFY(std::any_of(labels.begin(), labels.end(),
                        [](QLabel* label) { return label->text() == "deg"; }));
    // Untouched, the stored value comes back bit for bit (the display rounds, the file not).
    QCOMPARE(ExperimentToJson(form.experiment()), ExperimentToJson(preset));
    Type(spread->line_edit(), "5");
    QVERIFY(form.is_valid());
    QCOMPARE(form.document()["plant"].toObject()["initial_phi_half_width"].toDouble(),
             5.0 * M_PI / 180.0);
    // Lengths stay in their SI unit, in the shortest form that reads back the same.
    QCOMPARE(EditorAs<NumberEditor>(form, "plant.initial_p_half_width")->line_edit()->text(),
             QString("0.5"));
  }

  void LongTextShowsItsStartAndAllOfItInTheTooltip() {
    ExperimentForm form;
    form.SetExperiment(Preset("linear-gaussian-example"));
    auto* description = EditorAs<TextEditor>(form, "description");
    QVERIFY(description != nullptr);
    const QString text = description->line_edit()->text();
    QVERIFY(text.startsWith("A test bench with an exact answer"));
    QCOMPARE(description->line_edit()->cursorPosition(), 0);
    QVERIFY2(description->toolTip().contains(text), qPrintable(description->toolTip()));
    Type(description->line_edit(), "Short");
    QVERIFY(description->toolTip().startsWith("Short"));
    QVERIFY(!description->toolTip().contains(text));
  }

  void AdaptiveSwitchAddsAndRemovesItsOptions() {
    // A plain PMMH preset shows "adaptive" unticked and none of its options; ticking it brings
    // them with their defaults, unticking takes them away; the form stays valid throughout.
    ExperimentForm form;
    form.SetExperiment(Preset("ballbot-5p4-pmmh"));
    auto* flag = EditorAs<FlagEditor>(form, "algorithm.adaptive");
    QVERIFY(flag != nullptr);
    QVERIFY(!flag->check_box()->isChecked());
    QVERIFY(form.editor("algorithm.pre_run") == nullptr);
    flag->check_box()->click();
    QVERIFY2(form.is_valid(), qPrintable(form.problem()));
    auto* pre_run = EditorAs<IntegerEditor>(form, "algorithm.pre_run");
    QVERIFY(pre_run != nullptr);
    QCOMPARE(pre_run->spin_box()->value(), 5000);
    QVERIFY(form.editor("algorithm.target_acceptance") != nullptr);
    QVERIFY(form.document()["algorithm"].toObject()["adaptive"].toBool());
    // Off again (the editor was rebuilt with the section).
    flag = EditorAs<FlagEditor>(form, "algorithm.adaptive");
    QVERIFY(flag->check_box()->isChecked());
    flag->check_box()->click();
    QVERIFY2(form.is_valid(), qPrintable(form.problem()));
    QVERIFY(form.editor("algorithm.pre_run") == nullptr);
    QCOMPARE(ExperimentToJson(form.experiment()), ExperimentToJson(Preset("ballbot-5p4-pmmh")));
  }

  void RhoIsANumberTheFormChecks() {
    // The correlated sampler's rho: a number editor in the PMMH section; 0.99 reaches the
    // experiment, 1 is marked with the file's message and leaves the form invalid.
    ExperimentForm form;
    form.SetExperiment(Preset(DefaultPresetName()));
    auto* rho = EditorAs<NumberEditor>(form, "algorithm.rho");
    QVERIFY(rho != nullptr);
    QCOMPARE(rho->line_edit()->text(), QString("0"));
    Type(rho->line_edit(), "0.99");
    QVERIFY2(form.is_valid(), qPrintable(form.problem()));
    QCOMPARE(PmmhOf(form.experiment()).rho, 0.99);
    Type(rho->line_edit(), "1");
    QVERIFY(!form.is_valid());
    QVERIFY2(form.problem().startsWith("algorithm.rho: "), qPrintable(form.problem()));
    QCOMPARE(Marked(form, {"algorithm.rho"}), QStringList{"algorithm.rho"});
  }

  void AdaptivePresetRoundTripsThroughTheForm() {
    // The flag stays a JSON bool through the editors (a text editor would turn it into "").
    ExperimentForm form;
    form.SetExperiment(Preset("ballbot-5p4-adaptive"));
    QVERIFY(form.is_valid());
    QVERIFY(form.document()["algorithm"].toObject()["adaptive"].isBool());
    Type(EditorAs<NumberEditor>(form, "gamma")->line_edit(), "0.99");
    QVERIFY2(form.is_valid(), qPrintable(form.problem()));
    QCOMPARE(ExperimentToJson(form.experiment()), ExperimentToJson(Preset("ballbot-5p4-adaptive")));
  }
};

}  // namespace bps::widgets

QTEST_MAIN(bps::widgets::ExperimentFormTest)
#include "experiment_form_test.moc"
