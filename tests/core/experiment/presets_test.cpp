// The presets that ship with the program (issue 2 point 5, SPEC.md 7): each parses, carries its
// own name, and has the thesis' 5.2 settings; exactly one is the default.
#include <set>
#include <string>

#include <QtTest>

#include "experiment/experiment.h"
#include "experiment/presets.h"

namespace bps {
namespace {

Experiment Preset(const std::string& name) {
  const std::optional<std::string> json = PresetJson(name);
  if (!json) throw std::runtime_error("no preset " + name);
  return ParseExperiment(*json);
}

Eigen::MatrixXd Diagonal(double a, double b, double c, double d) {
  return Eigen::Vector4d(a, b, c, d).asDiagonal();
}

}  // namespace

class PresetsTest : public QObject {
  Q_OBJECT

 private slots:
  void ListIsSortedUniqueWithOneDefault() {
    const std::vector<PresetInfo> presets = ListPresets();
    QVERIFY(presets.size() >= 10);
    std::set<std::string> names;
    int defaults = 0;
    for (std::size_t i = 0; i < presets.size(); ++i) {
      if (i > 0) QVERIFY(presets[i - 1].name < presets[i].name);
      names.insert(presets[i].name);
      if (presets[i].is_default) {
        ++defaults;
        QCOMPARE(presets[i].name, DefaultPresetName());
      }
    }
    QCOMPARE(defaults, 1);
    QCOMPARE(DefaultPresetName(), std::string("cartpole-quadratic-default"));
    for (const char* required :
         {"cartpole-interval-n1", "cartpole-quadratic-n1", "cartpole-quadratic-n10",
          "cartpole-quadratic-n100", "cartpole-quadratic-sigmaq-large-sigma2p5",
          "cartpole-quadratic-sigmaq-small-sigma2p5", "cartpole-quadratic-sigmaq-large-sigma1p5",
          "cartpole-quadratic-sigmaq-small-sigma1p5", "cartpole-quadratic-default",
          "linear-gaussian-example"}) {
      QVERIFY2(names.count(required) == 1, required);
    }
    QVERIFY(!PresetJson("no-such-preset").has_value());
  }

  void EveryPresetParsesAndNamesItself() {
    for (const PresetInfo& info : ListPresets()) {
      const std::optional<std::string> json = PresetJson(info.name);
      QVERIFY2(json.has_value(), info.name.c_str());
      Experiment experiment;
      try {
        experiment = ParseExperiment(*json);
      } catch (const ExperimentError& error) {
        QFAIL(qPrintable(QString::fromStdString(info.name + ": " + error.what())));
      }
      QCOMPARE(experiment.name, info.name);
      QCOMPARE(experiment.description, info.description);
      QVERIFY2(!info.description.empty(), info.name.c_str());
      QVERIFY2(info.description.find('\n') == std::string::npos, info.name.c_str());
      // The model builds, and the written-out preset reads back the same.
      const ExperimentModel model(experiment);
      QCOMPARE(model.policy().parameter_dim(), experiment.algorithm.mh.dimension());
      const std::string text = ExperimentToJson(experiment);
      QCOMPARE(ExperimentToJson(ParseExperiment(text)), text);
    }
  }

  void ThesisSettings() {
    // Thesis 5.2: gamma 0.99, n = 1000 at dt = 0.01, sigma 2, Sigma_q = diag(10, 1, 1, 1),
    // prior N(0, 1000 I), theta from 0, 50,000 iterations, kappa 1.
    for (const char* name : {"cartpole-interval-n1", "cartpole-quadratic-n1",
                             "cartpole-quadratic-n10", "cartpole-quadratic-n100"}) {
      const Experiment e = Preset(name);
      QCOMPARE(e.plant.type, std::string("cart_pole"));
      QCOMPARE(e.plant.cart_pole.dt, 0.01);
      QCOMPARE(e.plant.cart_pole.pole_mass, 0.5);
      QCOMPARE(e.plant.cart_pole.cart_mass, 0.5);
      QCOMPARE(e.plant.cart_pole.pole_length, 0.6);
      QCOMPARE(e.plant.cart_pole.cart_friction, 0.1);
      QCOMPARE(e.policy.sigma, 2.0);
      QCOMPARE(e.horizon, 1000);
      QCOMPARE(e.gamma, 0.99);
      QCOMPARE(e.kappa, 1.0);
      QCOMPARE(e.algorithm.mh.iterations, 50000);
      QVERIFY(e.algorithm.mh.proposal_cov == Diagonal(10, 1, 1, 1));
      QVERIFY(e.algorithm.mh.prior_mean == Eigen::VectorXd::Zero(4));
      QVERIFY(e.algorithm.mh.prior_cov == Diagonal(1000, 1000, 1000, 1000));
      QVERIFY(e.algorithm.mh.initial_theta == Eigen::VectorXd::Zero(4));
    }
    QCOMPARE(Preset("cartpole-interval-n1").reward.type, std::string("interval"));
    QCOMPARE(Preset("cartpole-interval-n1").reward.outside, -10.0);
    QCOMPARE(Preset("cartpole-interval-n1").algorithm.filter.particles, 1);
    const Experiment quadratic = Preset("cartpole-quadratic-n1");
    QCOMPARE(quadratic.reward.type, std::string("quadratic"));
    QVERIFY(quadratic.reward.Q == Diagonal(12, 1.25, 2, 0.25));
    QCOMPARE(quadratic.reward.C(0, 0), 0.01);
    QCOMPARE(quadratic.algorithm.filter.particles, 1);
    QCOMPARE(Preset("cartpole-quadratic-n10").algorithm.filter.particles, 10);
    QCOMPARE(Preset("cartpole-quadratic-n100").algorithm.filter.particles, 100);
  }

  void ProposalAndSigmaVariants() {
    struct Variant {
      const char* name;
      double scale;
      double sigma;
    };
    for (const Variant& v : {Variant{"cartpole-quadratic-sigmaq-large-sigma2p5", 10.0, 2.5},
                             Variant{"cartpole-quadratic-sigmaq-small-sigma2p5", 0.1, 2.5},
                             Variant{"cartpole-quadratic-sigmaq-large-sigma1p5", 10.0, 1.5},
                             Variant{"cartpole-quadratic-sigmaq-small-sigma1p5", 0.1, 1.5}}) {
      const Experiment e = Preset(v.name);
      QCOMPARE(e.policy.sigma, v.sigma);
      QCOMPARE(e.reward.type, std::string("quadratic"));
      QCOMPARE(e.algorithm.filter.particles, 1);
      QCOMPARE(e.algorithm.mh.iterations, 50000);
      const Eigen::MatrixXd expected = v.scale * Diagonal(10, 1, 1, 1);
      QVERIFY2(e.algorithm.mh.proposal_cov.isApprox(expected, 1e-15), v.name);
    }
  }

  void DefaultPresetIsTheQuickQuadraticRun() {
    // The quadratic reward of eq. (5.13) inside a failure region |phi| <= 30 deg, kappa 0.05:
    // the settings that learned from 7 of 8 seeds (the README and the preset say why).
    const Experiment e = Preset(DefaultPresetName());
    QCOMPARE(e.plant.type, std::string("cart_pole"));
    QCOMPARE(e.reward.type, std::string("bounded_quadratic"));
    QVERIFY(e.reward.Q == Diagonal(12, 1.25, 2, 0.25));
    QCOMPARE(e.reward.box.size(), std::size_t{1});
    QCOMPARE(e.reward.box[0].state, std::string("phi"));
    QCOMPARE(e.reward.box[0].upper, 0.5235987755982988);  // pi / 6, as written in the preset
    QCOMPARE(e.algorithm.type, std::string("pmmh"));
    QCOMPARE(e.algorithm.filter.particles, 1);
    QCOMPARE(e.algorithm.mh.iterations, 5000);
    QCOMPARE(e.kappa, 0.05);
    QCOMPARE(e.gamma, 0.99);
    QCOMPARE(e.horizon, 1000);
    QCOMPARE(e.policy.sigma, 2.0);
    QVERIFY(e.algorithm.mh.proposal_cov == Diagonal(10, 1, 1, 1));
    QVERIFY(e.description.find("kappa = 0.05") != std::string::npos);
  }

  void PureQuadraticKappaVariantIsKept() {
    const Experiment e = Preset("cartpole-quadratic-kappa0p01");
    QCOMPARE(e.reward.type, std::string("quadratic"));
    QCOMPARE(e.kappa, 0.01);
    QCOMPARE(e.algorithm.mh.iterations, 5000);
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::PresetsTest)
#include "presets_test.moc"
