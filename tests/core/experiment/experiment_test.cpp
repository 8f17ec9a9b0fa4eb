// The experiment file: the issue's example, the cart-pole defaults, the round trip through
// ExperimentToJson, and the models ExperimentModel builds. Bad input is experiment_errors_test.
#include <cmath>
#include <cstdint>
#include <string>

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "experiment/experiment.h"
#include "experiment/run/adaptive_pd_runner.h"
#include "experiment/run/gradient_run.h"
#include "experiment/run/pmmh_run.h"
#include "policies/fuzzy_pd_policy.h"
#include "support/experiment_access.h"

// The typed-section accessors (PmmhOf, CartPoleOf, ...).
using namespace bps::testing;

namespace bps {
namespace {

// The example file of issue 2, point 5, verbatim.
const char* const kIssueExample = R"({"plant": {"type": "linear_gaussian", "A": [[1.0, 0.05], [0.0, 0.98]], "B": [[0.0], [0.05]],
           "W": [[1e-4, 0], [0, 4e-4]], "m0": [0.3, 0.0], "S0": [[0.01, 0], [0, 0.01]]},
 "policy": {"type": "linear_gaussian", "sigma": 0.5},
 "reward": {"type": "quadratic", "Q": [[1.0, 0], [0, 0.1]], "C": [[0.01]]},
 "horizon": 50, "gamma": 0.99, "kappa": 1.0, "seed": 7,
 "algorithm": {"type": "pmmh", "iterations": 5000, "particles": 100, "resampling": "multinomial",
               "proposal_cov": [[0.1, 0], [0, 0.1]], "prior_mean": [0, 0],
               "prior_cov": [[100, 0], [0, 100]], "initial_theta": [-1.0, -1.0]}})";

// 12 deg in rad, the cart-pole's allowed angle (SPEC.md 5).
const double kTwelveDegrees = 12.0 * M_PI / 180.0;

Eigen::MatrixXd Matrix(std::initializer_list<std::initializer_list<double>> rows) {
  Eigen::MatrixXd matrix(static_cast<Eigen::Index>(rows.size()),
                         static_cast<Eigen::Index>(rows.begin()->size()));
  Eigen::Index i = 0;
  for (const auto& row : rows) {
    Eigen::Index j = 0;
    for (double value : row) matrix(i, j++) = value;
    ++i;
  }
  return matrix;
}

Eigen::MatrixXd Diagonal(std::initializer_list<double> values) {
  Eigen::VectorXd diagonal(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double value : values) diagonal[i++] = value;
  return diagonal.asDiagonal();
}

// Exact equality, sizes first (Eigen's == asserts on a size mismatch).
bool Same(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && (a.size() == 0 || a == b);
}

bool SameCartPole(const CartPoleParameters& a, const CartPoleParameters& b) {
  return a.pole_mass == b.pole_mass && a.cart_mass == b.cart_mass &&
         a.pole_length == b.pole_length && a.cart_friction == b.cart_friction &&
         a.gravity == b.gravity && a.dt == b.dt &&
         a.initial_phi_half_width == b.initial_phi_half_width &&
         a.initial_p_half_width == b.initial_p_half_width &&
         a.initial_phi_dot_half_width == b.initial_phi_dot_half_width &&
         a.initial_p_dot_half_width == b.initial_p_dot_half_width;
}

bool SameBox(const std::vector<BoxBoundSpec>& a, const std::vector<BoxBoundSpec>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].state != b[i].state || a[i].lower != b[i].lower || a[i].upper != b[i].upper) {
      return false;
    }
  }
  return true;
}

// Every field of two experiments, exactly: the written documents are equal (each double is
// written in the shortest form that reads back as itself, so equal text is equal values), and
// so are the typed sections a test reads most.
void CompareExperiments(const Experiment& a, const Experiment& b) {
  QCOMPARE(ExperimentToJson(a), ExperimentToJson(b));
  QCOMPARE(a.plant.type(), b.plant.type());
  QCOMPARE(a.policy.type(), b.policy.type());
  QCOMPARE(a.reward.type(), b.reward.type());
  QCOMPARE(a.algorithm.type(), b.algorithm.type());
  QVERIFY(SameBox(RewardBox(a), RewardBox(b)));
  QCOMPARE(a.horizon, b.horizon);
  QCOMPARE(a.gamma, b.gamma);
  QCOMPARE(a.kappa, b.kappa);
  QCOMPARE(a.seed, b.seed);
  QVERIFY(a.groups == b.groups);
  if (a.plant.Holds<CartPoleParameters>()) {
    QVERIFY(SameCartPole(CartPoleOf(a), CartPoleOf(b)));
  }
  if (a.algorithm.Holds<PmmhSpec>()) {
    const MetropolisHastingsOptions& m = PmmhOf(a).mh;
    const MetropolisHastingsOptions& n = PmmhOf(b).mh;
    QCOMPARE(m.iterations, n.iterations);
    QVERIFY(Same(m.proposal_cov, n.proposal_cov));
    QVERIFY(Same(m.prior_mean, n.prior_mean));
    QVERIFY(Same(m.prior_cov, n.prior_cov));
    QVERIFY(Same(m.initial_theta, n.initial_theta));
  }
}

}  // namespace

// An n x n zero matrix as JSON.
std::string Zeros(int n) {
  std::string row = "[";
  for (int j = 0; j < n; ++j) row += j == 0 ? "0" : ", 0";
  row += "]";
  std::string matrix = "[";
  for (int i = 0; i < n; ++i) matrix += (i == 0 ? "" : ", ") + row;
  return matrix + "]";
}

class ExperimentTest : public QObject {
  Q_OBJECT

 private slots:
  void IssueExampleParses() {
    const Experiment e = ParseExperiment(kIssueExample);
    QCOMPARE(e.plant.type(), std::string("linear_gaussian"));
    const LinearGaussianParameters& p = LinearGaussianOf(e);
    QVERIFY(Same(p.A, Matrix({{1.0, 0.05}, {0.0, 0.98}})));
    QVERIFY(Same(p.B, Matrix({{0.0}, {0.05}})));
    QVERIFY(Same(p.W, Matrix({{1e-4, 0.0}, {0.0, 4e-4}})));
    QVERIFY(Same(p.m0, Eigen::Vector2d(0.3, 0.0)));
    QVERIFY(Same(p.S0, Matrix({{0.01, 0.0}, {0.0, 0.01}})));
    QCOMPARE(p.dt, 1.0);  // LinearGaussianParameters' default
    QCOMPARE(e.policy.type(), std::string("linear_gaussian"));
    QCOMPARE(SigmaOf(e), 0.5);
    QCOMPARE(e.reward.type(), std::string("quadratic"));
    QVERIFY(Same(RewardQ(e), Matrix({{1.0, 0.0}, {0.0, 0.1}})));
    QVERIFY(Same(RewardC(e), Matrix({{0.01}})));
    QCOMPARE(RewardFailure(e), -1e8);
    QVERIFY(RewardBox(e).empty());
    QCOMPARE(e.horizon, 50);
    QCOMPARE(e.gamma, 0.99);
    QCOMPARE(e.kappa, 1.0);
    QCOMPARE(e.seed, std::uint64_t{7});
    QCOMPARE(e.algorithm.type(), std::string("pmmh"));
    QCOMPARE(PmmhOf(e).mh.iterations, 5000);
    QCOMPARE(PmmhOf(e).filter.particles, 100);
    QVERIFY(PmmhOf(e).filter.resampling == Resampling::kMultinomial);
    QCOMPARE(PmmhOf(e).filter.ess_threshold, 1.0);
    QVERIFY(Same(PmmhOf(e).mh.proposal_cov, Matrix({{0.1, 0.0}, {0.0, 0.1}})));
    QVERIFY(Same(PmmhOf(e).mh.prior_mean, Eigen::Vector2d(0.0, 0.0)));
    QVERIFY(Same(PmmhOf(e).mh.prior_cov, Matrix({{100.0, 0.0}, {0.0, 100.0}})));
    QVERIFY(Same(PmmhOf(e).mh.initial_theta, Eigen::Vector2d(-1.0, -1.0)));
  }

  void CartPoleDefaults() {
    const Experiment e = ParseExperiment(R"({"plant": {"type": "cart_pole"}})");
    QCOMPARE(e.name, std::string());
    QCOMPARE(e.plant.type(), std::string("cart_pole"));
    QVERIFY(SameCartPole(CartPoleOf(e), CartPoleParameters{}));
    QCOMPARE(CartPoleOf(e).dt, 0.01);
    QCOMPARE(SigmaOf(e), 2.0);  // variance 4, thesis 5.2
    QCOMPARE(e.reward.type(), std::string("quadratic"));
    QVERIFY(Same(RewardQ(e), Diagonal({12.0, 1.25, 2.0, 0.25})));
    QVERIFY(Same(RewardC(e), Matrix({{0.01}})));
    QCOMPARE(RewardFailure(e), -1e8);
    QVERIFY(RewardBox(e).empty());
    QCOMPARE(e.horizon, 1000);
    QCOMPARE(e.gamma, 0.99);
    QCOMPARE(e.kappa, 1.0);
    QCOMPARE(e.seed, std::uint64_t{1});
    QCOMPARE(e.algorithm.type(), std::string("pmmh"));
    QCOMPARE(PmmhOf(e).mh.iterations, 5000);
    QCOMPARE(PmmhOf(e).filter.particles, 1);
    QVERIFY(PmmhOf(e).filter.resampling == Resampling::kMultinomial);
    QCOMPARE(PmmhOf(e).filter.ess_threshold, 1.0);
    QVERIFY(Same(PmmhOf(e).mh.proposal_cov, Diagonal({10.0, 1.0, 1.0, 1.0})));
    QVERIFY(Same(PmmhOf(e).mh.prior_mean, Eigen::VectorXd::Zero(4)));
    QVERIFY(Same(PmmhOf(e).mh.prior_cov, 1000.0 * Eigen::MatrixXd::Identity(4, 4)));
    QVERIFY(Same(PmmhOf(e).mh.initial_theta, Eigen::VectorXd::Zero(4)));
  }

  void CartPoleFieldsOverridable() {
    const Experiment e = ParseExperiment(R"({"plant": {"type": "cart_pole",
        "pole_mass": 0.25, "cart_mass": 1.5, "pole_length": 0.8, "cart_friction": 0,
        "gravity": 9.80665, "dt": 0.02, "initial_phi_half_width": 0.05,
        "initial_p_half_width": 0, "initial_phi_dot_half_width": 0.1,
        "initial_p_dot_half_width": 0.2}})");
    const CartPoleParameters& p = CartPoleOf(e);
    QCOMPARE(p.pole_mass, 0.25);
    QCOMPARE(p.cart_mass, 1.5);
    QCOMPARE(p.pole_length, 0.8);
    QCOMPARE(p.cart_friction, 0.0);
    QCOMPARE(p.gravity, 9.80665);
    QCOMPARE(p.dt, 0.02);
    QCOMPARE(p.initial_phi_half_width, 0.05);
    QCOMPARE(p.initial_p_half_width, 0.0);
    QCOMPARE(p.initial_phi_dot_half_width, 0.1);
    QCOMPARE(p.initial_p_dot_half_width, 0.2);
  }

  void CartPoleRewardDefaults() {
    const Experiment interval =
        ParseExperiment(R"({"plant": {"type": "cart_pole"}, "reward": {"type": "interval"}})");
    QVERIFY(SameBox(BoxOf(interval),
                    {{"phi", -kTwelveDegrees, kTwelveDegrees}, {"p", -1.5, 1.5}}));
    QCOMPARE(IntervalOf(interval).outside, -10.0);

    const Experiment absolute =
        ParseExperiment(R"({"plant": {"type": "cart_pole"}, "reward": {"type": "absolute"}})");
    QVERIFY(AbsoluteOf(absolute).state_weights == std::vector<double>({3.0, 0.85, 0.0, 0.0}));
    QVERIFY(AbsoluteOf(absolute).action_weights == std::vector<double>({0.1}));
    QVERIFY(SameBox(BoxOf(absolute), {{"phi", -kTwelveDegrees, kTwelveDegrees}}));
    QCOMPARE(RewardFailure(absolute), -1000.0);

    const Experiment bounded = ParseExperiment(
        R"({"plant": {"type": "cart_pole"}, "reward": {"type": "bounded_quadratic"}})");
    QVERIFY(Same(RewardQ(bounded), Diagonal({12.0, 1.25, 2.0, 0.25})));
    QVERIFY(Same(RewardC(bounded), Matrix({{0.01}})));
    QVERIFY(SameBox(BoxOf(bounded),
                    {{"phi", -kTwelveDegrees, kTwelveDegrees}, {"p", -1.5, 1.5}}));
    QCOMPARE(RewardFailure(bounded), -1e8);
  }

  void BoxIsListedInStateOrder() {
    const Experiment e = ParseExperiment(R"({"plant": {"type": "cart_pole"},
        "reward": {"type": "interval", "box": {"p_dot": [-3, 3], "p": [-1, 1], "phi": [-0.1, 0.1]}}})");
    QVERIFY(SameBox(BoxOf(e), {{"phi", -0.1, 0.1}, {"p", -1.0, 1.0}, {"p_dot", -3.0, 3.0}}));
  }

  void EveryResamplingSchemeParses() {
    const std::pair<const char*, Resampling> schemes[] = {
        {"multinomial", Resampling::kMultinomial},
        {"systematic", Resampling::kSystematic},
        {"stratified", Resampling::kStratified},
        {"residual", Resampling::kResidual}};
    for (const auto& [name, scheme] : schemes) {
      // (Plain literals: moc 6.4 loses the class after a raw string that starts with a quote.)
      const Experiment e = ParseExperiment(
          "{\"plant\": {\"type\": \"cart_pole\"}, \"algorithm\": {\"resampling\": \"" +
          std::string(name) + "\", \"ess_threshold\": 0.5}}");
      QVERIFY(PmmhOf(e).filter.resampling == scheme);
      QCOMPARE(PmmhOf(e).filter.ess_threshold, 0.5);
    }
  }

  void IntegersMayBeWrittenAsIntegralNumbers() {
    // Tools write 5e4 or 50000.0; both mean 50000. Large seeds keep all 64 bits.
    const Experiment e = ParseExperiment(R"({"plant": {"type": "cart_pole"},
        "horizon": 1e3, "seed": 18446744073709551615,
        "algorithm": {"iterations": 5e4, "particles": 10.0}})");
    QCOMPARE(e.horizon, 1000);
    QCOMPARE(e.seed, std::uint64_t{18446744073709551615u});
    QCOMPARE(PmmhOf(e).mh.iterations, 50000);
    QCOMPARE(PmmhOf(e).filter.particles, 10);
  }

  void BoundaryValuesAreAccepted() {
    // gamma = 1 (no discount), ess_threshold = 1, zero friction and a PSD (singular) Q.
    const Experiment e = ParseExperiment(R"({"plant": {"type": "cart_pole", "cart_friction": 0},
        "reward": {"type": "quadratic", "Q": [[1,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0]], "C": [[0]]},
        "gamma": 1, "horizon": 1, "algorithm": {"iterations": 1, "particles": 1, "ess_threshold": 1}})");
    QCOMPARE(e.gamma, 1.0);
    QCOMPARE(e.horizon, 1);
  }

  void RoundTrip_data() {
    QTest::addColumn<QString>("json");
    QTest::newRow("issue example") << QString(kIssueExample);
    QTest::newRow("cart-pole defaults") << QString(R"({"plant": {"type": "cart_pole"}})");
    for (const char* type : {"interval", "absolute", "quadratic", "bounded_quadratic"}) {
      const QString json = R"({"plant": {"type": "cart_pole"}, "reward": {"type": "%1"}})";
      QTest::newRow(type) << json.arg(type);
    }
    // Doubles that have no short decimal form must come back bit for bit.
    QTest::newRow("awkward values") << QString(R"({"name": "awkward",
        "plant": {"type": "cart_pole", "pole_mass": 0.30000000000000004, "dt": 0.0033333333333333335,
                  "gravity": 9.8100000000000005},
        "policy": {"sigma": 1.4142135623730951},
        "reward": {"type": "absolute", "state_weights": [0.1, 1e-300, 5e-324, 1.7976931348623157e308],
                   "action_weights": [3.141592653589793], "box": {"p": [-1.2345678901234567, 2]},
                   "failure": -123.456},
        "horizon": 7, "gamma": 0.9999999999999999, "kappa": 1e-12, "seed": 18446744073709551615,
        "algorithm": {"iterations": 3, "particles": 17, "resampling": "residual",
                      "ess_threshold": 0.3333333333333333,
                      "proposal_cov": [[2, 0.5, 0, 0], [0.5, 1, 0, 0], [0, 0, 1e-6, 0], [0, 0, 0, 1e6]],
                      "prior_mean": [1, -2, 3.5, 0.1], "initial_theta": [73.8, 15.8, 10.9, 12.7]}})");
    // Policy-gradient algorithms, both step rules, both baselines; the fuzzy controller under
    // PMMH and under a gradient method; groups.
    QTest::newRow("enac eps") << QString(R"({"plant": {"type": "cart_pole"},
        "algorithm": {"type": "enac", "iterations": 7, "episodes": 3, "eps": 0.30000000000000004,
                      "initial_theta": [1, 2, 3, 4.5]}})");
    QTest::newRow("gpomdp fixed") << QString(R"({"plant": {"type": "cart_pole"},
        "algorithm": {"type": "gpomdp", "learning_rate": 1e-5, "baseline": "none"}})");
    QTest::newRow("reinforce defaults") << QString(R"({"plant": {"type": "cart_pole"},
        "algorithm": {"type": "reinforce"}})");
    QTest::newRow("gradient on linear-gaussian") << QString(R"({"plant": {"type": "linear_gaussian",
        "A": [[0.9]], "B": [[1]], "W": [[0.01]], "m0": [1], "S0": [[0.1]]},
        "reward": {"type": "quadratic", "Q": [[1]], "C": [[0.1]]},
        "algorithm": {"type": "enac", "learning_rate": 0.1, "initial_theta": [-0.5]}})");
    QTest::newRow("fuzzy pmmh") << QString(R"({"plant": {"type": "cart_pole"},
        "policy": {"type": "fuzzy_pd", "sigma": 0.001, "error_state": "p", "rate_state": "p_dot",
                   "error_universe": 1, "rate_universe": 0.1, "consequent": 2.5},
        "algorithm": {"type": "pmmh", "iterations": 10, "initial_theta": [1.5, 0.25]}})");
    QTest::newRow("fuzzy enac with groups") << QString(R"({"groups": ["g-1", "thesis.5_1"],
        "plant": {"type": "cart_pole"}, "policy": {"type": "fuzzy_pd"},
        "reward": {"type": "interval", "box": {"phi": [-0.14, 0.14]}}, "gamma": 0.9,
        "algorithm": {"type": "enac", "iterations": 200, "eps": 0.5}})");
  }

  void RoundTrip() {
    QFETCH(QString, json);
    const Experiment first = ParseExperiment(json.toStdString());
    const std::string text = ExperimentToJson(first);
    const Experiment second = ParseExperiment(text);
    CompareExperiments(first, second);
    QCOMPARE(ExperimentToJson(second), text);
  }

  void StringsRoundTrip() {
    // Quotes, control characters and non-ASCII text in the name and description survive.
    Experiment e = ParseExperiment(R"({"plant": {"type": "cart_pole"}})");
    e.name = "r\xc3\xb6und \"trip\" \\ back";
    e.description = "tab\tand newline\n";
    const Experiment back = ParseExperiment(ExperimentToJson(e));
    QCOMPARE(back.name, e.name);
    QCOMPARE(back.description, e.description);
  }

  void WrittenDocumentIsCompleteAndPretty() {
    const std::string text =
        ExperimentToJson(ParseExperiment(R"({"plant": {"type": "cart_pole"}})"));
    for (const char* key : {"\"name\"", "\"description\"", "\"plant\"", "\"pole_mass\"",
                            "\"initial_p_dot_half_width\"", "\"policy\"", "\"sigma\"",
                            "\"reward\"", "\"Q\"", "\"C\"", "\"failure\"", "\"horizon\"",
                            "\"gamma\"", "\"kappa\"", "\"seed\"", "\"algorithm\"",
                            "\"iterations\"", "\"particles\"", "\"resampling\"",
                            "\"ess_threshold\"", "\"proposal_cov\"", "\"prior_mean\"",
                            "\"prior_cov\"", "\"initial_theta\""}) {
      QVERIFY2(text.find(key) != std::string::npos, key);
    }
    // Indent 2, and a matrix row on one line.
    QVERIFY(text.find("\n  \"plant\": {\n    \"type\": \"cart_pole\"") != std::string::npos);
    QVERIFY(text.find("\n      [12.0, 0.0, 0.0, 0.0],\n") != std::string::npos);
  }

  void LoadsAFile() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath("experiment.json");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(kIssueExample);
    file.close();
    const Experiment e = LoadExperimentFile(path.toStdString());
    QCOMPARE(e.seed, std::uint64_t{7});
    QCOMPARE(e.horizon, 50);
  }

  void CartPoleModel() {
    const Experiment e = ParseExperiment(R"({"plant": {"type": "cart_pole", "dt": 0.02},
        "horizon": 20, "gamma": 0.9, "kappa": 0.01, "policy": {"sigma": 1.5}})");
    const ExperimentModel model(e);
    QCOMPARE(model.plant().state_dim(), 4);
    QCOMPARE(model.plant().action_dim(), 1);
    QCOMPARE(model.plant().dt(), 0.02);
    QCOMPARE(model.policy().parameter_dim(), 4);
    QCOMPARE(model.policy().noise_sd(), 1.5);
    QVERIFY(model.policy().parameter_names() ==
            std::vector<std::string>({"k_phi", "k_phi_dot", "k_p", "k_p_dot"}));
    QCOMPARE(model.reward().name(), std::string("quadratic"));
    const double s[4] = {0.1, -0.2, 0.3, 0.4};
    const double a[1] = {2.0};
    const double expected =
        -(12 * 0.01 + 1.25 * 0.04 + 2 * 0.09 + 0.25 * 0.16 + 0.01 * 4.0);
    QCOMPARE(model.reward().Evaluate(s, a), expected);
    QCOMPARE(model.reward().failure_reward(), -1e8);
    const EpisodeModel episode = model.episode();
    QCOMPARE(episode.plant, &model.plant());
    QCOMPARE(episode.policy, &model.policy());
    QCOMPARE(episode.reward, &model.reward());
    QCOMPARE(episode.horizon, 20);
    QCOMPARE(episode.gamma, 0.9);
    QCOMPARE(episode.kappa, 0.01);
    // The model runs: a zero gain lets the pole fall, which the quadratic reward only weighs.
    Rng rng(3);
    const Eigen::VectorXd theta = Eigen::VectorXd::Zero(4);
    const EpisodeReturn result = RunEpisode(episode, theta.data(), rng);
    QVERIFY(std::isfinite(result.discounted_return));
    QVERIFY(result.discounted_return < 0.0);
  }

  void BoxedRewardModels() {
    const ExperimentModel interval(ParseExperiment(
        R"({"plant": {"type": "cart_pole"}, "reward": {"type": "interval", "outside": -3}})"));
    const double a[1] = {0.0};
    const double inside[4] = {0.2, 5.0, 1.4, -5.0};
    const double tilted[4] = {0.21, 0.0, 0.0, 0.0};  // past 12 deg = 0.2094 rad
    const double far[4] = {0.0, 0.0, -1.6, 0.0};
    QCOMPARE(interval.reward().Evaluate(inside, a), 0.0);
    QCOMPARE(interval.reward().Evaluate(tilted, a), -3.0);
    QCOMPARE(interval.reward().Evaluate(far, a), -3.0);
    QCOMPARE(interval.reward().name(), std::string("interval"));

    const ExperimentModel bounded(ParseExperiment(R"({"plant": {"type": "cart_pole"},
        "reward": {"type": "bounded_quadratic", "box": {"p_dot": [-1, 2]}}})"));
    QCOMPARE(bounded.reward().name(), std::string("bounded_quadratic"));
    const double slow[4] = {0.0, 0.0, 0.0, 1.9};
    const double fast[4] = {0.0, 0.0, 0.0, 2.1};
    QVERIFY(!bounded.reward().IsOutsideRegion(slow));
    QVERIFY(bounded.reward().IsOutsideRegion(fast));

    const ExperimentModel absolute(ParseExperiment(
        R"({"plant": {"type": "cart_pole"}, "reward": {"type": "absolute"}})"));
    const double s[4] = {-0.1, 0.2, 7.0, 9.0};
    const double push[1] = {-2.0};
    QCOMPARE(absolute.reward().Evaluate(s, push), -(3 * 0.1 + 0.85 * 0.2 + 0.1 * 2.0));
    QCOMPARE(absolute.reward().failure_reward(), -1000.0);
    QVERIFY(absolute.reward().IsOutsideRegion(tilted));
    QVERIFY(!absolute.reward().IsOutsideRegion(far));  // the cart position is free
  }

  void LinearGaussianModel() {
    const ExperimentModel model(ParseExperiment(kIssueExample));
    QCOMPARE(model.plant().state_dim(), 2);
    QCOMPARE(model.plant().action_dim(), 1);
    QVERIFY(model.plant().state_names() == std::vector<std::string>({"s1", "s2"}));
    QVERIFY(model.policy().parameter_names() == std::vector<std::string>({"k_s1", "k_s2"}));
    QCOMPARE(model.policy().noise_sd(), 0.5);
    const EpisodeModel episode = model.episode();
    QCOMPARE(episode.horizon, 50);
    QCOMPARE(episode.kappa, 1.0);
  }

  void ModelValidatesExperimentsBuiltInCode() {
    Experiment e = ParseExperiment(R"({"plant": {"type": "cart_pole"}})");
    SigmaOf(e) = -1.0;
    try {
      const ExperimentModel model(e);
      QFAIL("a negative sigma was accepted");
    } catch (const ExperimentError& error) {
      QCOMPARE(error.field(), std::string("policy.sigma"));
    }
    // A NaN cannot be written in JSON but can be set in code.
    SigmaOf(e) = 2.0;
    RewardQ(e)(1, 1) = std::nan("");
    try {
      ValidateExperiment(e);
      QFAIL("a NaN in Q was accepted");
    } catch (const ExperimentError& error) {
      QCOMPARE(error.field(), std::string("reward.Q[1][1]"));
      QVERIFY(std::string(error.what()).find("finite") != std::string::npos);
    }
  }
  void FuzzyPolicyParses() {
    const Experiment e = ParseExperiment(R"({"plant": {"type": "cart_pole"},
        "policy": {"type": "fuzzy_pd", "sigma": 0.5, "error_state": "p", "rate_state": "p_dot",
                   "error_universe": 1.25, "rate_universe": 0.5, "consequent": 20}})");
    QCOMPARE(e.policy.type(), std::string("fuzzy_pd"));
    QCOMPARE(SigmaOf(e), 0.5);
    QCOMPARE(FuzzyOf(e).error_state, std::string("p"));
    QCOMPARE(FuzzyOf(e).rate_state, std::string("p_dot"));
    QCOMPARE(FuzzyOf(e).error_universe, 1.25);
    QCOMPARE(FuzzyOf(e).rate_universe, 0.5);
    QCOMPARE(FuzzyOf(e).consequent, 20.0);
    const ExperimentModel model(e);
    const auto* fuzzy = dynamic_cast<const FuzzyPdPolicy*>(&model.policy());
    QVERIFY(fuzzy != nullptr);
    QCOMPARE(fuzzy->parameters().state_dim, 4);
    QCOMPARE(fuzzy->parameters().error_index, 2);
    QCOMPARE(fuzzy->parameters().rate_index, 3);
    QCOMPARE(fuzzy->parameters().sigma, 0.5);
    QCOMPARE(fuzzy->parameters().error_universe, 1.25);
    QCOMPARE(fuzzy->parameters().rate_universe, 0.5);
    QCOMPARE(fuzzy->parameters().consequent, 20.0);
  }

  void FuzzyPolicyDefaults() {
    // Thesis 5.1 / SPEC.md 4: the pole angle and its rate, E = pi/2, D = pi/4, C = 10, sigma
    // 2; theta = (k_e, k_d), so every vector of the algorithm has 2 entries.
    const Experiment e = ParseExperiment(
        R"({"plant": {"type": "cart_pole"}, "policy": {"type": "fuzzy_pd"}})");
    QCOMPARE(SigmaOf(e), 2.0);
    QCOMPARE(FuzzyOf(e).error_state, std::string("phi"));
    QCOMPARE(FuzzyOf(e).rate_state, std::string("phi_dot"));
    QCOMPARE(FuzzyOf(e).error_universe, M_PI / 2);
    QCOMPARE(FuzzyOf(e).rate_universe, M_PI / 4);
    QCOMPARE(FuzzyOf(e).consequent, 10.0);
    QCOMPARE(e.algorithm.type(), std::string("pmmh"));
    QVERIFY(Same(PmmhOf(e).mh.proposal_cov, Diagonal({1.0, 0.1})));
    QVERIFY(Same(PmmhOf(e).mh.prior_mean, Eigen::VectorXd::Zero(2)));
    QVERIFY(Same(PmmhOf(e).mh.prior_cov, 1000.0 * Eigen::MatrixXd::Identity(2, 2)));
    QVERIFY(Same(PmmhOf(e).mh.initial_theta, Eigen::VectorXd::Zero(2)));
    Experiment gradient = e;  // a gradient method on the same policy starts from (0, 0) too
    SetSectionType(gradient, "algorithm", "enac");
    QVERIFY(Same(GradientOf(gradient).initial_theta, Eigen::VectorXd::Zero(2)));
    const ExperimentModel model(e);
    QCOMPARE(model.policy().parameter_dim(), 2);
    QCOMPARE(model.policy().noise_sd(), 2.0);
    QVERIFY(model.policy().parameter_names() == std::vector<std::string>({"k_e", "k_d"}));
    const auto* fuzzy = dynamic_cast<const FuzzyPdPolicy*>(&model.policy());
    QVERIFY(fuzzy != nullptr);
    QCOMPARE(fuzzy->parameters().error_index, 0);
    QCOMPARE(fuzzy->parameters().rate_index, 1);
    // A pole leaning toward +p (phi > 0) pushes the cart toward +p.
    const double theta[2] = {3.0, 0.3};
    const double s[4] = {0.05, 0.0, 0.0, 0.0};
    double a = 0.0;
    model.policy().Mean(theta, s, &a);
    QVERIFY(a > 0.0);
  }

  void FuzzyPolicyOnALinearGaussianPlant() {
    // State names s1, s2 there; one action; PMMH needs its proposal_cov as for any policy.
    const Experiment e = ParseExperiment(R"({"plant": {"type": "linear_gaussian",
        "A": [[1.0, 0.05], [0.0, 0.98]], "B": [[0.0], [0.05]], "W": [[1e-4, 0], [0, 4e-4]],
        "m0": [0.3, 0.0], "S0": [[0.01, 0], [0, 0.01]]},
        "policy": {"type": "fuzzy_pd", "error_state": "s1", "rate_state": "s2"},
        "reward": {"type": "quadratic", "Q": [[1.0, 0], [0, 0.1]], "C": [[0.01]]},
        "horizon": 50, "algorithm": {"proposal_cov": [[0.1, 0], [0, 0.01]]}})");
    const ExperimentModel model(e);
    QCOMPARE(model.policy().parameter_dim(), 2);
    const auto* fuzzy = dynamic_cast<const FuzzyPdPolicy*>(&model.policy());
    QVERIFY(fuzzy != nullptr);
    QCOMPARE(fuzzy->parameters().state_dim, 2);
    QCOMPARE(fuzzy->parameters().error_index, 0);
    QCOMPARE(fuzzy->parameters().rate_index, 1);
  }

  void GradientAlgorithmsParse_data() {
    QTest::addColumn<QString>("type");
    QTest::addColumn<int>("method");
    QTest::newRow("reinforce") << "reinforce" << static_cast<int>(GradientMethod::kReinforce);
    QTest::newRow("gpomdp") << "gpomdp" << static_cast<int>(GradientMethod::kGpomdp);
    QTest::newRow("enac") << "enac" << static_cast<int>(GradientMethod::kEnac);
  }

  void GradientAlgorithmsParse() {
    QFETCH(QString, type);
    QFETCH(int, method);
    const std::string head =
        "{\"plant\": {\"type\": \"cart_pole\"}, \"algorithm\": {\"type\": \"" + type.toStdString() +
        "\", ";
    const Experiment normalised = ParseExperiment(
        head + "\"iterations\": 300, \"episodes\": 20, \"eps\": 0.25, \"baseline\": \"none\", "
               "\"initial_theta\": [1, 2, 3, 4]}}");
    QCOMPARE(normalised.algorithm.type(), type.toStdString());
    QVERIFY(normalised.algorithm.Holds<PolicyGradientOptions>());
    const PolicyGradientOptions& a = GradientOf(normalised);
    QCOMPARE(static_cast<int>(a.method), method);
    QCOMPARE(a.iterations, 300);
    QCOMPARE(a.episodes, 20);
    QVERIFY(a.step_rule == StepRule::kNormalised);
    QCOMPARE(a.eps, 0.25);
    QVERIFY(a.baseline == Baseline::kNone);
    QVERIFY(Same(a.initial_theta, Eigen::Vector4d(1, 2, 3, 4)));

    const Experiment fixed =
        ParseExperiment(head + "\"learning_rate\": 0.002, \"baseline\": \"optimal\"}}");
    QVERIFY(GradientOf(fixed).step_rule == StepRule::kFixed);
    QCOMPARE(GradientOf(fixed).learning_rate, 0.002);
    QVERIFY(GradientOf(fixed).baseline == Baseline::kOptimal);
  }

  void GradientDefaults() {
    // Thesis 5.2's 500 iterations x 100 episodes, the optimal baseline, theta from 0; with
    // neither learning_rate nor eps, the normalised step with eps = 0.1.
    const Experiment e =
        ParseExperiment(R"({"plant": {"type": "cart_pole"}, "algorithm": {"type": "gpomdp"}})");
    const PolicyGradientOptions& g = GradientOf(e);
    QVERIFY(g.method == GradientMethod::kGpomdp);
    QCOMPARE(g.iterations, 500);
    QCOMPARE(g.episodes, 100);
    QVERIFY(g.step_rule == StepRule::kNormalised);
    QCOMPARE(g.eps, 0.1);
    QVERIFY(g.baseline == Baseline::kOptimal);
    QVERIFY(Same(g.initial_theta, Eigen::VectorXd::Zero(4)));
    // Switching the type in code gives the new type's defaults for this plant: a valid run.
    Experiment switched = e;
    SetSectionType(switched, "algorithm", "pmmh");
    ValidateExperiment(switched);
    QVERIFY(Same(PmmhOf(switched).mh.proposal_cov, Diagonal({10.0, 1.0, 1.0, 1.0})));
    QCOMPARE(PmmhOf(switched).mh.iterations, 5000);
    QVERIFY(Same(GradientOf(e).initial_theta, PmmhOf(switched).mh.initial_theta));
    // The written file names the step rule's number only.
    const std::string text = ExperimentToJson(e);
    QVERIFY(text.find("\"eps\": 0.1") != std::string::npos);
    QVERIFY(text.find("learning_rate") == std::string::npos);
    QVERIFY(text.find("particles") == std::string::npos);
    QVERIFY(text.find("\"baseline\": \"optimal\"") != std::string::npos);
  }

  void GradientOnLinearGaussianNeedsNoProposal() {
    const Experiment e = ParseExperiment(R"({"plant": {"type": "linear_gaussian",
        "A": [[0.9]], "B": [[1]], "W": [[0.01]], "m0": [1], "S0": [[0.1]]},
        "reward": {"type": "quadratic", "Q": [[1]], "C": [[0.1]]}, "horizon": 20,
        "algorithm": {"type": "reinforce", "iterations": 2, "episodes": 5}})");
    QVERIFY(Same(GradientOf(e).initial_theta, Eigen::VectorXd::Zero(1)));
    QVERIFY(!e.algorithm.Holds<PmmhSpec>());  // a gradient spec holds no PMMH options
    // Switching it to PMMH needs the proposal the plant has no default for.
    Experiment pmmh = e;
    try {
      SetSectionType(pmmh, "algorithm", "pmmh");
      QFAIL("a linear-Gaussian PMMH without proposal_cov was accepted");
    } catch (const ExperimentError& error) {
      QCOMPARE(error.field(), std::string("algorithm.proposal_cov"));
    }
  }

  void GroupsParse() {
    QVERIFY(ParseExperiment(R"({"plant": {"type": "cart_pole"}})").groups.empty());
    const Experiment e = ParseExperiment(
        R"({"groups": ["thesis-5.2-quadratic", "mine_2"], "plant": {"type": "cart_pole"}})");
    QVERIFY(e.groups == std::vector<std::string>({"thesis-5.2-quadratic", "mine_2"}));
    QVERIFY(ExperimentToJson(e).find("\"groups\": [\"thesis-5.2-quadratic\", \"mine_2\"]") !=
            std::string::npos);
    QVERIFY(ParseExperiment(R"({"groups": [], "plant": {"type": "cart_pole"}})").groups.empty());
  }

  void MakePolicyGradientRunsTheExperiment() {
    const Experiment e = ParseExperiment(R"({"plant": {"type": "cart_pole"}, "horizon": 30,
        "seed": 5, "algorithm": {"type": "gpomdp", "iterations": 3, "episodes": 4, "eps": 0.04}})");
    const ExperimentModel model(e);
    const std::unique_ptr<PolicyGradient> learner = MakePolicyGradient(model);
    QVERIFY(learner->options().method == GradientMethod::kGpomdp);
    QCOMPARE(learner->options().episodes, 4);
    learner->Initialize();
    while (!learner->done()) learner->Step();
    QCOMPARE(learner->iterations_done(), 3);
    // Normalised step: theta moves sqrt(eps) = 0.2 per iteration.
    QVERIFY(std::abs(learner->history()[1].theta.norm() - 0.2) < 1e-9);
    // Same seed, same run; the seed override gives another.
    const std::unique_ptr<PolicyGradient> again = MakePolicyGradient(model);
    again->Initialize();
    while (!again->done()) again->Step();
    QVERIFY(again->theta() == learner->theta());
    const std::unique_ptr<PolicyGradient> other = MakePolicyGradient(model, 6);
    other->Initialize();
    while (!other->done()) other->Step();
    QVERIFY(other->theta() != learner->theta());
  }

  void TheTypeDecidesTheGradientMethod() {
    Experiment e = ParseExperiment(R"({"plant": {"type": "cart_pole"}, "horizon": 10,
        "algorithm": {"type": "enac", "iterations": 1, "episodes": 2}})");
    GradientOf(e).method = GradientMethod::kReinforce;  // stale, as code might leave it
    const ExperimentModel model(e);
    QVERIFY(MakePolicyGradient(model)->options().method == GradientMethod::kEnac);
  }

  void RunnersRefuseTheOtherFamily() {
    const ExperimentModel pmmh(ParseExperiment(R"({"plant": {"type": "cart_pole"}})"));
    try {
      MakePolicyGradient(pmmh);
      QFAIL("a pmmh experiment made a policy gradient");
    } catch (const ExperimentError& error) {
      QCOMPARE(error.field(), std::string("algorithm.type"));
      QVERIFY(std::string(error.what()).find("not a policy-gradient method") != std::string::npos);
    }
    const ExperimentModel enac(
        ParseExperiment(R"({"plant": {"type": "cart_pole"}, "algorithm": {"type": "enac"}})"));
    try {
      MakePmmhSampler(enac);
      QFAIL("an enac experiment made a PMMH sampler");
    } catch (const ExperimentError& error) {
      QCOMPARE(error.field(), std::string("algorithm.type"));
    }
  }

  void PmmhRunsTheFuzzyController() {
    const Experiment e = ParseExperiment(R"({"plant": {"type": "cart_pole"}, "horizon": 50,
        "policy": {"type": "fuzzy_pd"}, "kappa": 0.01,
        "algorithm": {"iterations": 20, "initial_theta": [3, 0.3]}})");
    const ExperimentModel model(e);
    const std::unique_ptr<MetropolisHastings> sampler = MakePmmhSampler(model);
    sampler->Initialize();
    while (!sampler->done()) sampler->Step();
    QCOMPARE(sampler->samples().size(), std::size_t{21});
    QCOMPARE(sampler->samples().back().theta.size(), Eigen::Index{2});
    QVERIFY(std::isfinite(sampler->samples().back().log_j_hat));
  }

  void ModelValidatesGradientAndFuzzyFieldsBuiltInCode() {
    Experiment e =
        ParseExperiment(R"({"plant": {"type": "cart_pole"}, "algorithm": {"type": "enac"}})");
    const auto field_of = [](const Experiment& experiment) {
      try {
        ValidateExperiment(experiment);
      } catch (const ExperimentError& error) {
        return error.field();
      }
      return std::string("(accepted)");
    };
    Experiment bad = e;
    GradientOf(bad).eps = -1.0;
    QCOMPARE(field_of(bad), std::string("algorithm.eps"));
    bad = e;
    GradientOf(bad).step_rule = StepRule::kFixed;
    GradientOf(bad).learning_rate = 0.0;
    QCOMPARE(field_of(bad), std::string("algorithm.learning_rate"));
    bad = e;
    GradientOf(bad).episodes = 0;
    QCOMPARE(field_of(bad), std::string("algorithm.episodes"));
    bad = e;
    GradientOf(bad).initial_theta[2] = std::nan("");
    QCOMPARE(field_of(bad), std::string("algorithm.initial_theta[2]"));
    bad = e;
    SetSectionType(bad, "policy", "fuzzy_pd");  // theta must shrink to (k_e, k_d)
    QCOMPARE(field_of(bad), std::string("algorithm.initial_theta"));
    GradientOf(bad).initial_theta = Eigen::Vector2d(1, 0.1);
    QCOMPARE(field_of(bad), std::string("(accepted)"));
    FuzzyOf(bad).consequent = std::nan("");
    QCOMPARE(field_of(bad), std::string("policy.consequent"));
    FuzzyOf(bad).consequent = 10.0;
    FuzzyOf(bad).rate_state = "omega";
    QCOMPARE(field_of(bad), std::string("policy.rate_state"));
    bad = e;
    bad.groups = {"ok", ""};
    QCOMPARE(field_of(bad), std::string("groups[1]"));
  }

  void PantographKeysRoundTrip() {
    // Every PantographParameters field is a plant key: unset keys take the struct's defaults,
    // given ones are read, and the written file reads back the same experiment.
    const Experiment e = ParseExperiment(
        "{\"plant\": {\"type\": \"pantograph\", \"base\": 0.05, \"torque_limit\": 2.5, "
        "\"model_friction_scale\": 0, \"control_law\": \"plain_pd\"}, "
        "\"policy\": {\"type\": \"task_space_pd\", \"sigma\": 0.5}, "
        "\"reward\": {\"type\": \"quadratic\", \"Q\": " + Zeros(9) + ", \"C\": " + Zeros(2) +
        "}, \"horizon\": 100, \"algorithm\": {\"type\": \"adaptive_pd\", \"iterations\": 7, "
        "\"delta\": 0.01, \"initial_theta\": [1, 2, 3, 4]}}");
    const PantographParameters defaults;
    const PantographParameters& p = PantographOf(e);
    QCOMPARE(p.geometry.base, 0.05);
    QCOMPARE(p.geometry.l3, defaults.geometry.l3);
    QCOMPARE(p.torque_limit, 2.5);
    QCOMPARE(p.model_friction_scale, 0.0);
    QCOMPARE(p.dt, defaults.dt);
    QCOMPARE(p.reference_radius, defaults.reference_radius);
    QVERIFY(p.control_law == PantographControlLaw::kPlainPd);
    // adaptive_pd is neither PMMH nor a policy gradient.
    QVERIFY(e.algorithm.Holds<AdaptivePdOptions>());
    QVERIFY(!e.algorithm.Holds<PolicyGradientOptions>());
    QVERIFY(!e.algorithm.Holds<PmmhSpec>());
    const AdaptivePdOptions& a = AdaptivePdOf(e);
    QCOMPARE(a.max_iterations, 7);
    QCOMPARE(a.delta, 0.01);
    QCOMPARE(a.eta, AdaptivePdOptions{}.eta);
    QVERIFY(Same(a.initial_theta, Eigen::Vector4d(1, 2, 3, 4)));
    const std::string text = ExperimentToJson(e);
    for (const char* key : {"\"l1\"", "\"base\"", "\"proximal_mass_left\"", "\"motor_inertia\"",
                            "\"workspace_y_max\"", "\"reference_ramp_time\"",
                            "\"singularity_margin\"", "\"model_mass_scale\"", "\"control_law\"",
                            "\"eta\"", "\"error_unit\"", "\"gain_floor\""}) {
      QVERIFY2(text.find(key) != std::string::npos, key);
    }
    QVERIFY(text.find("particles") == std::string::npos);
    QCOMPARE(ExperimentToJson(ParseExperiment(text)), text);
    // The model builds the task-space PD policy on the plant's error states, and the runner.
    const ExperimentModel model(e);
    QCOMPARE(model.policy().parameter_dim(), 4);
    QCOMPARE(model.policy().parameter_names().front(), std::string("kp_x"));
    const AdaptivePdRunner runner(model, std::nullopt);
    QCOMPARE(runner.objective_name(), std::string("mean_abs_error_mm"));
    QCOMPARE(runner.iterations_total(), 7);
    QVERIFY_THROWS_EXCEPTION(ExperimentError, MakePmmhSampler(model));
    QVERIFY_THROWS_EXCEPTION(ExperimentError, MakePolicyGradient(model));
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::ExperimentTest)
#include "experiment_test.moc"
