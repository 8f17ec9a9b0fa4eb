#pragma once
/// A tempered SMC sampler over theta (issue 13): a population of M theta-particles carried
/// through the targets
///
///   pi_beta(theta) ~ mu(theta) J(theta)^beta,   0 = beta_0 < beta_1 < ... < beta_S = final_beta,
///
/// from the Gaussian prior mu = N(m_mu, Sigma_mu) (as MetropolisHastingsOptions gives it) to the
/// posterior (final_beta = 1 keeps kappa's meaning), with the marginal likelihood estimated on
/// the way. Stage 0 (Initialize) draws the particles from the prior and estimates each one's
/// log J_hat once. Stage s >= 1 (Step):
///   1. beta_s: adaptively, the beta whose conditional ESS of the incremental weights
///      w_i = J_hat_i^(beta_s - beta_{s-1}) is target_ess_fraction * M (bisection,
///      samplers/tempering_schedule.h; capped at final_beta, so the last beta is exactly
///      final_beta), or the next entry of a fixed schedule;
///   2. log Z += log sum_i W_i w_i (W the normalised weights before the stage; log-sum-exp);
///      the weights become W_i w_i, normalised;
///   3. systematic resampling at EVERY stage (chosen over an ESS trigger: the adaptive step
///      already fixes the ESS at the target, so a trigger would fire at every stage anyway for
///      targets below it; always resampling keeps W = 1/M before every stage, so the
///      conditional ESS is the plain ESS of w and the record's ESS is both);
///   4. K moves per particle: the random walk theta' = theta + L z, L L' = c^2 Sigma_hat +
///      jitter I, Sigma_hat the weighted population covariance after step 2, c = 2.38 / sqrt(d)
///      by default; accepted when
///        log u < log mu(theta') + beta_s log J_hat' - log mu(theta) - beta_s log J_hat.
///
/// Pseudo-marginal: every particle carries its own log J_hat, estimated once when the particle
/// is drawn or a move to it is accepted, and never recomputed: the reweighting uses the stored
/// value. With an unbiased J_hat(theta, u) the moves are MH moves on the extended space (theta,
/// u) with the target mu(theta) p(u) J_hat(theta, u)^beta, whose theta-marginal at beta = 1 is
/// the posterior mu J / Z (the density-tempered SMC of Duan and Fulop 2015, "Density-tempered
/// marginalized sequential Monte Carlo samplers", J. Bus. Econ. Stat. 33(2), and the SMC^2
/// moves of Chopin, Jacob and Papaspiliopoulos 2013, JRSS B 75(3)). For beta < 1 the
/// theta-marginal is mu E_u[J_hat^beta], which is NOT mu J^beta: with an estimated J only the
/// final target at final_beta = 1 (and its Z = E_mu[J]) is the exact one; with an exact log J
/// every stage is.
///
/// Bad estimates: NaN is taken as -inf (counted). -inf (a failing policy) gives weight 0 and a
/// move to it is rejected; a particle at -inf accepts any finite proposal. If every weight is
/// zero at a stage the sampler throws std::runtime_error naming the stage and beta. An aborted
/// estimate (samplers/log_target.h) in a move skips that move (the particle keeps its state and
/// estimate; counted, no u drawn); an aborted initial estimate leaves the particle at -inf
/// (weight 0 from stage 1 on, which biases Z down by the aborted share; counted).
///
/// Randomness (for a later MPI version that spreads particles over ranks): nothing is drawn
/// from a shared generator. Particle i's draws at stage s (its prior draw and initial estimate
/// at s = 0, its K moves and their estimates at s >= 1) come from its own std::mt19937_64
/// seeded ParticleStreamSeed(seed, s, i); the stage's resampling uniform from
/// ParticleStreamSeed(seed, s, -1). Given the population, a stage's result therefore does not
/// depend on which process moves which particle or in which order, and the reductions (sums of
/// weights, the covariance) are done here in particle order: a distributed version that gathers
/// the particles back in index order and reduces in the same order gives bit-identical output.
/// PlanStage / MoveParticle / FinishStage below are that seam (a test moves the particles in
/// reverse order and gets Step()'s bits).
///
/// Correlated moves (options.rho, issue 13 point 1, "as in the efficiency issue"): with the
/// NoiseLogTarget constructor every particle carries the D standard normals u its estimate was
/// made with (log J_hat(theta, u) is then a fixed function, ParticleFilter::EstimateLogJ(theta,
/// normals)); a move proposes u' = rho u + sqrt(1 - rho^2) eps with eps ~ N(0, I_D) together
/// with theta', and an accepted move takes both (Deligiannidis, Doucet and Pitt 2018). This
/// is an MH move on (theta, u) with the target mu(theta) N(u; 0, I) J_hat(theta, u)^beta, the
/// same extended target as above, so the final stage still targets the posterior; rho = 0
/// draws a fresh u per move (ordinary pseudo-marginal moves, with the normals as the
/// estimator's randomness). u is drawn at stage 0 from the particle's own stream, after its
/// theta (so stage 0's theta is the same as without given normals for the same seed), and
/// copied with its particle by the resampling. Per move the particle's stream gives theta's d
/// normals, then eps's D, then the MH uniform. A NoiseLogTarget never aborts. Memory: M x D
/// doubles for the current population only (earlier stages' populations keep no u).
///
/// Steppable (STYLE.md): Initialize(), then Step() until done(). Same seed, same output.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "samplers/log_target.h"

namespace bps {

struct TemperedSmcOptions {
  int particles = 1000;              ///< M >= 2 theta-particles
  /// Target conditional ESS of a stage's reweighting as a fraction of M, in (0, 1).
  double target_ess_fraction = 0.5;
  /// Absolute tolerance of the bisection on the ESS fraction, in (0, 0.1].
  double ess_tolerance = 1e-4;
  /// Empty: adaptive temperatures. Otherwise the fixed temperatures beta_1 < ... < beta_S,
  /// strictly increasing, beta_1 > 0, beta_S == final_beta exactly.
  std::vector<double> schedule;
  double final_beta = 1.0;           ///< > 0, finite; 1: the posterior mu J
  int moves_per_stage = 5;           ///< K >= 1 MH moves per particle and stage
  /// c of the random walk's covariance c^2 Sigma_hat + jitter I; 0 (default) means
  /// 2.38 / sqrt(d) (Roberts, Gelman and Gilks 1997). >= 0, finite.
  double proposal_scale = 0.0;
  /// Added to the diagonal of the proposal covariance (units of theta^2) so that a collapsed
  /// population still moves; > 0, finite.
  double covariance_jitter = 1e-9;
  /// An adaptive run that has not reached final_beta after this many stages throws
  /// std::runtime_error (a stall, e.g. from an estimator whose noise keeps every step tiny).
  int max_stages = 1000;
  /// Correlation of a move's u' with the particle's u, in [0, 1); > 0 needs the NoiseLogTarget
  /// constructor (see the file comment). 0 with that constructor: a fresh u per move.
  double rho = 0.0;
  Eigen::VectorXd prior_mean;        ///< m_mu, d >= 1
  Eigen::MatrixXd prior_cov;         ///< Sigma_mu, d x d, symmetric positive definite

  int dimension() const { return static_cast<int>(prior_mean.size()); }
  /// The random walk's c: proposal_scale, or 2.38 / sqrt(d) when it is 0.
  double scale() const;
  /// False, with `error` naming the field and the allowed range, when an option is invalid.
  bool IsValid(std::string* error) const;
};

/// The seed of particle `particle`'s generator at stage `stage` (-1: the stage's resampling):
/// SplitMix64(SplitMix64(SplitMix64(seed) ^ stage) ^ (particle + 1)), SplitMix64 the output
/// function of Steele, Lea and Flood 2014 (the same as experiment/run/pmmh_run.h's).
std::uint64_t ParticleStreamSeed(std::uint64_t seed, int stage, int particle);

/// What one stage did.
struct SmcStageRecord {
  int stage = 0;               ///< 0 for the initial population
  double beta = 0.0;           ///< the stage's temperature
  /// ESS of the reweighted population before resampling, / M (the conditional ESS, as W = 1/M
  /// before every stage); 1 at stage 0.
  double ess_fraction = 1.0;
  /// The adaptive step stopped at final_beta with an ESS fraction above the target (always
  /// false for a fixed schedule and at stage 0).
  bool capped = false;
  int moves = 0;               ///< MH moves decided (not aborted) this stage; 0 at stage 0
  int accepted = 0;            ///< of those, accepted
  double acceptance_rate = 0.0;  ///< accepted / moves; 0 when no move was decided
  double log_evidence = 0.0;   ///< log Z_hat up to and including this stage; 0 at stage 0
  std::int64_t estimates = 0;  ///< log-target evaluations (rollouts or filter runs) so far
  int aborted = 0;             ///< aborted estimates so far
  int nan = 0;                 ///< NaN estimates so far (each taken as -inf)

  /// One line, e.g. "stage 3: beta 0.4123, ESS 50.0%, acceptance 31.2%, log Z -3.1801,
  /// 16000 estimates".
  std::string BriefReport() const;
};

/// The population after a stage's moves (after Initialize for stage 0).
struct SmcPopulation {
  Eigen::MatrixXd theta;      ///< M x d, row i particle i
  Eigen::VectorXd weights;    ///< M normalised weights (1/M after resampling)
  Eigen::VectorXd log_j_hat;  ///< M stored estimates (-inf allowed)
  /// M x D, row i particle i's normals u: the current population of a NoiseLogTarget run
  /// only; 0 x 0 otherwise (and in every earlier stage's population, to bound the memory).
  Eigen::MatrixXd noise;

  Eigen::VectorXd WeightedMean() const;
  /// sum_i W_i (theta_i - mean)(theta_i - mean)'.
  Eigen::MatrixXd WeightedCovariance() const;
};

/// Steps 1-3 of a stage, everything but the moves: what a process needs to move any particle
/// (PlanStage), the same on every process.
struct SmcStagePlan {
  SmcStageRecord record;        ///< stage, beta, ESS, capped, log Z; the counts come later
  Eigen::MatrixXd factor;       ///< L of the random walk, d x d lower triangular
  std::vector<int> ancestors;   ///< M ancestors from the systematic resampling, ascending
};

/// Step 4 for one particle: its state after the K moves and what they cost.
struct SmcMovedParticle {
  Eigen::VectorXd theta;
  double log_j_hat = 0.0;
  Eigen::VectorXd noise;  ///< its u after the moves (NoiseLogTarget runs), else empty
  int moves = 0;       ///< decided (not aborted)
  int accepted = 0;
  int estimates = 0;
  int aborted = 0;
  int nan = 0;
};

/// log J_hat(theta, u) for the D standard normals `normals` = u: deterministic given both
/// (NaN taken as -inf, as for the other log-targets). A device cannot take given normals, so
/// correlated moves need a simulated plant.
using NoiseLogTarget = std::function<double(const Eigen::VectorXd& theta, const double* normals)>;

class TemperedSmc {
 public:
  /// Throws std::invalid_argument (the IsValid message) for invalid options or no log-target.
  TemperedSmc(TemperedSmcOptions options, LogTarget log_target, std::uint64_t seed);
  TemperedSmc(TemperedSmcOptions options, AbortableLogTarget log_target, std::uint64_t seed);
  /// Correlated moves over u in R^D (the file comment); rho may be 0. Throws
  /// std::invalid_argument for invalid options, no log-target or noise_dimension < 1. The
  /// other constructors throw std::invalid_argument for rho > 0.
  TemperedSmc(TemperedSmcOptions options, NoiseLogTarget log_target, int noise_dimension,
              std::uint64_t seed);

  /// Stage 0: the prior draw and its estimates. Must be called once before Step().
  void Initialize();
  /// One stage (steps 1-4 above); returns its record. Requires Initialize() and !done().
  /// Throws std::runtime_error when every weight is zero or max_stages is exceeded.
  const SmcStageRecord& Step();
  /// The last stage reached final_beta.
  bool done() const;

  /// Step() in three parts, for a caller that spreads the moves over threads or processes:
  /// PlanStage(), MoveParticle(plan, i) for every i in any order and anywhere (it changes
  /// nothing here; a particle's result depends only on the plan, the population and i), then
  /// FinishStage with the M results in index order. Step() is exactly these three calls.
  /// PlanStage has Step()'s preconditions and errors; MoveParticle calls the log-target, so
  /// concurrent calls need a log-target that allows them (a filter per thread).
  SmcStagePlan PlanStage() const;
  SmcMovedParticle MoveParticle(const SmcStagePlan& plan, int particle) const;
  /// Throws std::invalid_argument, naming the first wrong particle, unless `moved` has M
  /// particles of dimension d, each carrying noise_dimension() normals (none without a
  /// NoiseLogTarget); a refused call changes nothing. The previous population's noise is
  /// released (0 x 0) here.
  const SmcStageRecord& FinishStage(SmcStagePlan plan, std::vector<SmcMovedParticle> moved);

  double beta() const;
  double log_evidence() const;
  /// Stage 0 .. the last stage done.
  const std::vector<SmcStageRecord>& stages() const { return stages_; }
  /// One population per stage, index = stage.
  const std::vector<SmcPopulation>& populations() const { return populations_; }
  const SmcPopulation& population() const;
  const TemperedSmcOptions& options() const { return options_; }
  /// D of a NoiseLogTarget run, 0 otherwise.
  int noise_dimension() const { return noise_dimension_; }

  /// log N(theta; m_mu, Sigma_mu), normalised.
  double LogPrior(const Eigen::VectorXd& theta) const;

 private:
  // The estimate at theta with NaN taken as -inf; counts into `counts`.
  double Evaluate(const Eigen::VectorXd& theta, Rng& rng, SmcMovedParticle* counts,
                  bool* aborted) const;
  // The same for a NoiseLogTarget run at the given normals u (never aborted).
  double Evaluate(const Eigen::VectorXd& theta, const Eigen::VectorXd& normals,
                  SmcMovedParticle* counts) const;
  double NextBeta(const std::vector<double>& log_j_hat, int stage, SmcStageRecord* record) const;

  TemperedSmcOptions options_;
  AbortableLogTarget log_target_;
  NoiseLogTarget noise_log_target_;  // set for a correlated run (then log_target_ is empty)
  int noise_dimension_ = 0;
  std::uint64_t seed_;
  Eigen::MatrixXd prior_factor_;     // lower Cholesky factor of Sigma_mu
  Eigen::MatrixXd prior_precision_;
  double prior_log_normaliser_ = 0.0;
  std::vector<SmcStageRecord> stages_;
  std::vector<SmcPopulation> populations_;
  std::int64_t estimates_ = 0;
  int aborted_ = 0;
  int nan_ = 0;
};

}  // namespace bps
