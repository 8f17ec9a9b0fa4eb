// The catalogue of the thesis' figures (core/figures/figure_catalog.h): every entry's presets
// and group exist and plan (figure_run.h's FigureRun), ids are unique file stems, lookups by id
// and by number (also inside a range "5.22-5.24"), and the figures not made are not in it.
#include <algorithm>
#include <cctype>
#include <set>
#include <stdexcept>
#include <string>

#include <QtTest>

#include "experiment/presets/presets.h"
#include "figures/figure_catalog.h"
#include "figures/figure_run.h"

namespace bps {

class FigureCatalogTest : public QObject {
  Q_OBJECT

 private slots:
  void EveryEntryPlans() {
    QVERIFY(FigureCatalog().size() >= 30);
    for (const FigureSpec& spec : FigureCatalog()) {
      const std::string& id = spec.id;
      QVERIFY2(!spec.parts.empty(), id.c_str());
      QVERIFY2(spec.runs >= 1, id.c_str());
      // Presets, each of which exists; a group figure's are the group's thesis runs: members
      // of the group that are not this project's additions (thesis-5.2-smc).
      QVERIFY2(!spec.presets.empty(), id.c_str());
      for (const std::string& preset : spec.presets) {
        QVERIFY2(PresetJson(preset).has_value(), (id + ": " + preset).c_str());
      }
      if (!spec.group.empty()) {
        const std::vector<std::string> members = PresetsInGroup(spec.group);
        const std::vector<std::string> additions = PresetsInGroup("thesis-5.2-smc");
        std::size_t thesis_members = 0;
        for (const std::string& member : members) {
          const bool added =
              std::find(additions.begin(), additions.end(), member) != additions.end();
          const bool drawn =
              std::find(spec.presets.begin(), spec.presets.end(), member) != spec.presets.end();
          QVERIFY2(added != drawn, (id + ": " + member).c_str());
          if (!added) ++thesis_members;
        }
        QCOMPARE(spec.presets.size(), thesis_members);
      }
      // It plans (nothing runs until Step()): every preset validates, and with the spec's runs.
      const FigureRun run(spec, FigureOptions{});
      const std::size_t expected = spec.presets.size();
      QCOMPARE(run.plan().entries.size(), expected);
      QCOMPARE(run.plan().runs, spec.runs);
      QVERIFY(!run.done());
      QCOMPARE(run.progress(), 0.0);
    }
  }

  void IdsAreUniqueFileStems() {
    std::set<std::string> ids;
    for (const FigureSpec& spec : FigureCatalog()) {
      QVERIFY2(ids.insert(spec.id).second, spec.id.c_str());
      QCOMPARE(spec.id, "fig-" + spec.numbers);
      for (char c : spec.id) {
        QVERIFY2(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.',
                 spec.id.c_str());
      }
    }
  }

  void FindsByIdAndByNumber() {
    const FigureSpec* by_number = FindFigure("5.8");
    QVERIFY(by_number != nullptr);
    QCOMPARE(by_number->id, std::string("fig-5.8"));
    QCOMPARE(FindFigure("fig-5.8"), by_number);
    // A number inside a range finds the range's entry.
    const FigureSpec* range = FindFigure("5.23");
    QVERIFY(range != nullptr);
    QCOMPARE(range->numbers, std::string("5.22-5.24"));
    QCOMPARE(FindFigure("5.22"), range);
    QCOMPARE(FindFigure("5.24"), range);
    QCOMPARE(FindFigure("fig-5.23"), range);
    QCOMPARE(FindFigure("fig-5.22-5.24"), range);
    QCOMPARE(FindFigure("5.26")->numbers, std::string("5.26-5.27"));
    // Not made, not a figure, or malformed.
    QVERIFY(FindFigure("5.1") == nullptr);
    QVERIFY(FindFigure("5.25x") == nullptr);
    QVERIFY(FindFigure("5.2-") == nullptr);
    QVERIFY(FindFigure("") == nullptr);
    QVERIFY(FindFigure("fig-") == nullptr);
    QVERIFY(FindFigure("7.1") == nullptr);
  }

  void UnmadeFiguresAreNotInTheCatalogue() {
    QVERIFY(!UnmadeFigures().empty());
    for (const UnmadeFigure& unmade : UnmadeFigures()) {
      QVERIFY2(FindFigure(unmade.numbers) == nullptr, unmade.numbers.c_str());
      QVERIFY2(!unmade.reason.empty(), unmade.numbers.c_str());
    }
  }

  void FiguresOfAGroup() {
    const std::vector<const FigureSpec*> interval = FiguresOfGroup("thesis-5.2-interval");
    std::set<std::string> numbers;
    for (const FigureSpec* spec : interval) {
      QCOMPARE(spec->group, std::string("thesis-5.2-interval"));
      numbers.insert(spec->numbers);
    }
    // Traces, convergence and test runs come from the group; the histograms from its MCMC preset.
    QVERIFY(numbers == std::set<std::string>({"5.6", "5.8", "5.9"}));
    QVERIFY(FiguresOfGroup("").empty());
    QVERIFY(FiguresOfGroup("no-such-group").empty());
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::FigureCatalogTest)
#include "figure_catalog_test.moc"
