// The legend names of a figure's presets (core/figures/entry_labels.h): the thesis' algorithm
// names, qualified only where two presets of one figure share an algorithm.
#include <string>
#include <vector>

#include <QtTest>

#include "figures/entry_labels.h"
#include "figures/figure_catalog.h"
#include "figures/figure_run.h"

namespace bps {
namespace {

std::vector<std::string> LabelsOf(const std::string& figure) {
  const FigureRun run(*FindFigure(figure), FigureOptions{});
  return EntryLabels(run.plan());
}

}  // namespace

class EntryLabelsTest : public QObject {
  Q_OBJECT

 private slots:
  void DifferentAlgorithmsAreNamedByAlgorithm() {
    // Fig. 5.8: table 5.3's order.
    QVERIFY(LabelsOf("5.8") ==
            std::vector<std::string>({"MCMC", "eNAC", "GPOMDP", "REINFORCE"}));
    QVERIFY(LabelsOf("5.28") ==
            std::vector<std::string>({"MCMC", "eNAC", "adaptive PD"}));
    QVERIFY(LabelsOf("5.30") == std::vector<std::string>({"adaptive MCMC"}));
  }

  void SharedAlgorithmsAddWhatTellsThemApart() {
    // Fig. 5.2: two rewards per algorithm.
    QVERIFY(LabelsOf("5.2") == std::vector<std::string>({"eNAC, absolute reward",
                                                         "eNAC, interval reward",
                                                         "GPOMDP, absolute reward",
                                                         "GPOMDP, interval reward"}));
    // Fig. 5.15: the particle counts.
    QVERIFY(LabelsOf("5.15") ==
            std::vector<std::string>({"MCMC, N = 1", "MCMC, N = 10", "MCMC, N = 100"}));
    // Fig. 5.17: nothing but the preset names' words differ.
    QVERIFY(LabelsOf("5.17") == std::vector<std::string>({"MCMC, large", "MCMC, small"}));
  }

  void EveryFigureHasDistinctLabels() {
    for (const FigureSpec& spec : FigureCatalog()) {
      const FigureRun run(spec, FigureOptions{});
      const std::vector<std::string> labels = EntryLabels(run.plan());
      QCOMPARE(labels.size(), run.plan().entries.size());
      for (std::size_t i = 0; i < labels.size(); ++i) {
        QVERIFY2(!labels[i].empty(), spec.id.c_str());
        for (std::size_t j = 0; j < i; ++j) QVERIFY2(labels[i] != labels[j], spec.id.c_str());
      }
    }
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::EntryLabelsTest)
#include "entry_labels_test.moc"
