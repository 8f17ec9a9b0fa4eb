// The experiment's reference figure (Experiment::reference, the "reference" key) that the
// comparison shows: read, written back, validated with the field named, and its text
// (core/compare/compare_table.h ReferenceText) as the comparison table prints it.
#include <optional>
#include <string>

#include <QtTest>

#include "compare/compare_table.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"

namespace bps {

namespace {

// The cart-pole default experiment with `reference` (JSON text) as its "reference".
std::string WithReference(const std::string& reference) {
  return R"({"plant": {"type": "cart_pole"}, "reference": )" + reference + "}";
}

std::string ErrorField(const std::string& json) {
  try {
    ParseExperiment(json);
  } catch (const ExperimentError& error) {
    return error.field();
  }
  return "(none)";
}

}  // namespace

class ReferenceFigureTest : public QObject {
  Q_OBJECT

 private slots:
  void ReadsAndWritesBack() {
    const Experiment experiment = ParseExperiment(WithReference(
        R"({"figure": "IAE", "value": 1256.1, "unit": "", "source": "thesis table 5.3"})"));
    QVERIFY(experiment.reference.has_value());
    QCOMPARE(experiment.reference->figure, std::string("IAE"));
    QCOMPARE(*experiment.reference->value, 1256.1);
    QCOMPARE(experiment.reference->source, std::string("thesis table 5.3"));
    const Experiment again = ParseExperiment(ExperimentToJson(experiment));
    QCOMPARE(ExperimentToJson(again), ExperimentToJson(experiment));
    QCOMPARE(*again.reference->value, 1256.1);
    // Without the key there is none, and none is written.
    const Experiment plain = ParseExperiment(R"({"plant": {"type": "cart_pole"}})");
    QVERIFY(!plain.reference.has_value());
    QVERIFY(ExperimentToJson(plain).find("\"reference\"") == std::string::npos);
  }

  void RefusesAnIncompleteReference() {
    QCOMPARE(ErrorField(WithReference(R"({"value": 1, "source": "s"})")),
             std::string("reference.figure"));
    QCOMPARE(ErrorField(WithReference(R"({"figure": "f", "value": 1})")),
             std::string("reference.source"));
    QCOMPARE(ErrorField(WithReference(R"({"figure": "f", "source": "s"})")),
             std::string("reference"));
    QCOMPARE(ErrorField(WithReference(
                 R"({"figure": "f", "value": 1, "note": "n", "source": "s"})")),
             std::string("reference"));
    QCOMPARE(ErrorField(WithReference(R"({"figure": "f", "value": "1", "source": "s"})")),
             std::string("reference.value"));
    QCOMPARE(ErrorField(WithReference(R"({"figure": "f", "value": 1, "source": "s", "x": 1})")),
             std::string("reference"));
  }

  void TextIsValueAndUnitOrTheNote() {
    ReferenceFigure reference;
    reference.value = 1256.1;
    QCOMPARE(ReferenceText(reference), std::string("1256.1"));
    reference.value = 0.2457;
    reference.unit = "mm";
    QCOMPARE(ReferenceText(reference), std::string("0.2457 mm"));
    QCOMPARE(ReferenceValueText(reference), std::string("0.2457"));
    reference.value.reset();
    reference.note = "did not converge";
    QCOMPARE(ReferenceText(reference), std::string("did not converge"));
    QCOMPARE(ReferenceValueText(reference), std::string());
  }

  void ThePresetsCarryTheThesisFigures() {
    // Exactly the figures the code held before they moved into the preset files.
    const struct {
      const char* preset;
      const char* text;
    } expected[] = {
        {"cartpole-interval-n1", "1256.1"},       {"cartpole-interval-enac", "821.7"},
        {"cartpole-interval-gpomdp", "2210.1"},   {"cartpole-interval-reinforce", "2349.1"},
        {"cartpole-quadratic-n1", "378.2"},       {"cartpole-quadratic-enac", "418.8"},
        {"cartpole-quadratic-gpomdp", "454.8"},   {"cartpole-quadratic-reinforce", "did not converge"},
        {"pantograph-5p3-pmmh", "0.2457 mm"},     {"pantograph-5p3-enac", "0.7454 mm"},
        {"pantograph-5p3-adaptive-pd", "0.2842 mm"},
    };
    for (const auto& [preset, text] : expected) {
      const Experiment experiment = ParseExperiment(*PresetJson(preset));
      QVERIFY2(experiment.reference.has_value(), preset);
      QCOMPARE(ReferenceText(*experiment.reference), std::string(text));
    }
    QVERIFY(!ParseExperiment(*PresetJson("pantograph-ch6-pmmh")).reference.has_value());
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::ReferenceFigureTest)
#include "reference_figure_test.moc"
