// The presets that ship with the program (issue 2 point 5, issue 3 point 4, SPEC.md 7): each
// parses, carries its own name and builds its model and algorithm; they have the thesis' 5.1
// and 5.2 settings; the comparison groups hold the expected members at equal computational
// load; exactly one is the default.
#include <algorithm>
#include <set>
#include <string>

#include <QtTest>

#include "experiment/experiment.h"
#include "experiment/run/adaptive_pd_runner.h"
#include "experiment/run/gradient_run.h"
#include "experiment/run/experiment_runner.h"
#include "experiment/run/pmmh_run.h"
#include "experiment/types/algorithms/smc_tempered_type.h"
#include "experiment/presets/presets.h"
#include "support/experiment_access.h"

// The typed-section accessors (PmmhOf, CartPoleOf, ...).
using namespace bps::testing;

namespace bps {
namespace {

Experiment Preset(const std::string& name) {
  const std::optional<std::string> json = PresetJson(name);
  if (!json) throw std::runtime_error("no preset " + name);
  return ParseExperiment(*json);
}

// The experiment with its algorithm, name, description, groups and reference (the thesis'
// figure for that algorithm) reset: what the members of a comparison group must share.
Experiment WithoutAlgorithm(Experiment e) {
  e.algorithm = DefaultExperiment().algorithm;  // one PMMH for every member
  PmmhOf(e).mh.initial_theta = Eigen::VectorXd::Zero(4);
  PmmhOf(e).mh.proposal_cov = PmmhOf(e).mh.prior_cov = Eigen::MatrixXd::Identity(4, 4);
  PmmhOf(e).mh.prior_mean = Eigen::VectorXd::Zero(4);
  e.name.clear();
  e.description.clear();
  e.groups.clear();
  e.reference.reset();
  return e;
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
      QVERIFY(info.groups == experiment.groups);
      // The model and the algorithm build, and the written-out preset reads back the same.
      const ExperimentModel model(experiment);
      if (experiment.algorithm.Holds<PolicyGradientOptions>()) {
        QCOMPARE(model.policy().parameter_dim(),
                 static_cast<int>(GradientOf(experiment).initial_theta.size()));
        QVERIFY(MakePolicyGradient(model) != nullptr);
      } else if (experiment.algorithm.Holds<AdaptivePdOptions>()) {
        QCOMPARE(model.policy().parameter_dim(),
                 static_cast<int>(AdaptivePdOf(experiment).initial_theta.size()));
        QVERIFY(MakeAdaptivePd(model) != nullptr);
      } else if (experiment.algorithm.Holds<SmcTemperedSpec>()) {
        const SmcTemperedSpec& smc = experiment.algorithm.As<SmcTemperedSpec>();
        QCOMPARE(model.policy().parameter_dim(), smc.smc.dimension());
        QVERIFY(ExperimentRunner::Make(model) != nullptr);
      } else {
        QCOMPARE(model.policy().parameter_dim(), PmmhOf(experiment).mh.dimension());
        QVERIFY(MakePmmhSampler(model) != nullptr);
      }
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
      QCOMPARE(e.plant.type(), std::string("cart_pole"));
      QCOMPARE(CartPoleOf(e).dt, 0.01);
      QCOMPARE(CartPoleOf(e).pole_mass, 0.5);
      QCOMPARE(CartPoleOf(e).cart_mass, 0.5);
      QCOMPARE(CartPoleOf(e).pole_length, 0.6);
      QCOMPARE(CartPoleOf(e).cart_friction, 0.1);
      QCOMPARE(SigmaOf(e), 2.0);
      QCOMPARE(e.horizon, 1000);
      QCOMPARE(e.gamma, 0.99);
      QCOMPARE(e.kappa, 1.0);
      QCOMPARE(PmmhOf(e).mh.iterations, 50000);
      QVERIFY(PmmhOf(e).mh.proposal_cov == Diagonal(10, 1, 1, 1));
      QVERIFY(PmmhOf(e).mh.prior_mean == Eigen::VectorXd::Zero(4));
      QVERIFY(PmmhOf(e).mh.prior_cov == Diagonal(1000, 1000, 1000, 1000));
      QVERIFY(PmmhOf(e).mh.initial_theta == Eigen::VectorXd::Zero(4));
    }
    QCOMPARE(Preset("cartpole-interval-n1").reward.type(), std::string("interval"));
    QCOMPARE(IntervalOf(Preset("cartpole-interval-n1")).outside, -10.0);
    QCOMPARE(PmmhOf(Preset("cartpole-interval-n1")).filter.particles, 1);
    const Experiment quadratic = Preset("cartpole-quadratic-n1");
    QCOMPARE(quadratic.reward.type(), std::string("quadratic"));
    QVERIFY(RewardQ(quadratic) == Diagonal(12, 1.25, 2, 0.25));
    QCOMPARE(RewardC(quadratic)(0, 0), 0.01);
    QCOMPARE(PmmhOf(quadratic).filter.particles, 1);
    QCOMPARE(PmmhOf(Preset("cartpole-quadratic-n10")).filter.particles, 10);
    QCOMPARE(PmmhOf(Preset("cartpole-quadratic-n100")).filter.particles, 100);
  }

  void TemperedPresetsKeepTheThesisSettings() {
    // Issue 13: the tempered sampler at the thesis' own settings. Each preset is its PMMH twin
    // (the same plant, policy, reward, horizon, gamma and kappa = 1, the same prior) with the
    // sampler replaced, and spends at most the twin's rollouts: (1 + stages K) M N, the
    // initial population and K moves per particle and stage.
    struct Twin {
      const char* smc;
      const char* pmmh;
      int particles;
      long long budget;  // the PMMH twin's 50,000 iterations x N
    };
    for (const Twin& twin : {Twin{"cartpole-quadratic-n1-smc", "cartpole-quadratic-n1", 1, 50000},
                             Twin{"cartpole-interval-n1-smc", "cartpole-interval-n1", 1, 50000},
                             Twin{"cartpole-quadratic-n100-smc", "cartpole-quadratic-n100", 100,
                                  5000000},
                             Twin{"cartpole-interval-n100-smc", "cartpole-interval-n1", 100,
                                  5000000}}) {
      Experiment smc = Preset(twin.smc);
      const Experiment pmmh = Preset(twin.pmmh);
      const SmcTemperedSpec& spec = smc.algorithm.As<SmcTemperedSpec>();
      QCOMPARE(smc.kappa, 1.0);
      QCOMPARE(spec.filter.particles, twin.particles);
      QCOMPARE(spec.smc.final_beta, 1.0);
      QVERIFY(spec.smc.schedule.empty());  // adaptive temperatures
      QVERIFY(spec.smc.prior_mean == PmmhOf(pmmh).mh.prior_mean);
      QVERIFY(spec.smc.prior_cov == PmmhOf(pmmh).mh.prior_cov);
      const long long rollouts = (1LL + static_cast<long long>(spec.max_stages) *
                                            spec.smc.moves_per_stage) *
                                 spec.smc.particles * spec.filter.particles;
      QVERIFY2(rollouts <= twin.budget, twin.smc);
      // Everything but the sampler, the name, description and groups is the twin's.
      smc.algorithm = pmmh.algorithm;
      smc.name = pmmh.name;
      smc.description = pmmh.description;
      smc.groups = pmmh.groups;
      smc.reference = pmmh.reference;
      if (twin.particles == 1) QCOMPARE(ExperimentToJson(smc), ExperimentToJson(pmmh));
      // The N = 1 presets sit beside the thesis' methods in their reward's group.
      const std::string group = std::string("thesis-5.2-") +
                                (pmmh.reward.type() == "quadratic" ? "quadratic" : "interval");
      const std::vector<std::string> members = PresetsInGroup(group);
      QCOMPARE(std::count(members.begin(), members.end(), twin.smc), twin.particles == 1 ? 1 : 0);
      const std::vector<std::string> additions = PresetsInGroup("thesis-5.2-smc");
      QCOMPARE(std::count(additions.begin(), additions.end(), twin.smc), 1);
    }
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
      QCOMPARE(SigmaOf(e), v.sigma);
      QCOMPARE(e.reward.type(), std::string("quadratic"));
      QCOMPARE(PmmhOf(e).filter.particles, 1);
      QCOMPARE(PmmhOf(e).mh.iterations, 50000);
      const Eigen::MatrixXd expected = v.scale * Diagonal(10, 1, 1, 1);
      QVERIFY2(PmmhOf(e).mh.proposal_cov.isApprox(expected, 1e-15), v.name);
    }
  }

  void DefaultPresetIsTheQuickQuadraticRun() {
    // The quadratic reward of eq. (5.13) inside a failure region |phi| <= 30 deg, kappa 0.05:
    // the settings that learned from 7 of 8 seeds (the README and the preset say why).
    const Experiment e = Preset(DefaultPresetName());
    QCOMPARE(e.plant.type(), std::string("cart_pole"));
    QCOMPARE(e.reward.type(), std::string("bounded_quadratic"));
    QVERIFY(RewardQ(e) == Diagonal(12, 1.25, 2, 0.25));
    QCOMPARE(RewardBox(e).size(), std::size_t{1});
    QCOMPARE(BoxOf(e)[0].state, std::string("phi"));
    QCOMPARE(BoxOf(e)[0].upper, 0.5235987755982988);  // pi / 6, as written in the preset
    QCOMPARE(e.algorithm.type(), std::string("pmmh"));
    QCOMPARE(PmmhOf(e).filter.particles, 1);
    QCOMPARE(PmmhOf(e).mh.iterations, 5000);
    QCOMPARE(e.kappa, 0.05);
    QCOMPARE(e.gamma, 0.99);
    QCOMPARE(e.horizon, 1000);
    QCOMPARE(SigmaOf(e), 2.0);
    QVERIFY(PmmhOf(e).mh.proposal_cov == Diagonal(10, 1, 1, 1));
    QVERIFY(e.description.find("kappa = 0.05") != std::string::npos);
  }

  void GroupsListTheirMembers() {
    QVERIFY(PresetGroups() ==
            std::vector<std::string>({"thesis-5.1-absolute", "thesis-5.1-interval",
                                      "thesis-5.2-interval", "thesis-5.2-particles",
                                      "thesis-5.2-quadratic", "thesis-5.2-sigmaq-sigma1p5",
                                      "thesis-5.2-sigmaq-sigma2p5", "thesis-5.2-smc",
                                      "thesis-5.3", "thesis-5.4", "thesis-6"}));
    // The variants of thesis Figs. 5.14-5.18 as their own groups (issue 14).
    QVERIFY(PresetsInGroup("thesis-5.2-particles") ==
            std::vector<std::string>({"cartpole-quadratic-n1", "cartpole-quadratic-n10",
                                      "cartpole-quadratic-n100", "cartpole-quadratic-n100-smc"}));
    QVERIFY(PresetsInGroup("thesis-5.2-sigmaq-sigma2p5") ==
            std::vector<std::string>({"cartpole-quadratic-sigmaq-large-sigma2p5",
                                      "cartpole-quadratic-sigmaq-small-sigma2p5"}));
    QVERIFY(PresetsInGroup("thesis-5.2-quadratic") ==
            std::vector<std::string>({"cartpole-quadratic-enac", "cartpole-quadratic-gpomdp",
                                      "cartpole-quadratic-n1", "cartpole-quadratic-n1-smc",
                                      "cartpole-quadratic-reinforce"}));
    QVERIFY(PresetsInGroup("thesis-5.2-interval") ==
            std::vector<std::string>({"cartpole-interval-enac", "cartpole-interval-gpomdp",
                                      "cartpole-interval-n1", "cartpole-interval-n1-smc",
                                      "cartpole-interval-reinforce"}));
    // This project's additions to the thesis' groups (issue 13).
    QVERIFY(PresetsInGroup("thesis-5.2-smc") ==
            std::vector<std::string>({"cartpole-interval-n1-smc", "cartpole-interval-n100-smc",
                                      "cartpole-quadratic-n1-smc",
                                      "cartpole-quadratic-n100-smc"}));
    QVERIFY(PresetsInGroup("thesis-5.1-interval") ==
            std::vector<std::string>({"cartpole-fuzzy-interval-enac",
                                      "cartpole-fuzzy-interval-gpomdp",
                                      "cartpole-fuzzy-interval-reinforce"}));
    QVERIFY(PresetsInGroup("thesis-5.1-absolute") ==
            std::vector<std::string>({"cartpole-fuzzy-absolute-enac",
                                      "cartpole-fuzzy-absolute-gpomdp",
                                      "cartpole-fuzzy-absolute-reinforce"}));
    QVERIFY(PresetsInGroup("no-such-group").empty());
    QVERIFY(PresetsInGroup("").empty());
  }

  void ThesisFiveTwoComparisonsHaveEqualLoad() {
    // Thesis 5.2.2: 500 iterations x 100 episodes against 50,000 PMMH iterations with N = 1,
    // the same plant, policy, reward, horizon and gamma; the gradient methods start at 0. The
    // tempered SMC preset each group also holds (issue 13) spends at most as much: see
    // TemperedPresetsKeepTheThesisSettings.
    for (const char* group : {"thesis-5.2-quadratic", "thesis-5.2-interval"}) {
      std::vector<std::string> members = PresetsInGroup(group);
      QCOMPARE(members.size(), std::size_t{5});
      members.erase(std::remove_if(members.begin(), members.end(),
                                   [](const std::string& name) {
                                     return name.size() > 4 &&
                                            name.compare(name.size() - 4, 4, "-smc") == 0;
                                   }),
                    members.end());
      QCOMPARE(members.size(), std::size_t{4});
      const Experiment first = Preset(members.front());
      std::set<std::string> types;
      for (const std::string& name : members) {
        const Experiment e = Preset(name);
        types.insert(e.algorithm.type());
        long rollouts = 0;
        if (e.algorithm.Holds<PolicyGradientOptions>()) {
          const PolicyGradientOptions& g = GradientOf(e);
          rollouts = static_cast<long>(g.iterations) * g.episodes;
          QCOMPARE(g.iterations, 500);
          QCOMPARE(g.episodes, 100);
          QVERIFY2(g.initial_theta == Eigen::VectorXd::Zero(4), name.c_str());
          QVERIFY2(g.method == *ParseGradientMethod(e.algorithm.type()), name.c_str());
        } else {
          rollouts = static_cast<long>(PmmhOf(e).mh.iterations) * PmmhOf(e).filter.particles;
        }
        QCOMPARE(rollouts, 50000L);
        // The same problem in every member.
        QCOMPARE(ExperimentToJson(WithoutAlgorithm(e)), ExperimentToJson(WithoutAlgorithm(first)));
        QCOMPARE(e.policy.type(), std::string("linear_gaussian"));
        QCOMPARE(SigmaOf(e), 2.0);
        QCOMPARE(e.gamma, 0.99);
        QCOMPARE(e.horizon, 1000);
        QCOMPARE(CartPoleOf(e).dt, 0.01);
      }
      QVERIFY(types == std::set<std::string>({"pmmh", "reinforce", "gpomdp", "enac"}));
    }
    QCOMPARE(Preset("cartpole-quadratic-enac").reward.type(), std::string("quadratic"));
    QCOMPARE(Preset("cartpole-interval-enac").reward.type(), std::string("interval"));
  }

  void ThesisFiveOneSettings() {
    // Thesis 5.1 / SPEC.md 7: the fuzzy PD controller on the cart-pole angle, gamma 0.9, 100
    // episodes, 10 s at dt = 0.01, sigma 2 (REINFORCE with the absolute reward: 0.001).
    const double eight_degrees = 8.0 * std::numbers::pi / 180.0;
    for (const char* group : {"thesis-5.1-interval", "thesis-5.1-absolute"}) {
      std::set<std::string> types;
      for (const std::string& name : PresetsInGroup(group)) {
        const Experiment e = Preset(name);
        types.insert(e.algorithm.type());
        QVERIFY2(e.algorithm.Holds<PolicyGradientOptions>(), name.c_str());
        QCOMPARE(e.policy.type(), std::string("fuzzy_pd"));
        QCOMPARE(FuzzyOf(e).error_state, std::string("phi"));
        QCOMPARE(FuzzyOf(e).rate_state, std::string("phi_dot"));
        QCOMPARE(FuzzyOf(e).error_universe, std::numbers::pi / 2);
        QCOMPARE(FuzzyOf(e).rate_universe, std::numbers::pi / 4);
        QCOMPARE(FuzzyOf(e).consequent, 10.0);
        const bool tiny_noise =
            std::string(group) == "thesis-5.1-absolute" && e.algorithm.type() == "reinforce";
        QCOMPARE(SigmaOf(e), tiny_noise ? 0.001 : 2.0);
        QCOMPARE(e.gamma, 0.9);
        QCOMPARE(e.horizon, 1000);
        QCOMPARE(CartPoleOf(e).dt, 0.01);
        QCOMPARE(GradientOf(e).episodes, 100);
        QVERIFY(GradientOf(e).iterations >= 100 && GradientOf(e).iterations <= 300);
        QVERIFY2(GradientOf(e).initial_theta == Eigen::VectorXd::Zero(2), name.c_str());
        if (std::string(group) == "thesis-5.1-interval") {
          // |phi| <= 8 deg only: the controller does not regulate the cart.
          QCOMPARE(e.reward.type(), std::string("interval"));
          QCOMPARE(RewardBox(e).size(), std::size_t{1});
          QCOMPARE(BoxOf(e)[0].state, std::string("phi"));
          QCOMPARE(BoxOf(e)[0].lower, -eight_degrees);
          QCOMPARE(BoxOf(e)[0].upper, eight_degrees);
          QCOMPARE(IntervalOf(e).outside, -10.0);
        } else {
          QCOMPARE(e.reward.type(), std::string("absolute"));
          QVERIFY(AbsoluteOf(e).state_weights == std::vector<double>({3.0, 0.85, 0.0, 0.0}));
          QVERIFY(AbsoluteOf(e).action_weights == std::vector<double>({0.1}));
          QCOMPARE(RewardFailure(e), -1000.0);
        }
      }
      QVERIFY(types == std::set<std::string>({"reinforce", "gpomdp", "enac"}));
    }
  }

  void ThesisFiveThreeSettings() {
    // Thesis 5.3 / SPEC.md 7: PMMH (5000 iterations, N = 1), eNAC (3000 x 15) and adaptive PD
    // on the same pantograph problem: 5 s at dt = 0.001, the task-space PD policy.
    const std::vector<std::string> members = PresetsInGroup("thesis-5.3");
    QCOMPARE(members.size(), std::size_t{3});
    std::set<std::string> types;
    const Experiment first = Preset(members.front());
    for (const std::string& name : members) {
      const Experiment e = Preset(name);
      types.insert(e.algorithm.type());
      QCOMPARE(e.plant.type(), std::string("pantograph"));
      QCOMPARE(e.policy.type(), std::string("task_space_pd"));
      QCOMPARE(e.horizon, 5000);
      QCOMPARE(PantographOf(e).dt, 0.001);
      QCOMPARE(e.reward.type(), std::string("bounded_quadratic"));
      QCOMPARE(ExperimentToJson(WithoutAlgorithm(e)), ExperimentToJson(WithoutAlgorithm(first)));
      if (e.algorithm.Holds<PmmhSpec>()) {
        QCOMPARE(PmmhOf(e).mh.iterations, 5000);
        QCOMPARE(PmmhOf(e).filter.particles, 1);
        // The thesis' diag(1, 20, 1, 20) and prior diag(500, 1e4, 500, 1e4) on (kd_x, kp_x,
        // kd_y, kp_y), in this policy's order (kp_x, kp_y, kd_x, kd_y).
        QVERIFY(PmmhOf(e).mh.proposal_cov.isApprox(
            Eigen::Vector4d(20, 20, 1, 1).asDiagonal().toDenseMatrix()));
        QVERIFY(PmmhOf(e).mh.prior_cov.isApprox(
            Eigen::Vector4d(1e4, 1e4, 500, 500).asDiagonal().toDenseMatrix()));
      } else if (e.algorithm.Holds<PolicyGradientOptions>()) {
        QCOMPARE(GradientOf(e).iterations, 3000);
        QCOMPARE(GradientOf(e).episodes, 15);
      } else {
        QVERIFY(e.algorithm.Holds<AdaptivePdOptions>());
        QCOMPARE(AdaptivePdOf(e).eta, 0.001);  // Alg. 9
      }
    }
    QVERIFY(types == std::set<std::string>({"pmmh", "enac", "adaptive_pd"}));
    // Chapter 6 on the simulated plant: 900 iterations of 5 s at 1 kHz, Q = diag(50, 50, 0.5,
    // 0.5) per mm^2 (1e6 per m^2), the 6.1 box as the plant's workspace.
    const Experiment six = Preset("pantograph-ch6-pmmh");
    QCOMPARE(PmmhOf(six).mh.iterations, 900);
    QCOMPARE(six.horizon, 5000);
    QCOMPARE(RewardQ(six)(0, 0), 50e6);
    QCOMPARE(RewardQ(six)(2, 2), 0.5e6);
    QCOMPARE(PantographOf(six).workspace_x_max, 0.110);
    QVERIFY(PantographOf(six).control_law == PantographControlLaw::kPlainPd);
  }

  void PureQuadraticKappaVariantIsKept() {
    const Experiment e = Preset("cartpole-quadratic-kappa0p01");
    QCOMPARE(e.reward.type(), std::string("quadratic"));
    QCOMPARE(e.kappa, 0.01);
    QCOMPARE(PmmhOf(e).mh.iterations, 5000);
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::PresetsTest)
#include "presets_test.moc"
