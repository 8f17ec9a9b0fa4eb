// ParameterPicker with the trace and histogram panels of a 30-parameter run: the first four
// shown at first, the others hidden (and not drawn), "next 4" / "previous 4" page through the
// gains and wrap round, a ticked name shows its plot, All / None; a 4-parameter run shows all
// and needs no picker.

#include <vector>

#include <QLineSeries>
#include <QListWidget>
#include <QPushButton>
#include <QToolButton>
#include <QtTest>

#include "plots/histogram_plot.h"
#include "plots/parameter_histogram_panel.h"
#include "plots/parameter_picker.h"
#include "plots/parameter_trace_panel.h"
#include "plots/trace_plot.h"

using bps::widgets::ParameterHistogramPanel;
using bps::widgets::ParameterPicker;
using bps::widgets::ParameterTracePanel;

namespace {

// The ballbot's gain names, K's rows in order (linear_gaussian_policy.cpp).
QStringList BallbotGains() {
  const QStringList states = {"phi_x", "phi_x_dot", "phi_y", "phi_y_dot", "phi_z",
                              "phi_z_dot", "theta_x", "theta_x_dot", "theta_y", "theta_y_dot"};
  QStringList names;
  for (int j = 1; j <= 3; ++j) {
    for (const QString& state : states) names.append(QStringLiteral("k%1_%2").arg(j).arg(state));
  }
  return names;
}

// The indices shown by both panels, checked to agree with each other and with the picker.
std::vector<int> Shown(const ParameterPicker& picker, const ParameterTracePanel& traces,
                       const ParameterHistogramPanel& histograms) {
  std::vector<int> shown;
  for (int k = 0; k < traces.plot_count(); ++k) {
    const bool on = traces.plot_shown(k);
    if (on != histograms.plot_shown(k) || on != picker.selection()[k] ||
        on == traces.plot(k)->isHidden() || on == histograms.plot(k)->isHidden()) {
      return {-1};  // the views disagree
    }
    if (on) shown.push_back(k);
  }
  return shown;
}

}  // namespace

class ParameterPickerTest : public QObject {
  Q_OBJECT

 private slots:
  void ThirtyGainsShowFourAtATime() {
    ParameterTracePanel traces;
    ParameterHistogramPanel histograms;
    ParameterPicker picker;
    QObject::connect(&picker, &ParameterPicker::SelectionChanged, [&] {
      traces.SetShown(picker.selection());
      histograms.SetShown(picker.selection());
    });
    const QStringList names = BallbotGains();
    traces.SetParameters(names);
    histograms.SetParameters(names);
    picker.SetParameters(names);
    QVERIFY(picker.needed());
    QCOMPARE(picker.list()->count(), 30);
    // The thesis' first four gains: K's first row on phi_x, phi_x_dot, phi_y, phi_y_dot.
    QCOMPARE(Shown(picker, traces, histograms), std::vector<int>({0, 1, 2, 3}));
    QCOMPARE(traces.shown_count(), 4);
    QVERIFY(picker.summary_button()->text().contains(QStringLiteral("4 of 30")));
    QVERIFY(picker.summary_button()->text().contains(QStringLiteral("k1_phi_x")));

    picker.ShowNextBlock();
    QCOMPARE(Shown(picker, traces, histograms), std::vector<int>({4, 5, 6, 7}));
    for (int i = 0; i < 5; ++i) picker.ShowNextBlock();  // 8.., 12.., 16.., 20.., 24..
    QCOMPARE(Shown(picker, traces, histograms), std::vector<int>({24, 25, 26, 27}));
    picker.ShowNextBlock();  // the last, short block
    QCOMPARE(Shown(picker, traces, histograms), std::vector<int>({28, 29}));
    picker.ShowNextBlock();  // wraps round
    QCOMPARE(Shown(picker, traces, histograms), std::vector<int>({0, 1, 2, 3}));
    picker.ShowPreviousBlock();  // and back
    QCOMPARE(Shown(picker, traces, histograms), std::vector<int>({28, 29}));
    picker.ShowPreviousBlock();
    QCOMPARE(Shown(picker, traces, histograms), std::vector<int>({24, 25, 26, 27}));

    // Ticking a name in the list adds its plot; unticking removes it.
    picker.list()->item(10)->setCheckState(Qt::Checked);
    QCOMPARE(Shown(picker, traces, histograms), std::vector<int>({10, 24, 25, 26, 27}));
    picker.list()->item(25)->setCheckState(Qt::Unchecked);
    QCOMPARE(Shown(picker, traces, histograms), std::vector<int>({10, 24, 26, 27}));
    // "previous" from a selection starting inside a block goes to that block's start.
    picker.ShowPreviousBlock();
    QCOMPARE(Shown(picker, traces, histograms), std::vector<int>({8, 9, 10, 11}));

    // All and None (the popup's buttons).
    const QList<QPushButton*> buttons = picker.findChildren<QPushButton*>();
    QCOMPARE(buttons.size(), 2);
    for (QPushButton* button : buttons) {
      if (button->text() == QStringLiteral("All")) button->click();
    }
    QCOMPARE(traces.shown_count(), 30);
    QCOMPARE(histograms.shown_count(), 30);
    for (QPushButton* button : buttons) {
      if (button->text() == QStringLiteral("None")) button->click();
    }
    QCOMPARE(traces.shown_count(), 0);
    QVERIFY(picker.summary_button()->text().contains(QStringLiteral("0 of 30")));
  }

  void HiddenPlotsAreNotDrawn() {
    ParameterTracePanel traces;
    ParameterPicker picker;
    QObject::connect(&picker, &ParameterPicker::SelectionChanged,
                     [&] { traces.SetShown(picker.selection()); });
    traces.SetParameters(BallbotGains());
    picker.SetParameters(BallbotGains());
    std::vector<std::vector<double>> columns(30, std::vector<double>{1.0, 2.0, 3.0});
    traces.SetParameterColumns(columns, 0);
    QCOMPARE(traces.plot(3)->trace_series()->count(), 3);
    QCOMPARE(traces.plot(4)->trace_series()->count(), 0);
    // Shown later, it is drawn on the next refresh.
    picker.ShowNextBlock();
    traces.SetParameterColumns(columns, 0);
    QCOMPARE(traces.plot(4)->trace_series()->count(), 3);
  }

  void FewParametersShowAll() {
    ParameterPicker picker;
    picker.SetParameters({"k_phi", "k_phi_dot", "k_p", "k_p_dot"});
    QVERIFY(!picker.needed());
    QCOMPARE(picker.selection(), std::vector<bool>(4, true));
    picker.SetParameters({});
    QCOMPARE(picker.selected_count(), 0);
    picker.ShowNextBlock();  // nothing to page through: no crash
  }
};

QTEST_MAIN(ParameterPickerTest)
#include "parameter_picker_test.moc"
