// The option schema's table (option_schema_table.h). Labels, units and tooltips are marked for
// lupdate; the Qt side translates them with kOptionSchemaContext.
#include "experiment/option_schema_table.h"

#include <algorithm>
#include <string>

// lupdate extracts QT_TRANSLATE_NOOP(context, text) by name; the core has no Qt, so here the
// macro is the identity.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps::internal {

using Kind = OptionEditorKind;

namespace {

const std::vector<OptionEntry>& GeneralEntries() {
  static const std::vector<OptionEntry> entries = {
      {"name", QT_TRANSLATE_NOOP("OptionSchema", "Name"), "",
       QT_TRANSLATE_NOOP("OptionSchema", "The experiment's name (a preset's file stem)."),
       Kind::kText},
      {"description", QT_TRANSLATE_NOOP("OptionSchema", "Description"), "",
       QT_TRANSLATE_NOOP("OptionSchema", "One line saying what the experiment shows."),
       Kind::kText},
      {"groups", QT_TRANSLATE_NOOP("OptionSchema", "Comparison groups"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Comma-separated groups this experiment belongs to; the comparison "
                         "view runs every member of a group side by side."),
       Kind::kTextList},
      {"reference", QT_TRANSLATE_NOOP("OptionSchema", "Reference"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "The published figure the comparison shows beside the measured one: "
                         "figure (what it measures), value (or note, e.g. \"did not "
                         "converge\"), unit and source (e.g. thesis table 5.3)."),
       Kind::kAuto},
      {"horizon", QT_TRANSLATE_NOOP("OptionSchema", "Horizon"),
       QT_TRANSLATE_NOOP("OptionSchema", "steps"),
       QT_TRANSLATE_NOOP("OptionSchema",
                         "n, time steps per episode (thesis 5.2: n = 1000 at dt = 0.01 s)."),
       Kind::kInteger, 1},
      {"gamma", QT_TRANSLATE_NOOP("OptionSchema", "Discount"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "gamma in the return R = sum_t gamma^(t-1) r_t, in (0, 1] "
                         "(thesis 5.2: 0.99; 5.1: 0.9)."),
       Kind::kNumber, 0, 1},
      {"kappa", QT_TRANSLATE_NOOP("OptionSchema", "Inverse temperature"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "kappa > 0 of the pseudo-posterior pi(theta) ~ mu(theta) "
                         "E[exp(kappa R)] (SPEC.md 2; the thesis fixes 1). A smaller kappa "
                         "flattens the target so that the chain moves."),
       Kind::kNumber, 0},
      {"seed", QT_TRANSLATE_NOOP("OptionSchema", "Seed"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Seeds the run's random generator: same seed, same chain."),
       Kind::kUnsigned, 0},

      {"plant.type", QT_TRANSLATE_NOOP("OptionSchema", "Plant"), "",
       QT_TRANSLATE_NOOP("OptionSchema", "The system to control."), Kind::kChoice},
      {"plant.pole_mass", QT_TRANSLATE_NOOP("OptionSchema", "Pole mass"), "kg",
       QT_TRANSLATE_NOOP("OptionSchema", "m in table 5.2 (0.5 kg)."), Kind::kNumber, 0},
      {"plant.cart_mass", QT_TRANSLATE_NOOP("OptionSchema", "Cart mass"), "kg",
       QT_TRANSLATE_NOOP("OptionSchema", "M in table 5.2 (0.5 kg)."), Kind::kNumber, 0},
      {"plant.pole_length", QT_TRANSLATE_NOOP("OptionSchema", "Pole length"), "m",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "l in table 5.2: the full length of a uniform rod (0.6 m)."),
       Kind::kNumber, 0},
      {"plant.cart_friction", QT_TRANSLATE_NOOP("OptionSchema", "Cart friction"), "N s/m",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "b in table 5.2: viscous friction on the cart velocity (0.1 N s/m; "
                         "SPEC.md 3.1 puts it on p_dot, where its unit belongs)."),
       Kind::kNumber, 0},
      {"plant.gravity", QT_TRANSLATE_NOOP("OptionSchema", "Gravity"), "m/s²",
       QT_TRANSLATE_NOOP("OptionSchema", "g in table 5.2 (9.81 m/s²)."), Kind::kNumber, 0},
      {"plant.dt", QT_TRANSLATE_NOOP("OptionSchema", "Time step"), "s",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Sampling time of the RK4 integration, the action held over a step "
                         "(thesis 5.2: 0.01 s)."),
       Kind::kNumber, 0},
      {"plant.initial_phi_half_width", QT_TRANSLATE_NOOP("OptionSchema", "Initial angle spread"),
       "rad",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "phi_1 ~ U(-w, w) (SPEC.md 3.1: 10 deg = 0.1745 rad; the thesis says "
                         "only \"a given random state\")."),
       Kind::kNumber, 0},
      {"plant.initial_p_half_width", QT_TRANSLATE_NOOP("OptionSchema", "Initial position spread"),
       "m", QT_TRANSLATE_NOOP("OptionSchema", "p_1 ~ U(-w, w) (SPEC.md 3.1: 0.5 m)."),
       Kind::kNumber, 0},
      {"plant.initial_phi_dot_half_width",
       QT_TRANSLATE_NOOP("OptionSchema", "Initial angular-rate spread"), "rad/s",
       QT_TRANSLATE_NOOP("OptionSchema", "phi_dot_1 ~ U(-w, w) (0: the pole starts at rest)."),
       Kind::kNumber, 0},
      {"plant.initial_p_dot_half_width",
       QT_TRANSLATE_NOOP("OptionSchema", "Initial velocity spread"), "m/s",
       QT_TRANSLATE_NOOP("OptionSchema", "p_dot_1 ~ U(-w, w) (0: the cart starts at rest)."),
       Kind::kNumber, 0},
      {"plant[linear_gaussian].A", "A", "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "State matrix of s_{t+1} = A s_t + B a_t + w_t (SPEC.md 3.4), ds x ds."),
       Kind::kMatrix},
      {"plant[linear_gaussian].B", "B", "",
       QT_TRANSLATE_NOOP("OptionSchema", "Input matrix, ds x da."), Kind::kMatrix},
      {"plant[linear_gaussian].W", "W", "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Process-noise covariance, w_t ~ N(0, W), positive semi-definite."),
       Kind::kMatrix, kNoLimit, kNoLimit, true},
      {"plant[linear_gaussian].m0", "m0", "",
       QT_TRANSLATE_NOOP("OptionSchema", "Initial mean, s_1 ~ N(m0, S0)."), Kind::kVector},
      {"plant[linear_gaussian].S0", "S0", "",
       QT_TRANSLATE_NOOP("OptionSchema", "Initial covariance, positive semi-definite."),
       Kind::kMatrix, kNoLimit, kNoLimit, true},
      {"plant[linear_gaussian].dt", QT_TRANSLATE_NOOP("OptionSchema", "Time step"), "s",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Seconds per step, for time axes only (the model is discrete)."),
       Kind::kNumber, 0},

      {"policy.type", QT_TRANSLATE_NOOP("OptionSchema", "Policy"), "",
       QT_TRANSLATE_NOOP("OptionSchema", "How theta maps a state to an action."), Kind::kChoice},
      {"policy.sigma", QT_TRANSLATE_NOOP("OptionSchema", "Exploration noise"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "sigma, standard deviation of the Gaussian action noise, in the "
                         "action's unit (N for the cart-pole; thesis 5.2: variance 4, sigma 2; "
                         "test runs are noise-free)."),
       Kind::kNumber, 0},
      {"policy.error_state", QT_TRANSLATE_NOOP("OptionSchema", "Error state"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "The state whose negative is the error e (thesis 5.1: the pole angle)."),
       Kind::kStateChoice},
      {"policy.rate_state", QT_TRANSLATE_NOOP("OptionSchema", "Error-rate state"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "The state whose negative is the error rate e_dot (thesis 5.1: phi_dot)."),
       Kind::kStateChoice},
      {"policy.error_universe", QT_TRANSLATE_NOOP("OptionSchema", "Error universe"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "E: the error's membership functions span [-E, E], in the error "
                         "state's unit (thesis 5.1: pi/2 rad)."),
       Kind::kNumber, 0},
      {"policy.rate_universe", QT_TRANSLATE_NOOP("OptionSchema", "Error-rate universe"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "D: the error rate's membership functions span [-D, D] "
                         "(thesis 5.1: pi/4 rad/s)."),
       Kind::kNumber, 0},
      {"policy.consequent", QT_TRANSLATE_NOOP("OptionSchema", "Output singleton"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "C: the rules' output singletons are -2C, -C, 0, C, 2C in the "
                         "action's unit (thesis 5.1: 10, i.e. -20 ... 20 N)."),
       Kind::kNumber, 0},

      {"reward.type", QT_TRANSLATE_NOOP("OptionSchema", "Reward"), "",
       QT_TRANSLATE_NOOP("OptionSchema", "The per-step reward r(s, a)."), Kind::kChoice},
      {"reward.Q", "Q", "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "State weight of r = -(s^T Q s + a^T C a), eq. (5.13); ds x ds, "
                         "positive semi-definite (thesis 5.2: diag(12, 1.25, 2, 0.25))."),
       Kind::kMatrix, kNoLimit, kNoLimit, true},
      {"reward.C", "C", "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Action weight of eq. (5.13); da x da (thesis 5.2: c = 0.01)."),
       Kind::kMatrix, kNoLimit, kNoLimit, true},
      {"reward.state_weights", QT_TRANSLATE_NOOP("OptionSchema", "State weights"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "w of r = -(sum_i w_i |s_i| + sum_j v_j |a_j|), eq. (5.9), one per "
                         "state (thesis 5.1: 3, 0.85 on phi, phi_dot)."),
       Kind::kVector},
      {"reward.action_weights", QT_TRANSLATE_NOOP("OptionSchema", "Action weights"), "",
       QT_TRANSLATE_NOOP("OptionSchema", "v of eq. (5.9), one per action (thesis 5.1: 0.1)."),
       Kind::kVector},
      {"reward.box", QT_TRANSLATE_NOOP("OptionSchema", "Allowed region"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "[lower, upper] per state; leave a row empty for no bound. Interval "
                         "reward: 0 inside, the outside reward elsewhere (eq. 5.12: |phi| <= "
                         "12 deg, |p| <= 1.5 m); absolute and bounded quadratic: leaving it "
                         "ends the episode with the failure reward."),
       Kind::kBox},
      {"reward.outside", QT_TRANSLATE_NOOP("OptionSchema", "Reward outside"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "The interval reward outside the region, eq. (5.12): -10."),
       Kind::kNumber},
      {"reward.failure", QT_TRANSLATE_NOOP("OptionSchema", "Failure reward"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Reward of the step that fails (leaves the region or the plant's "
                         "limits); the episode then ends (eq. 5.18: -1e8)."),
       Kind::kNumber},
      {"reward[absolute].failure", QT_TRANSLATE_NOOP("OptionSchema", "Failure reward"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Reward of the step that leaves the region; the episode then ends "
                         "(thesis 5.1: -1000)."),
       Kind::kNumber},

      {"algorithm.type", QT_TRANSLATE_NOOP("OptionSchema", "Algorithm"), "",
       QT_TRANSLATE_NOOP("OptionSchema", "How theta is searched for."), Kind::kChoice},
      {"algorithm[pmmh].iterations", QT_TRANSLATE_NOOP("OptionSchema", "Iterations"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "MCMC iterations of Algorithm 6, one proposal each "
                         "(thesis 5.2: 50,000)."),
       Kind::kInteger, 1},
      {"algorithm.iterations", QT_TRANSLATE_NOOP("OptionSchema", "Iterations"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Gradient steps (thesis 5.2: 500; 5.1: 200)."),
       Kind::kInteger, 1},
      {"algorithm.particles", QT_TRANSLATE_NOOP("OptionSchema", "Particles"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "N of Algorithm 7: particles per estimate of J(theta) "
                         "(thesis 5.2: 1)."),
       Kind::kInteger, 1},
      {"algorithm.resampling", QT_TRANSLATE_NOOP("OptionSchema", "Resampling"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "The particle filter's resampling scheme (Algorithm 7: multinomial)."),
       Kind::kChoice},
      {"algorithm.ess_threshold", QT_TRANSLATE_NOOP("OptionSchema", "ESS threshold"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Resample when the effective sample size falls below this fraction of "
                         "N; 1 resamples at every step as Algorithm 7 does."),
       Kind::kNumber, 0, 1},
      {"algorithm.proposal_cov", QT_TRANSLATE_NOOP("OptionSchema", "Proposal covariance"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Sigma_q, random-walk proposal covariance: theta' ~ N(theta, Sigma_q) "
                         "(Alg. 6; thesis 5.2: diag(10, 1, 1, 1)); positive definite."),
       Kind::kMatrix, kNoLimit, kNoLimit, true},
      {"algorithm.prior_mean", QT_TRANSLATE_NOOP("OptionSchema", "Prior mean"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "m_mu of the prior mu(theta) = N(m_mu, Sigma_mu) (thesis 5.2: 0)."),
       Kind::kVector},
      {"algorithm.prior_cov", QT_TRANSLATE_NOOP("OptionSchema", "Prior covariance"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "Sigma_mu of the prior, positive definite (thesis 5.2: 1000 I)."),
       Kind::kMatrix, kNoLimit, kNoLimit, true},
      {"algorithm.initial_theta", QT_TRANSLATE_NOOP("OptionSchema", "Initial theta"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "theta^(0), where the chain or the gradient ascent starts."),
       Kind::kVector},
      {"algorithm.episodes", QT_TRANSLATE_NOOP("OptionSchema", "Episodes per iteration"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "H, episodes per gradient estimate (thesis 5.2: 100)."),
       Kind::kInteger, 1},
      {"algorithm.learning_rate", QT_TRANSLATE_NOOP("OptionSchema", "Learning rate"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "alpha of the fixed step theta += alpha g (Algorithms 1-3)."),
       Kind::kNumber, 0},
      {"algorithm.eps", QT_TRANSLATE_NOOP("OptionSchema", "Normalised step"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "eps of the step alpha = sqrt(eps / g^T g): theta moves sqrt(eps) "
                         "per iteration whatever the gradient's scale (SPEC.md 6)."),
       Kind::kNumber, 0},
      {"algorithm.baseline", QT_TRANSLATE_NOOP("OptionSchema", "Baseline"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "optimal: the per-component optimal baseline (Algorithms 1, 2); "
                         "none: plain returns. eNAC ignores it."),
       Kind::kChoice},
  };
  return entries;
}

}  // namespace

const std::vector<OptionEntry>& OptionEntries() {
  static const std::vector<OptionEntry> entries = [] {
    std::vector<OptionEntry> all = GeneralEntries();
    // The pantograph's rows go after the general plant rows, before the policy's, so that
    // OptionInfo::order stays the documented order.
    const auto policy = std::find_if(all.begin(), all.end(), [](const OptionEntry& entry) {
      return std::string(entry.path) == "policy.type";
    });
    all.insert(policy, PantographEntries().begin(), PantographEntries().end());
    return all;
  }();
  return entries;
}

const std::vector<TypeEntry>& TypeEntries() {
  static const std::vector<TypeEntry> types = {
      {"plant", {"cart_pole", QT_TRANSLATE_NOOP("OptionSchema", "Cart-pole"),
                 QT_TRANSLATE_NOOP("OptionSchema",
                                   "Inverted pendulum on a cart, thesis 5.2.1 (table 5.2).")}},
      {"plant", {"linear_gaussian", QT_TRANSLATE_NOOP("OptionSchema", "Linear-Gaussian"),
                 QT_TRANSLATE_NOOP("OptionSchema",
                                   "s' = A s + B a + w, where J has a closed form: the plant "
                                   "that proves the estimators right (SPEC.md 3.4).")}},
      {"plant", {"pantograph", QT_TRANSLATE_NOOP("OptionSchema", "Pantograph"),
                 QT_TRANSLATE_NOOP("OptionSchema",
                                   "Planar five-bar manipulator tracking a circle, thesis "
                                   "5.3.2 and chapter 6.")}},
      {"policy", {"linear_gaussian", QT_TRANSLATE_NOOP("OptionSchema", "Linear Gaussian"),
                  QT_TRANSLATE_NOOP("OptionSchema",
                                    "a ~ N(K s, sigma^2 I), theta = K row by row (eq. 5.11).")}},
      {"policy", {"fuzzy_pd", QT_TRANSLATE_NOOP("OptionSchema", "Fuzzy PD"),
                  QT_TRANSLATE_NOOP("OptionSchema",
                                    "PD-type fuzzy controller, theta = the scaling gains "
                                    "(k_e, k_d), thesis 5.1.")}},
      {"policy", {"task_space_pd", QT_TRANSLATE_NOOP("OptionSchema", "Task-space PD"),
                  QT_TRANSLATE_NOOP("OptionSchema",
                                    "Computed-torque PD on the end-effector error, theta = "
                                    "(kp_x, kp_y, kd_x, kd_y), thesis 5.3.")}},
      {"reward", {"interval", QT_TRANSLATE_NOOP("OptionSchema", "Interval"),
                  QT_TRANSLATE_NOOP("OptionSchema",
                                    "0 inside the region, a penalty outside, eq. (5.12).")}},
      {"reward", {"absolute", QT_TRANSLATE_NOOP("OptionSchema", "Absolute value"),
                  QT_TRANSLATE_NOOP("OptionSchema",
                                    "Weighted absolute states and actions, eq. (5.9).")}},
      {"reward", {"quadratic", QT_TRANSLATE_NOOP("OptionSchema", "Quadratic"),
                  QT_TRANSLATE_NOOP("OptionSchema", "-(s^T Q s + a^T C a), eq. (5.13).")}},
      {"reward", {"bounded_quadratic", QT_TRANSLATE_NOOP("OptionSchema", "Bounded quadratic"),
                  QT_TRANSLATE_NOOP("OptionSchema",
                                    "Quadratic inside a box, the failure reward and the end "
                                    "of the episode outside, eqs. (5.18), (5.19).")}},
      {"algorithm", {"pmmh", "PMMH",
                     QT_TRANSLATE_NOOP("OptionSchema",
                                       "Pseudo-marginal Metropolis-Hastings with a particle "
                                       "filter's estimate of J (Algorithms 6, 7).")}},
      {"algorithm", {"reinforce", "REINFORCE",
                     QT_TRANSLATE_NOOP("OptionSchema",
                                       "Episodic likelihood-ratio gradient (Algorithm 1).")}},
      {"algorithm", {"gpomdp", "GPOMDP",
                     QT_TRANSLATE_NOOP("OptionSchema",
                                       "Per-time-step likelihood-ratio gradient "
                                       "(Algorithm 2).")}},
      {"algorithm", {"enac", "eNAC",
                     QT_TRANSLATE_NOOP("OptionSchema",
                                       "Episodic natural actor-critic (Algorithm 3).")}},
      {"algorithm", {"adaptive_pd", QT_TRANSLATE_NOOP("OptionSchema", "Adaptive PD"),
                     QT_TRANSLATE_NOOP("OptionSchema",
                                       "Online gradient adaptation of PD gains by the MIT rule "
                                       "(Algorithm 9).")}},
  };
  return types;
}

}  // namespace bps::internal
