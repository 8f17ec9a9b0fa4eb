// Every bad experiment (issue 2, points 5 and 6) must throw ExperimentError naming the JSON path
// of the field and the problem; none may crash or slip through. Each case edits a valid base
// document by one string replacement, and checks the replaced text is really there, so a
// change to the base cannot make a case pass vacuously.
#include <optional>
#include <string>

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "experiment/experiment.h"

namespace bps {
namespace {

// A complete, valid cart-pole experiment.
const char* const kCartPole = R"({"name": "base", "description": "a valid cart-pole experiment",
 "plant": {"type": "cart_pole", "pole_mass": 0.5, "dt": 0.01, "gravity": 9.81},
 "policy": {"type": "linear_gaussian", "sigma": 2.0},
 "reward": {"type": "quadratic", "Q": [[12, 0, 0, 0], [0, 1.25, 0, 0], [0, 0, 2, 0], [0, 0, 0, 0.25]],
            "C": [[0.01]], "failure": -1e8},
 "horizon": 1000, "gamma": 0.99, "kappa": 1, "seed": 1,
 "algorithm": {"type": "pmmh", "iterations": 100, "particles": 1, "resampling": "multinomial",
               "ess_threshold": 1,
               "proposal_cov": [[10, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
               "prior_mean": [0, 0, 0, 0],
               "prior_cov": [[1000, 0, 0, 0], [0, 1000, 0, 0], [0, 0, 1000, 0], [0, 0, 0, 1000]],
               "initial_theta": [0, 0, 0, 0]}})";

// The reward of kCartPole, to swap for other rewards.
const char* const kReward = R"("reward": {"type": "quadratic", "Q": [[12, 0, 0, 0], [0, 1.25, 0, 0], [0, 0, 2, 0], [0, 0, 0, 0.25]],
            "C": [[0.01]], "failure": -1e8})";

// The example of issue 2, point 5.
const char* const kLinearGaussian = R"({"plant": {"type": "linear_gaussian", "A": [[1.0, 0.05], [0.0, 0.98]], "B": [[0.0], [0.05]],
           "W": [[1e-4, 0], [0, 4e-4]], "m0": [0.3, 0.0], "S0": [[0.01, 0], [0, 0.01]]},
 "policy": {"type": "linear_gaussian", "sigma": 0.5},
 "reward": {"type": "quadratic", "Q": [[1.0, 0], [0, 0.1]], "C": [[0.01]]},
 "horizon": 50, "gamma": 0.99, "kappa": 1.0, "seed": 7,
 "algorithm": {"type": "pmmh", "iterations": 5000, "particles": 100, "resampling": "multinomial",
               "proposal_cov": [[0.1, 0], [0, 0.1]], "prior_mean": [0, 0],
               "prior_cov": [[100, 0], [0, 100]], "initial_theta": [-1.0, -1.0]}})";

// A valid eNAC experiment on the cart-pole, and one of the fuzzy controller under GPOMDP.
const char* const kEnac = R"({"name": "enac", "groups": ["g1", "g2"],
 "plant": {"type": "cart_pole"},
 "policy": {"type": "linear_gaussian", "sigma": 2.0},
 "algorithm": {"type": "enac", "iterations": 500, "episodes": 100, "eps": 0.1,
               "baseline": "optimal", "initial_theta": [0, 0, 0, 0]}})";
const char* const kFuzzy = R"({"plant": {"type": "cart_pole"},
 "policy": {"type": "fuzzy_pd", "sigma": 2.0, "error_state": "phi", "rate_state": "phi_dot",
            "error_universe": 1.5708, "rate_universe": 0.7854, "consequent": 10},
 "reward": {"type": "interval", "box": {"phi": [-0.14, 0.14]}}, "gamma": 0.9,
 "algorithm": {"type": "gpomdp", "iterations": 200, "episodes": 100, "learning_rate": 0.01,
               "initial_theta": [0, 0]}})";
// A two-action linear-Gaussian plant (states s1, s2) with the fuzzy controller.
const char* const kFuzzyTwoActions = R"({"plant": {"type": "linear_gaussian", "A": [[1.0, 0.05], [0.0, 0.98]], "B": [[0.0, 1.0], [0.05, 0.0]],
           "W": [[1e-4, 0], [0, 4e-4]], "m0": [0.3, 0.0], "S0": [[0.01, 0], [0, 0.01]]},
 "policy": {"type": "fuzzy_pd", "error_state": "s1", "rate_state": "s2"},
 "reward": {"type": "quadratic", "Q": [[1.0, 0], [0, 0.1]], "C": [[0.01, 0], [0, 0.01]]},
 "horizon": 50, "algorithm": {"type": "enac", "initial_theta": [0, 0]}})";

// A valid adaptive-PD experiment on the pantograph (issue 4), with a few plant keys given.
const char* const kPantograph = R"({"plant": {"type": "pantograph", "l1": 0.22514, "dt": 0.001,
           "model_mass_scale": 0.8, "control_law": "computed_torque"},
 "policy": {"type": "task_space_pd", "sigma": 0.03},
 "reward": {"type": "quadratic", "Q": [[1, 0, 0, 0, 0, 0, 0, 0, 0], [0, 1, 0, 0, 0, 0, 0, 0, 0],
   [0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0],
   [0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0],
   [0, 0, 0, 0, 0, 0, 0, 0, 0]], "C": [[0, 0], [0, 0]]},
 "horizon": 5000,
 "algorithm": {"type": "adaptive_pd", "iterations": 20, "eta": 0.001, "error_unit": 1e-4,
               "initial_theta": [100, 100, 20, 20]}})";

// The error ParseExperiment throws, or nullopt when it accepts the text. Any other exception
// escapes and fails the test.
std::optional<ExperimentError> ParseError(const std::string& text) {
  try {
    ParseExperiment(text);
  } catch (const ExperimentError& error) {
    return error;
  }
  return std::nullopt;
}

std::optional<ExperimentError> LoadError(const std::string& path) {
  try {
    LoadExperimentFile(path);
  } catch (const ExperimentError& error) {
    return error;
  }
  return std::nullopt;
}

void CheckError(const std::optional<ExperimentError>& error, const QString& field,
                const QString& fragment) {
  QVERIFY2(error.has_value(), "no ExperimentError was thrown");
  const QString message = QString::fromStdString(error->what());
  QVERIFY2(message.contains(fragment), qPrintable("message: " + message));
  QCOMPARE(QString::fromStdString(error->field()), field);
  // what() is "field: problem" (or the problem alone for a document-level error).
  if (!field.isEmpty()) QVERIFY2(message.startsWith(field + ": "), qPrintable(message));
}

}  // namespace

class ExperimentErrorsTest : public QObject {
  Q_OBJECT

 private slots:
  void BaseDocumentsAreValid() {
    QVERIFY(!ParseError(kCartPole).has_value());
    QVERIFY(!ParseError(kLinearGaussian).has_value());
    QVERIFY(!ParseError(kEnac).has_value());
    QVERIFY(!ParseError(kFuzzy).has_value());
    QVERIFY(!ParseError(kPantograph).has_value());
    // The two-action base is valid once its policy is linear (and theta has 2 x 2 entries).
    const QString two_actions_linear =
        QString(kFuzzyTwoActions)
            .replace(R"({"type": "fuzzy_pd", "error_state": "s1", "rate_state": "s2"})",
                     R"({"type": "linear_gaussian"})")
            .replace(R"("initial_theta": [0, 0])", R"("initial_theta": [0, 0, 0, 0])");
    QVERIFY(!ParseError(two_actions_linear.toStdString()).has_value());
  }

  void BadDocument_data() {
    QTest::addColumn<QString>("base");
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("fragment");
    const QString cart = kCartPole;
    const QString lg = kLinearGaussian;
    const QString interval = QString(kCartPole).replace(
        kReward, R"("reward": {"type": "interval", "box": {"phi": [-0.2, 0.2], "p": [-1.5, 1.5]}})");
    const auto row = [](const char* name, const QString& base, const QString& from,
                        const QString& to, const QString& field, const QString& fragment) {
      QTest::newRow(name) << base << from << to << field << fragment;
    };

    // Malformed JSON: the parser's position.
    row("malformed", cart, R"("horizon": 1000,)", "\"horizon\": 1000,\n  x", "",
        "malformed JSON at line 7, column");
    row("trailing comma", cart, R"("seed": 1,)", R"("seed": 1,,)", "", "malformed JSON at line");
    row("trailing garbage", cart, R"("initial_theta": [0, 0, 0, 0]}})",
        R"("initial_theta": [0, 0, 0, 0]}} {})", "", "malformed JSON at line");
    row("unterminated", cart, R"("initial_theta": [0, 0, 0, 0]}})", R"("initial_theta": [0, 0)",
        "", "malformed JSON");
    row("NaN literal", cart, R"("kappa": 1,)", R"("kappa": NaN,)", "", "malformed JSON");
    row("top level array", cart, cart, "[1, 2]", "", "expected an experiment");

    // Unknown keys, at every level.
    row("unknown top key", cart, R"("horizon": 1000)", R"("horizn": 1000)", "",
        "unknown key 'horizn'");
    row("unknown plant key", cart, R"("pole_mass": 0.5)", R"("pole_mas": 0.5)", "plant",
        "unknown key 'pole_mas'");
    row("unknown lg plant key", lg, R"("m0": [0.3, 0.0])", R"("m0": [0.3, 0.0], "dt_s": 1)",
        "plant", "unknown key 'dt_s'");
    row("unknown policy key", cart, R"("sigma": 2.0)", R"("sigma": 2.0, "mean": 0)", "policy",
        "unknown key 'mean'");
    row("unknown reward key", cart, R"("C": [[0.01]])", R"("Qq": 1, "C": [[0.01]])", "reward",
        "unknown key 'Qq'");
    row("box on quadratic", cart, R"("failure": -1e8)", R"("failure": -1e8, "box": {})",
        "reward", "unknown key 'box'");
    row("unknown algorithm key", cart, R"("particles": 1)", R"("particle": 1)", "algorithm",
        "unknown key 'particle'");
    row("duplicate key", cart, R"("kappa": 1,)", R"("kappa": 1, "kappa": 2,)", "",
        "duplicate key 'kappa'");
    row("duplicate nested key", cart, R"("particles": 1,)", R"("particles": 1, "particles": 2,)",
        "algorithm", "duplicate key 'particles'");

    // The pantograph, its policy and adaptive PD (issue 4).
    const QString panto = kPantograph;
    row("unknown pantograph key", panto, R"("l1": 0.22514)", R"("link1": 0.22514)", "plant",
        "unknown key 'link1'");
    row("pantograph key not a number", panto, R"("dt": 0.001)", R"("dt": "fast")", "plant.dt",
        "expected a finite number");
    row("unknown control law", panto, R"("computed_torque")", R"("torque")", "plant.control_law",
        "unknown control law 'torque' (known: computed_torque, plain_pd)");
    row("pantograph dt zero", panto, R"("dt": 0.001)", R"("dt": 0)", "plant.dt", "");
    row("pantograph negative link", panto, R"("l1": 0.22514)", R"("l1": -0.2)", "plant.l1", "");
    row("task_space_pd policy key", panto, R"("sigma": 0.03})", R"("sigma": 0.03, "k": 1})",
        "policy", "unknown key 'k' for type 'task_space_pd'");
    row("task_space_pd sigma", panto, R"("sigma": 0.03})", R"("sigma": 0})", "policy.sigma",
        "must be a finite number > 0");
    row("task_space_pd on the cart-pole", cart, R"({"type": "linear_gaussian", "sigma": 2.0})",
        R"({"type": "task_space_pd"})", "policy.type", "drives two actions");
    row("adaptive_pd with a linear policy", panto, R"({"type": "task_space_pd", "sigma": 0.03})",
        R"({"type": "linear_gaussian", "sigma": 0.03})", "algorithm.type",
        "adapts the gains of a task_space_pd policy");
    row("pmmh key with adaptive_pd", panto, R"("eta": 0.001,)", R"("eta": 0.001, "particles": 1,)",
        "algorithm", "unknown key 'particles' for type 'adaptive_pd'");
    row("adaptive_pd key with pmmh", cart, R"("particles": 1,)", R"("particles": 1, "eta": 1,)",
        "algorithm", "unknown key 'eta' for type 'pmmh'");
    row("adaptive_pd eta zero", panto, R"("eta": 0.001)", R"("eta": 0)", "algorithm.eta",
        "must be a finite number > 0");
    row("adaptive_pd error_unit", panto, R"("error_unit": 1e-4)", R"("error_unit": -1)",
        "algorithm.error_unit", "must be a finite number > 0");
    row("adaptive_pd iterations", panto, R"("iterations": 20)", R"("iterations": 0)",
        "algorithm.iterations", "must be an integer >= 1");
    row("adaptive_pd negative epsilon", panto, R"("eta": 0.001,)",
        R"("eta": 0.001, "epsilon": -1,)", "algorithm.epsilon", "must be a finite number >= 0");
    row("adaptive_pd theta length", panto, R"([100, 100, 20, 20])", R"([100, 100, 20])",
        "algorithm.initial_theta", "expected 4 numbers, got 3");
    row("adaptive_pd theta below floor", panto, R"("eta": 0.001,)",
        R"("eta": 0.001, "gain_floor": 50,)", "algorithm.initial_theta[2]",
        "must be >= gain_floor 50, got 20");

    // Unknown or missing types.
    row("unknown plant type", cart, R"("type": "cart_pole")", R"("type": "foo")", "plant.type",
        "unknown plant type 'foo' (known: cart_pole, linear_gaussian, pantograph, ballbot)");
    row("missing plant type", cart, R"("type": "cart_pole", )", "", "plant.type", "required");
    row("missing plant", cart,
        R"("plant": {"type": "cart_pole", "pole_mass": 0.5, "dt": 0.01, "gravity": 9.81},)", "",
        "plant", "required");
    row("plant type not a string", cart, R"("type": "cart_pole")", R"("type": 5)", "plant.type",
        "expected a string, got 5");
    row("unknown policy type", cart, R"("type": "linear_gaussian")", R"("type": "fuzzy")",
        "policy.type", "unknown policy type 'fuzzy' (known: linear_gaussian, fuzzy_pd, "
        "task_space_pd)");
    row("unknown reward type", cart, R"("type": "quadratic")", R"("type": "cubic")",
        "reward.type", "unknown reward type 'cubic' (known: interval, absolute, quadratic, "
        "bounded_quadratic)");
    row("unknown algorithm type", cart, R"("type": "pmmh")", R"("type": "mh")", "algorithm.type",
        "unknown algorithm type 'mh' (known: pmmh, smc_tempered, enac, gpomdp, reinforce, adaptive_pd)");
    row("unknown resampling", cart, R"("multinomial")", R"("bogus")", "algorithm.resampling",
        "unknown resampling scheme 'bogus' (known: multinomial, systematic, stratified, "
        "residual)");

    // Sizes.
    row("proposal 3x4", cart, R"([[10, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])",
        R"([[10, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])", "algorithm.proposal_cov",
        "expected a 4x4 matrix, got 3x4");
    row("prior_mean length", cart, R"("prior_mean": [0, 0, 0, 0])", R"("prior_mean": [0, 0, 0])",
        "algorithm.prior_mean", "expected 4 numbers, got 3");
    row("initial_theta length", lg, R"("initial_theta": [-1.0, -1.0])",
        R"("initial_theta": [-1.0])", "algorithm.initial_theta", "expected 2 numbers, got 1");
    row("prior_cov size", lg, R"("prior_cov": [[100, 0], [0, 100]])", R"("prior_cov": [[100]])",
        "algorithm.prior_cov", "expected a 2x2 matrix, got 1x1");
    row("reward C size", cart, R"("C": [[0.01]])", R"("C": [[0.01, 0], [0, 1]])", "reward.C",
        "expected a 1x1 matrix, got 2x2");
    row("reward Q size", lg, R"("Q": [[1.0, 0], [0, 0.1]])", R"("Q": [[1.0]])", "reward.Q",
        "expected a 2x2 matrix, got 1x1");
    row("A not square", lg, R"("A": [[1.0, 0.05], [0.0, 0.98]])", R"("A": [[1.0, 0.05]])",
        "plant.A", "expected a square matrix with at least one row, got 1x2");
    row("A empty", lg, R"("A": [[1.0, 0.05], [0.0, 0.98]])", R"("A": [])", "plant.A",
        "got 0x0");
    row("B rows", lg, R"("B": [[0.0], [0.05]])", R"("B": [[0.0]])", "plant.B",
        "expected a 2xda matrix");
    row("W size", lg, R"("W": [[1e-4, 0], [0, 4e-4]])", R"("W": [[1e-4]])", "plant.W",
        "expected a 2x2 matrix, got 1x1");
    row("m0 length", lg, R"("m0": [0.3, 0.0])", R"("m0": [0.3])", "plant.m0",
        "expected 2 numbers, got 1");
    row("ragged rows", cart, R"([[12, 0, 0, 0], [0, 1.25, 0, 0],)", R"([[12, 0, 0, 0], [0, 1.25, 0],)",
        "reward.Q", "rows have different lengths: row 0 has 4 numbers, row 1 has 3");
    row("matrix of numbers", lg, R"("S0": [[0.01, 0], [0, 0.01]])", R"("S0": [0.01, 0.01])",
        "plant.S0[0]", "expected a matrix row (an array of numbers), got 0.01");

    // Definiteness and symmetry.
    row("prior_cov singular", cart, R"([[1000, 0, 0, 0], [0, 1000, 0, 0],)",
        R"([[1000, 0, 0, 0], [0, 0, 0, 0],)", "algorithm.prior_cov",
        "must be symmetric positive definite, but its smallest eigenvalue is 0");
    row("proposal indefinite", lg, R"("proposal_cov": [[0.1, 0], [0, 0.1]])",
        R"("proposal_cov": [[1, 2], [2, 1]])", "algorithm.proposal_cov",
        "must be symmetric positive definite, but its smallest eigenvalue is -0.99");
    row("proposal not symmetric", lg, R"("proposal_cov": [[0.1, 0], [0, 0.1]])",
        R"("proposal_cov": [[0.1, 0.01], [0, 0.1]])", "algorithm.proposal_cov",
        "must be symmetric positive definite, but [0][1] = 0.01 differs from [1][0] = 0");
    row("Q negative", cart, R"([0, 0, 2, 0])", R"([0, 0, -2, 0])", "reward.Q",
        "must be symmetric positive semi-definite, but its smallest eigenvalue is -2");
    row("Q not symmetric", lg, R"("Q": [[1.0, 0], [0, 0.1]])", R"("Q": [[1.0, 0.2], [0, 0.1]])",
        "reward.Q", "must be symmetric positive semi-definite, but [0][1]");
    row("C negative", cart, R"("C": [[0.01]])", R"("C": [[-0.01]])", "reward.C",
        "positive semi-definite");
    row("W indefinite", lg, R"("W": [[1e-4, 0], [0, 4e-4]])", R"("W": [[1e-4, 1], [1, 4e-4]])",
        "plant.W", "positive semi-definite");
    row("S0 not symmetric", lg, R"("S0": [[0.01, 0], [0, 0.01]])",
        R"("S0": [[0.01, 0.001], [0, 0.01]])", "plant.S0", "symmetric positive semi-definite");

    // Ranges.
    row("particles 0", cart, R"("particles": 1)", R"("particles": 0)", "algorithm.particles",
        "must be an integer >= 1, got 0");
    row("particles negative", cart, R"("particles": 1)", R"("particles": -5)",
        "algorithm.particles", "must be an integer >= 1, got -5");
    row("particles fractional", cart, R"("particles": 1)", R"("particles": 2.5)",
        "algorithm.particles", "must be an integer, got 2.5");
    row("particles huge", cart, R"("particles": 1)", R"("particles": 1e12)", "algorithm.particles",
        "must be an integer between -2147483648 and 2147483647, got 1e+12");
    row("iterations 0", cart, R"("iterations": 100)", R"("iterations": 0)", "algorithm.iterations",
        "must be an integer >= 1, got 0");
    row("horizon 0", cart, R"("horizon": 1000)", R"("horizon": 0)", "horizon",
        "must be an integer >= 1, got 0");
    row("gamma 0", cart, R"("gamma": 0.99)", R"("gamma": 0)", "gamma", "must be in (0, 1], got 0");
    row("gamma above 1", cart, R"("gamma": 0.99)", R"("gamma": 1.5)", "gamma",
        "must be in (0, 1], got 1.5");
    row("kappa 0", cart, R"("kappa": 1)", R"("kappa": 0)", "kappa",
        "must be a finite number > 0, got 0");
    row("kappa negative", cart, R"("kappa": 1)", R"("kappa": -0.5)", "kappa",
        "must be a finite number > 0, got -0.5");
    row("sigma 0", cart, R"("sigma": 2.0)", R"("sigma": 0)", "policy.sigma",
        "must be a finite number > 0, got 0");
    row("sigma negative", lg, R"("sigma": 0.5)", R"("sigma": -0.5)", "policy.sigma",
        "must be a finite number > 0");
    row("ess_threshold 0", cart, R"("ess_threshold": 1)", R"("ess_threshold": 0)",
        "algorithm.ess_threshold", "must be in (0, 1], got 0");
    row("ess_threshold above 1", cart, R"("ess_threshold": 1)", R"("ess_threshold": 1.01)",
        "algorithm.ess_threshold", "must be in (0, 1], got 1.01");
    row("pole_mass 0", cart, R"("pole_mass": 0.5)", R"("pole_mass": 0)", "plant.pole_mass",
        "must be a finite number > 0, got 0");
    row("dt negative", cart, R"("dt": 0.01)", R"("dt": -0.01)", "plant.dt", "> 0");
    row("gravity negative", cart, R"("gravity": 9.81)", R"("gravity": -9.81)", "plant.gravity",
        "must be a finite number >= 0, got -9.81");
    row("lg dt 0", lg, R"("m0": [0.3, 0.0])", R"("m0": [0.3, 0.0], "dt": 0)", "plant.dt", "> 0");
    row("seed negative", cart, R"("seed": 1)", R"("seed": -1)", "seed",
        "must be a non-negative integer, got -1");
    row("seed fractional", cart, R"("seed": 1)", R"("seed": 1.5)", "seed",
        "must be a non-negative integer, got 1.5");
    row("seed too large", cart, R"("seed": 1)", R"("seed": 1e20)", "seed",
        "must be a non-negative integer");

    // Non-numbers where numbers belong, nested nonsense, overflow.
    row("null element", lg, R"("A": [[1.0, 0.05], [0.0, 0.98]])",
        R"("A": [[1.0, 0.05], [null, 0.98]])", "plant.A[1][0]",
        "expected a finite number, got null");
    row("string number", cart, R"("kappa": 1)", R"("kappa": "1")", "kappa",
        "expected a finite number, got the string \"1\"");
    row("boolean number", cart, R"("gamma": 0.99)", R"("gamma": true)", "gamma",
        "expected a finite number, got true");
    row("array for number", cart, R"("sigma": 2.0)", R"("sigma": [2.0])", "policy.sigma",
        "expected a finite number, got an array of 1 elements");
    row("object for number", cart, R"("horizon": 1000)", R"("horizon": {"n": 1000})", "horizon",
        "expected an integer, got an object");
    row("string in matrix", cart, R"([0, 1.25, 0, 0])", R"([0, "1.25", 0, 0])", "reward.Q[1][1]",
        "expected a finite number, got the string \"1.25\"");
    row("number for object", cart, R"("policy": {"type": "linear_gaussian", "sigma": 2.0})",
        R"("policy": 2.0)", "policy", "expected an object ({...}), got 2");
    row("string for matrix", lg, R"("B": [[0.0], [0.05]])", R"("B": "[[0.0], [0.05]]")",
        "plant.B", "expected a matrix (an array of rows), got the string");
    row("number for vector", lg, R"("m0": [0.3, 0.0])", R"("m0": 0.3)", "plant.m0",
        "expected an array of numbers, got 0.3");
    row("name not a string", cart, R"("name": "base")", R"("name": 3)", "name",
        "expected a string, got 3");
    row("overflow 1e999", cart, R"("kappa": 1)", R"("kappa": 1e999)", "kappa",
        "number '1e999' is outside the range of a double");
    row("overflow negative", cart, R"("gravity": 9.81)", R"("gravity": -1e400)", "plant.gravity",
        "outside the range of a double");
    row("overflow in matrix", cart, R"([0, 0, 0, 1000]])", R"([0, 0, 0, 1e400]])",
        "algorithm.prior_cov[3][3]", "outside the range of a double");
    row("overflow long integer", cart, R"("horizon": 1000)",
        QString(R"("horizon": 1%1)").arg(QString(400, '0')), "horizon",
        "outside the range of a double");
    row("deep nesting", cart, R"("policy": {"type": "linear_gaussian", "sigma": 2.0})",
        QString(R"("policy": %1%2)").arg(QString(100000, '['), QString(100000, ']')),
        QString("policy") + QString("[0]").repeated(63),
        "nested deeper than 64 levels (no experiment field is)");

    // Boxes.
    row("box unknown state", interval, R"("phi": [-0.2, 0.2])", R"("theta": [-0.2, 0.2])",
        "reward.box", "unknown state 'theta' (states: phi, phi_dot, p, p_dot)");
    row("box on lg quadratic", lg, R"("C": [[0.01]]})",
        R"("C": [[0.01]], "box": {"phi": [-1, 1]}})", "reward",
        "unknown key 'box'");
    row("box lg unknown state", lg, R"("type": "quadratic", "Q")",
        R"("type": "bounded_quadratic", "box": {"phi": [-1, 1]}, "Q")", "reward.box",
        "unknown state 'phi' (states: s1, s2)");
    row("box not a pair", interval, R"("phi": [-0.2, 0.2])", R"("phi": [0.2])", "reward.box.phi",
        "expected [lower, upper], got an array of 1 elements");
    row("box not an object", interval, R"({"phi": [-0.2, 0.2], "p": [-1.5, 1.5]})",
        R"([[-0.2, 0.2]])", "reward.box", "expected an object");
    row("box bound not a number", interval, R"("phi": [-0.2, 0.2])", R"("phi": [-0.2, "x"])",
        "reward.box.phi[1]", "expected a finite number, got the string \"x\"");
    row("box inverted", interval, R"("phi": [-0.2, 0.2])", R"("phi": [0.2, -0.2])",
        "reward.box.phi", "the lower bound 0.2 must be below the upper bound -0.2");
    row("box empty", interval, R"({"phi": [-0.2, 0.2], "p": [-1.5, 1.5]})", "{}", "reward.box",
        "an interval reward needs at least one bound");
    row("lg interval without box", lg, R"("type": "quadratic", "Q": [[1.0, 0], [0, 0.1]], "C": [[0.01]])",
        R"("type": "interval")", "reward.box", "required for a linear_gaussian plant");

    // Linear-Gaussian fields without defaults.
    row("lg missing A", lg, R"("A": [[1.0, 0.05], [0.0, 0.98]], )", "", "plant.A",
        "required for a linear_gaussian plant");
    row("lg missing S0", lg, R"(, "S0": [[0.01, 0], [0, 0.01]])", "", "plant.S0", "required");
    row("lg missing Q", lg, R"("Q": [[1.0, 0], [0, 0.1]], )", "", "reward.Q",
        "required for a linear_gaussian plant (no default)");
    row("lg missing proposal", lg, R"("proposal_cov": [[0.1, 0], [0, 0.1]], )", "",
        "algorithm.proposal_cov", "required for a linear_gaussian plant (no default)");
    row("lg absolute without weights", lg, R"("type": "quadratic", "Q": [[1.0, 0], [0, 0.1]], "C": [[0.01]])",
        R"("type": "absolute", "action_weights": [1])", "reward.state_weights", "required");

    // Absolute-reward weights.
    row("weights length", cart, kReward,
        R"("reward": {"type": "absolute", "state_weights": [3, 0.85, 0]})",
        "reward.state_weights", "expected 4 numbers, got 3");
    row("weight negative", cart, kReward,
        R"("reward": {"type": "absolute", "action_weights": [-0.1]})", "reward.action_weights[0]",
        "must be a finite number >= 0, got -0.1");
    row("failure not a number", cart, R"("failure": -1e8)", R"("failure": "-1e8")",
        "reward.failure", "expected a finite number");

    // Policy-gradient algorithms.
    const QString enac = kEnac;
    const QString fuzzy = kFuzzy;
    row("learning_rate and eps", enac, R"("eps": 0.1)", R"("eps": 0.1, "learning_rate": 0.01)",
        "algorithm", "learning_rate (a fixed step alpha) and eps (the normalised step alpha = "
        "sqrt(eps / g^T g)) are both given; give one of them");
    row("eps negative", enac, R"("eps": 0.1)", R"("eps": -0.1)", "algorithm.eps",
        "must be a finite number > 0, got -0.1");
    row("eps 0", enac, R"("eps": 0.1)", R"("eps": 0)", "algorithm.eps",
        "must be a finite number > 0, got 0");
    row("eps not a number", enac, R"("eps": 0.1)", R"("eps": "big")", "algorithm.eps",
        "expected a finite number, got the string \"big\"");
    row("learning_rate negative", fuzzy, R"("learning_rate": 0.01)", R"("learning_rate": -1)",
        "algorithm.learning_rate", "must be a finite number > 0, got -1");
    row("learning_rate 0", fuzzy, R"("learning_rate": 0.01)", R"("learning_rate": 0)",
        "algorithm.learning_rate", "must be a finite number > 0, got 0");
    row("episodes 0", enac, R"("episodes": 100)", R"("episodes": 0)", "algorithm.episodes",
        "must be an integer >= 1, got 0");
    row("episodes fractional", enac, R"("episodes": 100)", R"("episodes": 10.5)",
        "algorithm.episodes", "must be an integer, got 10.5");
    row("gradient iterations 0", enac, R"("iterations": 500)", R"("iterations": 0)",
        "algorithm.iterations", "must be an integer >= 1, got 0");
    row("unknown baseline", enac, R"("baseline": "optimal")", R"("baseline": "mean")",
        "algorithm.baseline", "unknown baseline 'mean' (known: optimal, none)");
    row("baseline not a string", enac, R"("baseline": "optimal")", R"("baseline": 0)",
        "algorithm.baseline", "expected a string, got 0");
    row("particles on enac", enac, R"("episodes": 100)", R"("episodes": 100, "particles": 1)",
        "algorithm", "unknown key 'particles' for type 'enac' (allowed: type, iterations, "
        "episodes, learning_rate, eps, baseline, initial_theta)");
    row("proposal_cov on gpomdp", fuzzy, R"("episodes": 100)",
        R"("episodes": 100, "proposal_cov": [[1, 0], [0, 1]])", "algorithm",
        "unknown key 'proposal_cov' for type 'gpomdp'");
    row("resampling on reinforce", enac, R"("type": "enac")",
        R"("type": "reinforce", "resampling": "multinomial")", "algorithm",
        "unknown key 'resampling' for type 'reinforce'");
    row("episodes on pmmh", cart, R"("particles": 1)", R"("particles": 1, "episodes": 100)",
        "algorithm", "unknown key 'episodes' for type 'pmmh' (allowed: type, iterations, "
        "particles, resampling, ess_threshold, rho, proposal_cov, adaptive, pre_run, "
        "target_acceptance, step_exponent, initial_scale, jitter, freeze_after, prior_mean, "
        "prior_cov, initial_theta, chains, initial_thetas)");
    row("eps on pmmh", cart, R"("particles": 1)", R"("particles": 1, "eps": 0.1)", "algorithm",
        "unknown key 'eps' for type 'pmmh'");
    row("gradient theta length", enac, R"("initial_theta": [0, 0, 0, 0])",
        R"("initial_theta": [0, 0, 0])", "algorithm.initial_theta", "expected 4 numbers, got 3");
    row("gradient theta not numbers", enac, R"("initial_theta": [0, 0, 0, 0])",
        R"("initial_theta": [0, null, 0, 0])", "algorithm.initial_theta[1]",
        "expected a finite number, got null");

    // The fuzzy controller.
    row("fuzzy theta length", fuzzy, R"("initial_theta": [0, 0])",
        R"("initial_theta": [0, 0, 0, 0])", "algorithm.initial_theta", "expected 2 numbers, got 4");
    row("fuzzy pmmh proposal size", cart, R"("type": "linear_gaussian", "sigma": 2.0)",
        R"("type": "fuzzy_pd", "sigma": 2.0)", "algorithm.proposal_cov",
        "expected a 2x2 matrix, got 4x4");
    row("fuzzy unknown error state", fuzzy, R"("error_state": "phi")", R"("error_state": "theta")",
        "policy.error_state", "unknown state 'theta' (states: phi, phi_dot, p, p_dot)");
    row("fuzzy unknown rate state", fuzzy, R"("rate_state": "phi_dot")",
        R"("rate_state": "phidot")", "policy.rate_state", "unknown state 'phidot' (states: phi, phi_dot, p, p_dot)");
    row("fuzzy state not a string", fuzzy, R"("error_state": "phi")", R"("error_state": 0)",
        "policy.error_state", "expected a string, got 0");
    row("fuzzy error universe 0", fuzzy, R"("error_universe": 1.5708)", R"("error_universe": 0)",
        "policy.error_universe", "must be a finite number > 0, got 0");
    row("fuzzy rate universe negative", fuzzy, R"("rate_universe": 0.7854)",
        R"("rate_universe": -0.7854)", "policy.rate_universe",
        "must be a finite number > 0, got -0.7854");
    row("fuzzy consequent negative", fuzzy, R"("consequent": 10)", R"("consequent": -10)",
        "policy.consequent", "must be a finite number > 0, got -10");
    row("fuzzy sigma 0", fuzzy, R"("sigma": 2.0, "error_state")", R"("sigma": 0, "error_state")",
        "policy.sigma", "must be a finite number > 0, got 0");
    row("fuzzy key on linear policy", cart, R"("sigma": 2.0)",
        R"("sigma": 2.0, "error_state": "phi")", "policy",
        "unknown key 'error_state' for type 'linear_gaussian' (allowed: type, sigma)");
    row("unknown fuzzy key", fuzzy, R"("consequent": 10)", R"("consequent": 10, "gain": 1)",
        "policy", "unknown key 'gain' for type 'fuzzy_pd' (allowed: type, sigma, error_state, "
        "rate_state, error_universe, rate_universe, consequent)");
    row("fuzzy two actions", QString(kFuzzyTwoActions), R"("rate_state": "s2")",
        R"("rate_state": "s2")", "policy.type",
        "a fuzzy_pd policy drives one action, but the plant has 2 actions");
    row("fuzzy default states on lg", lg, R"("type": "linear_gaussian", "sigma": 0.5)",
        R"("type": "fuzzy_pd", "sigma": 0.5)", "policy.error_state",
        "unknown state 'phi' (states: s1, s2)");

    // Groups.
    row("group not a string", enac, R"(["g1", "g2"])", R"(["g1", 3])", "groups[1]",
        "expected a string, got 3");
    row("groups not an array", enac, R"(["g1", "g2"])", R"("g1")", "groups",
        "expected an array of group names (strings), got the string \"g1\"");
    row("group empty", enac, R"(["g1", "g2"])", R"(["g1", ""])", "groups[1]",
        "a group name must not be empty");
    row("group twice", enac, R"(["g1", "g2"])", R"(["g1", "g1"])", "groups[1]",
        "group 'g1' is listed twice");
    row("group with a space", enac, R"(["g1", "g2"])", R"(["my group"])", "groups[0]",
        "group name 'my group' may hold only letters, digits, '-', '_' and '.'");
    row("group with a slash", enac, R"(["g1", "g2"])", R"(["a/b"])", "groups[0]",
        "may hold only letters");
  }

  void BadDocument() {
    QFETCH(QString, base);
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QString, field);
    QFETCH(QString, fragment);
    QVERIFY2(base.contains(from), qPrintable("the base lacks: " + from));
    const QString text = QString(base).replace(from, to);
    CheckError(ParseError(text.toStdString()), field, fragment);
  }

  void EmptyText() { CheckError(ParseError(""), "", "malformed JSON at line 1, column 1"); }

  void InvalidUtf8Bytes() {
    // Raw bytes, not through QString (which would replace the invalid byte).
    const std::string text = "{\"name\": \"a \xff b\", \"plant\": {\"type\": \"cart_pole\"}}";
    CheckError(ParseError(text), "", "malformed JSON");
  }

  void MissingFile() {
    const std::string path = "/nonexistent/directory/experiment.json";
    CheckError(LoadError(path), "",
               "cannot read experiment file '/nonexistent/directory/experiment.json': No such "
               "file or directory");
  }

  void DirectoryInsteadOfFile() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    CheckError(LoadError(dir.path().toStdString()), "", "it is a directory");
  }

  void MalformedFile() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath("bad.json");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("{\"plant\": {\"type\": \"cart_pole\"},\n\n   oops}");
    file.close();
    CheckError(LoadError(path.toStdString()), "", "malformed JSON at line 3, column");
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::ExperimentErrorsTest)
#include "experiment_errors_test.moc"
