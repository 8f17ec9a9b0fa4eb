#pragma once
/// A PMMH run of an experiment file against the exact grid posterior (grid_posterior.h): run
/// the experiment's own runner to the end, then check the chain's moments within Monte Carlo
/// error (moment_check.h). Shared by the tests that prove a sampler variant targets the right
/// posterior (adaptive, correlated).

#include <memory>
#include <vector>

#include <QString>
#include <QStringList>

#include "experiment/experiment.h"
#include "experiment/run/pmmh_runner.h"
#include "support/grid_posterior.h"

namespace bps::testing {

/// The experiment's PMMH runner (ExperimentRunner::Make), initialised and stepped to the end.
/// Throws std::logic_error when the experiment is not PMMH.
std::unique_ptr<PmmhRunner> RunPmmhToEnd(const ExperimentModel& model);

/// Chain draws [burn_in, end) of coordinate k of one chain's records.
std::vector<double> Coordinate(const std::vector<IterationRecord>& records, int k, int burn_in);

/// Means, variances and the covariance of the two gains' draws after the burn-in, each within
/// 4 batch-means SE of the grid's (moment_check.h): the problems, none when all hold. Centred
/// at the exact mean, the variance and covariance are plain means of (x - m)^2 and
/// (x1 - m1)(x2 - m2), so their Monte Carlo error is the batch-means SE of those series.
/// `records` must be one chain's.
QStringList ProblemsAgainstGrid(const std::vector<IterationRecord>& records,
                                const GridPosterior& exact, int burn_in, const QString& label);

}  // namespace bps::testing
