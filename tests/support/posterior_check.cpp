#include "support/posterior_check.h"

#include <stdexcept>

#include "experiment/run/experiment_runner.h"
#include "support/moment_check.h"

namespace bps::testing {

std::unique_ptr<PmmhRunner> RunPmmhToEnd(const ExperimentModel& model) {
  std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model);
  auto* pmmh = dynamic_cast<PmmhRunner*>(runner.get());
  if (pmmh == nullptr) throw std::logic_error("not a PMMH runner");
  runner.release();
  std::unique_ptr<PmmhRunner> owned(pmmh);
  owned->Initialize();
  while (!owned->done()) owned->Step();
  return owned;
}

std::vector<double> Coordinate(const std::vector<IterationRecord>& records, int k, int burn_in) {
  std::vector<double> values;
  for (std::size_t i = burn_in; i < records.size(); ++i) values.push_back(records[i].theta[k]);
  return values;
}

QStringList ProblemsAgainstGrid(const std::vector<IterationRecord>& records,
                                const GridPosterior& exact, int burn_in, const QString& label) {
  const std::vector<double> x1 = Coordinate(records, 0, burn_in);
  const std::vector<double> x2 = Coordinate(records, 1, burn_in);
  std::vector<double> v1(x1.size()), v2(x1.size()), c12(x1.size());
  for (std::size_t i = 0; i < x1.size(); ++i) {
    const double d1 = x1[i] - exact.mean[0], d2 = x2[i] - exact.mean[1];
    v1[i] = d1 * d1;
    v2[i] = d2 * d2;
    c12[i] = d1 * d2;
  }
  QStringList problems = {MomentProblem(x1, exact.mean[0], label + ", mean k_1"),
                          MomentProblem(x2, exact.mean[1], label + ", mean k_2"),
                          MomentProblem(v1, exact.cov(0, 0), label + ", var k_1"),
                          MomentProblem(v2, exact.cov(1, 1), label + ", var k_2"),
                          MomentProblem(c12, exact.cov(0, 1), label + ", cov k_1 k_2")};
  problems.removeAll(QString());
  return problems;
}

}  // namespace bps::testing
