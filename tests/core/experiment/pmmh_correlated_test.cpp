// Correlated pseudo-marginal MH through the experiment file ("rho", issue 12): with any rho the
// chain targets the exact posterior of the linear-Gaussian plant (SPEC.md 3.4; a grid over the
// closed-form J), with one particle and with ten, plain and adaptive, within Monte Carlo error;
// "rho": 0 is ordinary PMMH number for number; a correlated chain accepts more than an
// ordinary one with the same proposal; two correlated chains give the same bits on one thread
// and on two; the key is range-checked, written and read back; a device's estimates cannot be
// correlated and the run says so.

#include <QStringList>
#include <QTest>

#include <cmath>
#include <memory>
#include <string>

#include "experiment/experiment.h"
#include "experiment/run/pmmh_runner.h"
#include "support/experiment_access.h"
#include "support/grid_posterior.h"
#include "support/linear_gaussian_experiment.h"
#include "support/posterior_check.h"

namespace bps {
namespace {

// The samplers' two-gain problem (TwoGainExperiment: exact posterior sd about 0.7, so Sigma_q
// = 0.5 I is a sensible random-walk step; Var(log J_hat) about 4 for N = 1 at the posterior
// mean, closed form 4.05: noisy enough that the correlation shows) with one chain.
constexpr char kAlgorithm[] = R"({"chains": 1, "iterations": 40000, "particles": 1,
                                  "proposal_cov": [[0.5, 0.0], [0.0, 0.5]]})";

Experiment Base() {
  return testing::TwoGainExperiment("correlated-posterior-check", 11, kAlgorithm);
}

Experiment WithAlgorithm(double rho, int particles, int iterations, bool adaptive = false) {
  Experiment experiment = Base();
  testing::PmmhOf(experiment).rho = rho;
  testing::PmmhOf(experiment).filter.particles = particles;
  testing::PmmhOf(experiment).mh.iterations = iterations;
  if (adaptive) testing::PmmhOf(experiment).adaptive = DefaultAdaptiveOptions(2);
  ValidateExperiment(experiment);
  return experiment;
}

bool SameRecords(const std::vector<IterationRecord>& a, const std::vector<IterationRecord>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].chain != b[i].chain || a[i].iteration != b[i].iteration ||
        a[i].accepted != b[i].accepted || a[i].theta != b[i].theta ||
        !(a[i].objective == b[i].objective ||
          (std::isnan(a[i].objective) && std::isnan(b[i].objective)))) {
      return false;
    }
  }
  return true;
}

double Acceptance(const PmmhRunner& runner) {
  int accepted = 0;
  for (const IterationRecord& record : runner.records()) accepted += record.accepted;
  return static_cast<double>(accepted) / (runner.records().size() - 1);
}

}  // namespace

class PmmhCorrelatedTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    const Experiment experiment = Base();
    const testing::LinearGaussianProblem problem = testing::ProblemOf(experiment);
    const testing::GridBox box =
        testing::PriorBox(Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity(), 8.0);
    grid_ = testing::ExactGridPosterior(problem, Eigen::Vector2d::Zero(),
                                        Eigen::Matrix2d::Identity(), box, 0.05);
    qInfo("exact posterior: mean (%.5f, %.5f), sd (%.5f, %.5f)", grid_.mean[0], grid_.mean[1],
          std::sqrt(grid_.cov(0, 0)), std::sqrt(grid_.cov(1, 1)));
  }

  void correlatedChainTargetsThePosterior_data() {
    QTest::addColumn<double>("rho");
    QTest::addColumn<int>("particles");
    QTest::addColumn<int>("iterations");
    QTest::addColumn<bool>("adaptive");
    // rho = 0.99 moves u slowly, so the chain on (theta, u) mixes more slowly than theta's
    // random walk alone: more iterations keep the batch means' batches longer than its
    // autocorrelation time.
    QTest::newRow("rho 0.5, N 1") << 0.5 << 1 << 40000 << false;
    QTest::newRow("rho 0.9, N 1") << 0.9 << 1 << 40000 << false;
    QTest::newRow("rho 0.99, N 1") << 0.99 << 1 << 80000 << false;
    QTest::newRow("rho 0.9, N 10") << 0.9 << 10 << 30000 << false;
    QTest::newRow("rho 0.99, N 1, adaptive") << 0.99 << 1 << 80000 << true;
  }

  void correlatedChainTargetsThePosterior() {
    QFETCH(double, rho);
    QFETCH(int, particles);
    QFETCH(int, iterations);
    QFETCH(bool, adaptive);
    const Experiment experiment = WithAlgorithm(rho, particles, iterations, adaptive);
    const ExperimentModel model(experiment);
    const std::unique_ptr<PmmhRunner> runner = testing::RunPmmhToEnd(model);
    qInfo("acceptance %.3f", Acceptance(*runner));
    // 2000 iterations dropped: the walk from 0 reaches the posterior (sd 0.7) within a few
    // hundred. An adaptive chain also drops its 5000-iteration pre-run and as many again for
    // the adaptation to settle.
    const int burn_in = adaptive ? 10000 : 2000;
    const QString label = QString::asprintf("rho %.2f, N = %d%s", rho, particles,
                                            adaptive ? ", adaptive" : "");
    const QStringList problems =
        testing::ProblemsAgainstGrid(runner->records(), grid_, burn_in, label);
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join("; ")));
  }

  void rhoZeroIsOrdinaryPmmh() {
    // The file without "rho" and with "rho": 0 give the same chain, number for number.
    const Experiment without = Base();
    const Experiment with_zero = WithAlgorithm(0.0, 1, 40000);
    const ExperimentModel model_a(without), model_b(with_zero);
    const std::unique_ptr<PmmhRunner> a = testing::RunPmmhToEnd(model_a);
    const std::unique_ptr<PmmhRunner> b = testing::RunPmmhToEnd(model_b);
    QVERIFY(SameRecords(a->records(), b->records()));
  }

  void correlationRaisesTheAcceptance() {
    // The same proposal, the same seed: at rho = 0.99 the estimates at theta and theta' share
    // their noise, so fewer proposals are rejected for noise alone. The ordinary chain accepts
    // about 0.31 and the correlated one 0.40 or more; each figure has an SE near 0.005 over
    // 20,000 iterations (binomial with autocorrelation), so the ordering is far beyond chance.
    const ExperimentModel ordinary_model(WithAlgorithm(0.0, 1, 20000));
    const ExperimentModel correlated_model(WithAlgorithm(0.99, 1, 20000));
    const double ordinary = Acceptance(*testing::RunPmmhToEnd(ordinary_model));
    const double correlated = Acceptance(*testing::RunPmmhToEnd(correlated_model));
    qInfo("acceptance: ordinary %.3f, rho 0.99 %.3f", ordinary, correlated);
    QVERIFY(correlated > ordinary + 0.05);
  }

  void threadsChangeNothing() {
    Experiment experiment = WithAlgorithm(0.9, 3, 500);
    testing::PmmhOf(experiment).chains = 2;
    ValidateExperiment(experiment);
    const ExperimentModel model(experiment);
    PmmhRunner one(model, std::nullopt), two(model, std::nullopt);
    one.set_threads(1);
    two.set_threads(2);
    for (PmmhRunner* runner : {&one, &two}) {
      runner->Initialize();
      while (!runner->done()) runner->Step();
    }
    QVERIFY(SameRecords(one.records(), two.records()));
  }

  void rhoIsCheckedWrittenAndRead() {
    // (null is no test here: in a merge patch it removes the key.)
    const char* bad[] = {"1.0", "-0.1", "\"high\"", "[0.5]"};
    for (const char* value : bad) {
      try {
        testing::TwoGainExperiment("bad-rho", 1, std::string(R"({"proposal_cov": [[0.5, 0.0], [0.0, 0.5]], "rho": )") + value + "}");
        QFAIL(qPrintable(QString("rho = %1 was accepted").arg(value)));
      } catch (const ExperimentError& error) {
        QCOMPARE(QString::fromStdString(error.field()), QString("algorithm.rho"));
      }
    }
    const Experiment experiment = WithAlgorithm(0.95, 1, 100);
    const Experiment again = ParseExperiment(ExperimentToJson(experiment));
    QCOMPARE(testing::PmmhOf(again).rho, 0.95);
    Experiment set = Base();
    QVERIFY(SetAlgorithmNumber(set, "rho", 0.9));
    QCOMPARE(testing::PmmhOf(set).rho, 0.9);
    QVERIFY_THROWS_EXCEPTION(ExperimentError, SetAlgorithmNumber(set, "rho", 2.0));
    QCOMPARE(testing::PmmhOf(set).rho, 0.9);  // a refused value changes nothing
  }

  void deviceEstimatesCannotBeCorrelated() {
    // An episode source that is not a simulated model (here the exact-log-J source, standing in
    // for the robot) has no random numbers to give: the run refuses, naming the key.
    const Experiment experiment = WithAlgorithm(0.9, 1, 100);
    const ExperimentModel model(experiment, testing::MakeExactLogJSource);
    try {
      testing::RunPmmhToEnd(model);
      QFAIL("a correlated run on a non-simulated source was accepted");
    } catch (const ExperimentError& error) {
      QCOMPARE(QString::fromStdString(error.field()), QString("algorithm.rho"));
      QVERIFY(QString(error.what()).contains("device"));
    }
  }

 private:
  testing::GridPosterior grid_;
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::PmmhCorrelatedTest)
#include "pmmh_correlated_test.moc"
