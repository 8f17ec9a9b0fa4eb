#pragma once
/// Convergence diagnostics of MCMC chains as Stan and ArviZ compute them (Vehtari, Gelman,
/// Simpson, Carpenter and Buerkner 2021, "Rank-normalization, folding, and localization: an
/// improved R-hat for assessing convergence of MCMC"): rank-normalised split R-hat, bulk and
/// tail ESS, the Monte Carlo standard error of the mean, and autocorrelations by FFT
/// (O(n log n)). Issue 12, point 3 and 7.
///
/// Draws come as one vector per chain, all of the same length n (a caller with chains of
/// unequal lengths truncates them to the shortest). "Split" halves each chain, so 2 m
/// half-chains of n / 2 draws enter R-hat and the ESS (an odd n drops the middle draw).
/// Bad input never throws: no chain, chains of unequal lengths, too few draws or a non-finite
/// draw give NaN figures.
///
/// The figures follow posterior's R code (convergence.R: .ess, .rhat, z_scale, ess_tail; Stan's
/// src/stan/analyze/mcmc agrees): the ESS needs at least 3 draws per half-chain (chains of 6
/// draws), and with at most 5 per half it is (draws) / 2, as both give. Where the two differ we
/// take posterior's choice: Stan's C++ counts the last even lag three times when Geyer's
/// sequence runs into the end of the chain, folds the tail R-hat about the median of the split
/// (not all) draws, and takes the 95% tail indicator as x >= q (posterior: x <= q; the ESS of an
/// indicator and of its complement differ only through ties at q). Unlike both (they return
/// NaN), draws that are all equal have ESS 1 (the information of one draw, as the single-chain
/// EffectiveSampleSize in chain_summary.h) and R-hat NaN (0/0).

#include <vector>

namespace bps {

/// Draws of one scalar quantity, draws[c][i] the i-th draw of chain c.
using ChainDraws = std::vector<std::vector<double>>;

/// Normalised autocorrelation rho_0 = 1, rho_1, ..., rho_max_lag of one chain (biased
/// estimator, divided by n, as Stan's autocovariance), by zero-padded FFT. A constant chain
/// gives rho_0 = 1 and 0 elsewhere. max_lag is clamped to n - 1; an empty chain or a negative
/// max_lag gives an empty vector, a non-finite draw NaN at every lag.
std::vector<double> Autocorrelation(const std::vector<double>& x, int max_lag);

/// ESS of the draws as Stan's ess_basic/ess_mean without rank normalisation: the multi-chain
/// autocorrelation (1 - (W - mean autocovariance) / var+) summed by Geyer's initial monotone
/// sequence, on the split chains. A constant set of draws (all chains equal and constant) has
/// ESS 1; non-finite draws give NaN.
double EffectiveSampleSize(const ChainDraws& draws);

struct ParameterDiagnostics {
  /// Rank-normalised split R-hat: the larger of the bulk R-hat (of the normal scores of the
  /// pooled ranks) and the tail R-hat (of the folded draws |x - median|'s normal scores).
  /// Above 1.01 the chains have not mixed (Vehtari et al. 2021).
  double rhat = 0.0;
  double ess_bulk = 0.0;  ///< ESS of the rank-normalised split chains
  double ess_tail = 0.0;  ///< min of the ESS of the 5% and 95% quantile indicators
  double mean = 0.0;      ///< over all draws
  double sd = 0.0;        ///< over all draws
  double mcse_mean = 0.0; ///< sd / sqrt(ESS of the plain draws)
};

/// Diagnostics of one parameter; needs at least one chain of at least 4 draws, all chains of
/// the same length and all draws finite (else every figure is NaN). With 4 or 5 draws per
/// chain the R-hat, mean and sd are figures and the ESS (hence mcse_mean) are NaN.
ParameterDiagnostics DiagnoseParameter(const ChainDraws& draws);

}  // namespace bps
