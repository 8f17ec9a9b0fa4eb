#include "figures/figure_catalog.h"

#include <algorithm>

#include "experiment/presets/presets.h"

// The titles are translated by the workbench (context "FigureCatalog"); the core has no Qt.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {
namespace {

using P = FigurePart;

FigureSpec Figure(std::string numbers, const char* title, std::vector<FigurePart> parts) {
  FigureSpec spec;
  spec.id = "fig-" + numbers;
  spec.numbers = std::move(numbers);
  spec.title = title;
  spec.parts = std::move(parts);
  return spec;
}

// The group "thesis-5.2-smc" holds this project's additions to the thesis' 5.2 groups (the
// tempered SMC presets, issue 13). A thesis figure draws the thesis' runs: from a group it
// takes the members that are not additions, and keeps the group's name for the Compare
// window's list of the group's figures.
constexpr char kAdditionsGroup[] = "thesis-5.2-smc";

FigureSpec FromGroup(FigureSpec spec, std::string group, int runs = 1) {
  const std::vector<std::string> additions = PresetsInGroup(kAdditionsGroup);
  for (const std::string& name : PresetsInGroup(group)) {
    if (std::find(additions.begin(), additions.end(), name) == additions.end()) {
      spec.presets.push_back(name);
    }
  }
  spec.group = std::move(group);
  spec.runs = runs;
  return spec;
}

FigureSpec FromPresets(FigureSpec spec, std::vector<std::string> presets, int runs = 1) {
  spec.presets = std::move(presets);
  spec.runs = runs;
  return spec;
}

FigureSpec WithSignals(FigureSpec spec, std::vector<std::string> signals) {
  spec.signal_names = std::move(signals);
  return spec;
}

FigureSpec WithNote(FigureSpec spec, std::string note) {
  spec.note = std::move(note);
  return spec;
}

// Thesis 5.1: one gradient algorithm with the absolute and the interval reward (Figs. 5.3-5.5).
FigureSpec ClosedLoop(std::string number, const char* title, const std::string& algorithm) {
  return FromPresets(Figure(std::move(number), title, {P::kTestRuns}),
                     {"cartpole-fuzzy-absolute-" + algorithm,
                      "cartpole-fuzzy-interval-" + algorithm});
}

FigureSpec Scatter(std::string number, const char* title, int first, int second) {
  FigureSpec spec = FromPresets(Figure(std::move(number), title, {P::kScatter}),
                                {"ballbot-5p4-adaptive"});
  spec.scatter_pair[0] = first;
  spec.scatter_pair[1] = second;
  return spec;
}

std::vector<FigureSpec> MakeCatalog() {
  std::vector<FigureSpec> figures;
  figures.push_back(FromPresets(
      Figure("5.2", QT_TRANSLATE_NOOP("FigureCatalog", "Normalised average return for eNAC and GPOMDP"),
             {P::kNormalisedReturn}),
      {"cartpole-fuzzy-absolute-enac", "cartpole-fuzzy-absolute-gpomdp",
       "cartpole-fuzzy-interval-enac", "cartpole-fuzzy-interval-gpomdp"}));
  figures.push_back(ClosedLoop(
      "5.3", QT_TRANSLATE_NOOP("FigureCatalog", "Closed-loop responses for eNAC"), "enac"));
  figures.push_back(ClosedLoop(
      "5.4", QT_TRANSLATE_NOOP("FigureCatalog", "Closed-loop responses for GPOMDP"), "gpomdp"));
  figures.push_back(ClosedLoop(
      "5.5", QT_TRANSLATE_NOOP("FigureCatalog", "Closed-loop responses for REINFORCE"),
      "reinforce"));

  // Thesis 5.2, the interval reward (Figs. 5.6-5.9) and the quadratic one (5.10-5.13).
  struct Reward {
    const char* group;
    const char* mcmc_preset;
    std::string traces, histograms, convergence, test_run;
    const char* traces_title;
    const char* histograms_title;
    const char* convergence_title;
    const char* test_run_title;
  };
  const Reward rewards[] = {
      {"thesis-5.2-interval", "cartpole-interval-n1", "5.6", "5.7", "5.8", "5.9",
       QT_TRANSLATE_NOOP("FigureCatalog", "Trace plots for MCMC and gradient-based algorithms, interval reward"),
       QT_TRANSLATE_NOOP("FigureCatalog", "Histograms of the MCMC policy parameters, interval reward"),
       QT_TRANSLATE_NOOP("FigureCatalog", "Convergence at equal load, interval reward"),
       QT_TRANSLATE_NOOP("FigureCatalog", "A test run of each algorithm, interval reward")},
      {"thesis-5.2-quadratic", "cartpole-quadratic-n1", "5.10", "5.11", "5.12", "5.13",
       QT_TRANSLATE_NOOP("FigureCatalog", "Trace plots for MCMC and gradient-based algorithms, quadratic reward"),
       QT_TRANSLATE_NOOP("FigureCatalog", "Histograms of the MCMC policy parameters, quadratic reward"),
       QT_TRANSLATE_NOOP("FigureCatalog", "Convergence at equal load, quadratic reward"),
       QT_TRANSLATE_NOOP("FigureCatalog", "A test run of each algorithm, quadratic reward")},
  };
  for (const Reward& reward : rewards) {
    figures.push_back(FromGroup(Figure(reward.traces, reward.traces_title, {P::kTraces}),
                                reward.group));
    figures.push_back(FromPresets(
        Figure(reward.histograms, reward.histograms_title, {P::kHistograms}),
        {reward.mcmc_preset}));
    figures.push_back(FromGroup(
        Figure(reward.convergence, reward.convergence_title, {P::kConvergence}), reward.group,
        5));
    figures.push_back(FromGroup(Figure(reward.test_run, reward.test_run_title, {P::kTestRuns}),
                                reward.group));
  }

  // The number of particles (Figs. 5.14-5.16) and the proposal's size (5.17, 5.18; the thesis
  // draws their traces and returns, and the histograms are added: the issue asks each variant
  // group for traces, returns and histograms).
  figures.push_back(FromGroup(
      Figure("5.14", QT_TRANSLATE_NOOP("FigureCatalog", "MCMC traces with N = 1, 10 and 100 particles"),
             {P::kTraces}),
      "thesis-5.2-particles"));
  figures.push_back(FromGroup(
      Figure("5.15", QT_TRANSLATE_NOOP("FigureCatalog", "MCMC return with N = 1, 10 and 100 particles"),
             {P::kConvergence}),
      "thesis-5.2-particles", 5));
  figures.push_back(FromGroup(
      Figure("5.16", QT_TRANSLATE_NOOP("FigureCatalog", "MCMC histograms with N = 1, 10 and 100 particles"),
             {P::kHistograms}),
      "thesis-5.2-particles"));
  figures.push_back(FromGroup(
      Figure("5.17", QT_TRANSLATE_NOOP("FigureCatalog", "MCMC with a small and a large Sigma_q, sigma = 2.5"),
             {P::kTraces, P::kConvergence, P::kHistograms}),
      "thesis-5.2-sigmaq-sigma2p5"));
  figures.push_back(FromGroup(
      Figure("5.18", QT_TRANSLATE_NOOP("FigureCatalog", "MCMC with a small and a large Sigma_q, sigma = 1.5"),
             {P::kTraces, P::kConvergence, P::kHistograms}),
      "thesis-5.2-sigmaq-sigma1p5"));

  // Thesis 5.3, the pantograph (Figs. 5.20-5.28).
  figures.push_back(WithNote(
      FromGroup(Figure("5.20-5.21",
                       QT_TRANSLATE_NOOP("FigureCatalog", "Average return of MCMC and eNAC, 2-D manipulator"),
                       {P::kConvergence}),
                "thesis-5.3", 5),
      "Adaptive PD learns no return (its objective is the tracking error), so it has no curve."));
  figures.push_back(FromGroup(
      Figure("5.22-5.24", QT_TRANSLATE_NOOP("FigureCatalog", "Trace plots for MCMC, eNAC and adaptive PD, 2-D manipulator"),
             {P::kTraces}),
      "thesis-5.3"));
  figures.push_back(FromPresets(
      Figure("5.25", QT_TRANSLATE_NOOP("FigureCatalog", "Histograms of the MCMC policy parameters (last quarter), 2-D manipulator"),
             {P::kHistograms}),
      {"pantograph-5p3-pmmh"}));
  figures.push_back(WithSignals(
      FromGroup(Figure("5.26-5.27",
                       QT_TRANSLATE_NOOP("FigureCatalog", "Tracking error in x and in y, 2-D manipulator"),
                       {P::kTestRuns}),
                "thesis-5.3"),
      {"e_x", "e_y"}));
  figures.push_back(FromGroup(
      Figure("5.28", QT_TRANSLATE_NOOP("FigureCatalog", "Circular reference and actual path, 2-D manipulator"),
             {P::kPaths}),
      "thesis-5.3"));

  // Thesis 5.4, the ballbot with adaptive MCMC (Figs. 5.30-5.36).
  const std::vector<std::string> ballbot = {"ballbot-5p4-adaptive"};
  figures.push_back(FromPresets(
      Figure("5.30", QT_TRANSLATE_NOOP("FigureCatalog", "Trace plots of adaptive MCMC, ballbot"), {P::kTraces}),
      ballbot));
  figures.push_back(FromPresets(
      Figure("5.31", QT_TRANSLATE_NOOP("FigureCatalog", "Histograms of adaptive MCMC, ballbot"),
             {P::kHistograms}),
      ballbot));
  figures.push_back(Scatter(
      "5.32", QT_TRANSLATE_NOOP("FigureCatalog", "Learned policy (theta_1, theta_2), adaptive MCMC, ballbot"), 0, 1));
  figures.push_back(Scatter(
      "5.33", QT_TRANSLATE_NOOP("FigureCatalog", "Learned policy (theta_3, theta_4), adaptive MCMC, ballbot"), 2, 3));
  FigureSpec log_return = FromPresets(
      Figure("5.34", QT_TRANSLATE_NOOP("FigureCatalog", "Expected return of adaptive MCMC on a log scale, ballbot"),
             {P::kConvergence}),
      ballbot);
  log_return.log_return = true;
  figures.push_back(log_return);
  figures.push_back(WithSignals(
      FromPresets(Figure("5.35", QT_TRANSLATE_NOOP("FigureCatalog", "Torque profiles of adaptive MCMC, ballbot"),
                         {P::kTestRuns}),
                  ballbot),
      {"tau_1", "tau_2", "tau_3"}));
  figures.push_back(WithSignals(
      FromPresets(Figure("5.36", QT_TRANSLATE_NOOP("FigureCatalog", "Time responses of adaptive MCMC, ballbot"),
                         {P::kTestRuns}),
                  ballbot),
      {"phi_x", "phi_y", "theta_x", "theta_y"}));

  // Thesis chapter 6, the pantograph learning on hardware: here its simulated counterpart
  // (the same preset runs on the device through the Hardware dock).
  const std::vector<std::string> chapter6 = {"pantograph-ch6-pmmh"};
  const std::string simulated =
      "On the simulated pantograph; the thesis' figure is from the physical robot.";
  figures.push_back(WithNote(
      FromPresets(Figure("6.3", QT_TRANSLATE_NOOP("FigureCatalog", "Trace plots and average return, manipulator (chapter 6)"),
                         {P::kTraces, P::kConvergence}),
                  chapter6),
      simulated));
  figures.push_back(WithNote(
      WithSignals(FromPresets(Figure("6.4", QT_TRANSLATE_NOOP("FigureCatalog", "Position error in x and in y, manipulator (chapter 6)"),
                                     {P::kTestRuns}),
                              chapter6),
                  {"e_x", "e_y"}),
      simulated));
  figures.push_back(WithNote(
      WithSignals(FromPresets(Figure("6.5", QT_TRANSLATE_NOOP("FigureCatalog", "Torque profiles generated by the motors (chapter 6)"),
                                     {P::kTestRuns}),
                              chapter6),
                  {"tau1", "tau2"}),
      simulated));
  figures.push_back(WithNote(
      FromPresets(Figure("6.6", QT_TRANSLATE_NOOP("FigureCatalog", "Circular reference and actual path, manipulator (chapter 6)"),
                         {P::kPaths}),
                  chapter6),
      simulated));
  return figures;
}

// "5.26-5.27" covers 5.26 and 5.27; "5.22-5.24" also 5.23.
bool CoversNumber(const std::string& numbers, const std::string& number) {
  if (numbers == number) return true;
  const std::size_t dash = numbers.find('-');
  if (dash == std::string::npos) return false;
  const std::string first = numbers.substr(0, dash);
  const std::string last = numbers.substr(dash + 1);
  const std::size_t dot = first.find('.');
  if (dot == std::string::npos || number.substr(0, dot + 1) != first.substr(0, dot + 1)) {
    return false;
  }
  try {
    const int low = std::stoi(first.substr(dot + 1));
    const int high = std::stoi(last.substr(dot + 1));
    std::size_t used = 0;
    const int value = std::stoi(number.substr(dot + 1), &used);
    return used == number.size() - dot - 1 && value >= low && value <= high;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

const std::vector<FigureSpec>& FigureCatalog() {
  static const std::vector<FigureSpec> catalog = MakeCatalog();
  return catalog;
}

const FigureSpec* FindFigure(const std::string& id_or_number) {
  for (const FigureSpec& spec : FigureCatalog()) {
    if (spec.id == id_or_number || CoversNumber(spec.numbers, id_or_number)) return &spec;
  }
  const std::string prefix = "fig-";
  if (id_or_number.rfind(prefix, 0) == 0) return FindFigure(id_or_number.substr(prefix.size()));
  return nullptr;
}

std::vector<const FigureSpec*> FiguresOfGroup(const std::string& group) {
  std::vector<const FigureSpec*> figures;
  for (const FigureSpec& spec : FigureCatalog()) {
    if (!group.empty() && spec.group == group) figures.push_back(&spec);
  }
  return figures;
}

std::vector<UnmadeFigure> UnmadeFigures() {
  return {
      {"5.1", "the fuzzy controller's membership functions: a diagram of the controller's "
              "design (SPEC.md fixes them), not a result of learning"},
      {"5.19", "a schematic drawing of the planar manipulator"},
      {"5.29", "a schematic drawing of the ballbot"},
      {"6.1", "a photograph of the physical set-up"},
      {"6.2", "a block diagram of the learning loop"},
  };
}

}  // namespace bps
