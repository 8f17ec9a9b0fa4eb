#pragma once
// Checks shared by the tests of the tempered SMC sampler (samplers/tempered_smc.h).

#include <vector>

#include <QString>
#include <QStringList>

#include "samplers/tempered_smc.h"

namespace bps::testing {

/// Every stage's record (beta, ESS, moves, acceptance, log Z, estimates) and population
/// (theta, weights, log J_hat, the normals of a correlated run) the same, bit for bit.
bool SameSmcRun(const TemperedSmc& a, const TemperedSmc& b);

/// The marginal likelihood of independent runs against the exact one: the mean of
/// Z_r / Z_exact (Z_r is unbiased, log Z_r is not) must be within 4 of its standard errors of
/// 1. `ratios` are the runs' Z_r / Z_exact; `log_zs` their log Z_r, for the message. Empty
/// when it is; else one line naming `label`.
QStringList EvidenceProblems(const QString& label, const std::vector<double>& ratios,
                             const std::vector<double>& log_zs, double exact_log_evidence);

}  // namespace bps::testing
