#include "figure_window.h"

#include <algorithm>
#include <cmath>

#include <QComboBox>
#include <QCoreApplication>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QVBoxLayout>

#include "duration_text.h"
#include "figures/figure_catalog.h"
#include "figures/figure_view.h"

namespace bps::workbench {
namespace {

// The quick-look fractions offered; the thesis' figures are the full runs.
constexpr double kFractions[] = {1.0, 0.1, 0.01};

// Two fractions are one choice when they print the same (the Compare window's 300 of 3000
// iterations is 0.1 exactly only up to rounding).
bool SameFraction(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(a, b); }

QString Translated(const std::string& text) {
  return QCoreApplication::translate("FigureCatalog", text.c_str());
}

// Where the figure's runs come from, for the line under the controls.
QString SourceText(const bps::FigureSpec& spec) {
  QString source;
  if (!spec.group.empty()) {
    source = FigureWindow::tr("the comparison group %1").arg(QString::fromStdString(spec.group));
  } else {
    QStringList presets;
    for (const std::string& preset : spec.presets) presets.append(QString::fromStdString(preset));
    source = FigureWindow::tr("the preset(s) %1").arg(presets.join(QStringLiteral(", ")));
  }
  QString text = FigureWindow::tr("Thesis Fig. %1, made from %2; the thesis shows %3 run(s) "
                                  "per algorithm.")
                     .arg(QString::fromStdString(spec.numbers), source)
                     .arg(spec.runs);
  if (!spec.note.empty()) text += QLatin1Char(' ') + Translated(spec.note);
  return text;
}

}  // namespace

QString FigureWindow::EntryText(const bps::FigureSpec& spec) {
  return tr("Fig. %1 – %2").arg(QString::fromStdString(spec.numbers), Translated(spec.title));
}

QStringList FigureWindow::UnmadeLines() {
  QStringList lines;
  for (const bps::UnmadeFigure& figure : bps::UnmadeFigures()) {
    lines.append(tr("Fig. %1 is not made: %2")
                     .arg(QString::fromStdString(figure.numbers), Translated(figure.reason)));
  }
  return lines;
}

FigureWindow::FigureWindow(QWidget* parent) : QWidget(parent) {
  setWindowTitle(tr("Thesis figures"));
  figure_box_ = new QComboBox(this);
  for (const bps::FigureSpec& spec : bps::FigureCatalog()) {
    figure_box_->addItem(EntryText(spec), QString::fromStdString(spec.id));
  }
  figure_box_->setToolTip(
      tr("The thesis' figures that come from runs. Not made (drawings and photographs):\n%1")
          .arg(UnmadeLines().join(QLatin1Char('\n'))));
  runs_ = new QSpinBox(this);
  runs_->setRange(1, 100);
  runs_->setToolTip(tr("Independent runs per algorithm (seeds seed, seed + 1, ...); the sd "
                       "bands of the convergence figures need at least 2."));
  fraction_ = new QComboBox(this);
  fraction_->addItem(tr("full (as in the thesis)"), kFractions[0]);
  fraction_->addItem(tr("1/10 of the iterations (quick look)"), kFractions[1]);
  fraction_->addItem(tr("1/100 of the iterations (a glance)"), kFractions[2]);
  fraction_->setToolTip(tr("Every algorithm runs this fraction of its iterations, so that the "
                           "equal load between them is kept; the shape shows, the final values "
                           "are not the thesis'."));
  make_ = new QPushButton(tr("Make"), this);
  make_->setToolTip(tr("Run the figure's presets and draw it"));
  stop_ = new QPushButton(tr("Stop"), this);
  export_ = new QPushButton(tr("Export…"), this);
  export_->setToolTip(tr("Write the figure as PNG, SVG and PDF and its numbers as CSV into a "
                         "folder"));
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  progress_->setTextVisible(true);
  progress_->setFormat(QString());
  description_ = new QLabel(this);
  description_->setWordWrap(true);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  view_ = new bps::widgets::FigureView(this);
  scroll_ = new QScrollArea(this);
  scroll_->setWidgetResizable(true);
  scroll_->setWidget(view_);

  // One row: the figure's name wants the width, runs and iterations only their own.
  figure_box_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  auto* controls = new QHBoxLayout;
  auto add_labelled = [this, controls](const QString& text, QWidget* field, int stretch) {
    auto* label = new QLabel(text, this);
    label->setBuddy(field);
    controls->addWidget(label);
    controls->addWidget(field, stretch);
  };
  add_labelled(tr("&Figure:"), figure_box_, 1);
  add_labelled(tr("&Runs:"), runs_, 0);
  add_labelled(tr("&Iterations:"), fraction_, 0);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(make_);
  buttons->addWidget(stop_);
  buttons->addWidget(export_);
  buttons->addWidget(progress_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(controls);
  layout->addWidget(description_);
  layout->addLayout(buttons);
  layout->addWidget(scroll_, 1);
  layout->addWidget(status_);

  connect(figure_box_, &QComboBox::currentIndexChanged, this, &FigureWindow::OnFigureChosen);
  connect(make_, &QPushButton::clicked, this, &FigureWindow::Make);
  connect(stop_, &QPushButton::clicked, this, &FigureWindow::StopMaking);
  connect(export_, &QPushButton::clicked, this, &FigureWindow::ExportWithDialog);
  connect(&worker_, &FigureWorker::progress, this, &FigureWindow::OnProgress);
  connect(&worker_, &FigureWorker::finished, this, &FigureWindow::OnFinished);
  connect(&worker_, &FigureWorker::stopped, this, [this] {
    progress_->setFormat(tr("Stopped at %p%"));
    OnEnded(tr("Stopped; the figure shown (if any) is the one made before."), false);
  });
  connect(&worker_, &FigureWorker::failed, this, [this](const QString& message) {
    status_->setStyleSheet(QStringLiteral("color: #b00020;"));  // as the main window's reasons
    OnEnded(tr("Error: %1").arg(message), false);
  });
  resize(1200, 850);
  OnFigureChosen(figure_box_->currentIndex());
  UpdateButtons();
}

const bps::FigureSpec* FigureWindow::SelectedSpec() const {
  return bps::FindFigure(figure_box_->currentData().toString().toStdString());
}

bool FigureWindow::SelectFigure(const QString& id_or_number) {
  const bps::FigureSpec* spec = bps::FindFigure(id_or_number.toStdString());
  if (spec == nullptr) return false;
  const int index = figure_box_->findData(QString::fromStdString(spec->id));
  if (index < 0) return false;
  if (index == figure_box_->currentIndex()) {
    OnFigureChosen(index);  // the runs back to the figure's default
  } else {
    figure_box_->setCurrentIndex(index);
  }
  return true;
}

QString FigureWindow::selected_id() const { return figure_box_->currentData().toString(); }
void FigureWindow::SetRuns(int runs) { runs_->setValue(runs); }
int FigureWindow::runs() const { return runs_->value(); }

void FigureWindow::SetFraction(double fraction) {
  for (int i = 0; i < fraction_->count(); ++i) {
    if (SameFraction(fraction_->itemData(i).toDouble(), fraction)) {
      fraction_->setCurrentIndex(i);
      return;
    }
  }
  fraction_->addItem(tr("%1 of the iterations").arg(fraction, 0, 'g', 3), fraction);
  fraction_->setCurrentIndex(fraction_->count() - 1);
}

double FigureWindow::fraction() const { return fraction_->currentData().toDouble(); }

void FigureWindow::OnFigureChosen(int index) {
  if (index < 0) return;
  const bps::FigureSpec* spec = SelectedSpec();
  if (spec == nullptr) return;
  runs_->setValue(spec->runs);
  description_->setText(SourceText(*spec));
}

bool FigureWindow::Make() {
  if (worker_.running()) return false;
  const bps::FigureSpec* spec = SelectedSpec();
  if (spec == nullptr) {
    status_->setText(tr("Choose a figure first."));
    return false;
  }
  bps::FigureOptions options;
  options.runs = runs_->value();
  options.iteration_fraction = fraction();
  status_->clear();
  status_->setStyleSheet(QString());
  if (!worker_.Start(*spec, options)) return false;  // failed() has said why
  clock_.start();
  progress_->setValue(0);
  progress_->setFormat(tr("%1 rollouts planned").arg(worker_.rollouts_planned()));
  status_->setText(tr("Making Fig. %1…").arg(QString::fromStdString(spec->numbers)));
  UpdateButtons();
  return true;
}

void FigureWindow::StopMaking() { worker_.Stop(); }

void FigureWindow::OnProgress(double fraction, long long done, long long total) {
  progress_->setValue(static_cast<int>(std::lround(1000.0 * fraction)));
  // The time left from the mean rate so far: the runs of a figure differ in cost per rollout
  // (N = 100 particles against 1), so this is a guess until the last preset has started.
  const double elapsed = static_cast<double>(clock_.elapsed()) / 1000.0;
  const double left = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : -1.0;
  progress_->setFormat(tr("%1 of %2 rollouts, about %3 left")
                           .arg(done)
                           .arg(total)
                           .arg(FormatDuration(left)));
}

void FigureWindow::OnFinished(const bps::FigureData& figure) {
  figure_ = figure;
  view_->SetFigure(figure_);
  // A figure of many panels keeps readable panels and scrolls rather than squeezing them.
  // Below about 0.85 of the exported size Qt Charts elides tick labels to "..." (seen on the
  // 16 trace panels of Fig. 5.6 at 2/3).
  const QSize size = bps::widgets::FigureView::ExportSize(
      static_cast<int>(figure_.panels.size()), std::max(1, figure_.columns));
  view_->setMinimumSize(size * 0.85);
  const double seconds = static_cast<double>(clock_.elapsed()) / 1000.0;
  progress_->setValue(progress_->maximum());
  progress_->setFormat(tr("%1 rollouts in %2").arg(worker_.rollouts_planned())
                           .arg(FormatDuration(seconds)));
  OnEnded(tr("Fig. %1 made in %2.")
              .arg(QString::fromStdString(figure_.numbers), FormatDuration(seconds)),
          true);
}

void FigureWindow::OnEnded(const QString& message, bool ok) {
  status_->setText(message);
  UpdateButtons();
  emit figureFinished(ok);
}

bool FigureWindow::ExportTo(const QString& directory, QString* error) const {
  if (figure_.panels.empty()) {
    *error = tr("there is no figure yet: press Make first");
    return false;
  }
  return bps::widgets::ExportFigure(figure_, directory, error);
}

void FigureWindow::ExportWithDialog() {
  const QString directory =
      QFileDialog::getExistingDirectory(this, tr("Export the figure to a folder"));
  if (directory.isEmpty()) return;
  QString error;
  if (!ExportTo(directory, &error)) {
    QMessageBox::warning(this, tr("Export failed"), error);
    status_->setText(tr("Export failed: %1").arg(error));
    return;
  }
  status_->setText(tr("Exported %1.png, .svg, .pdf and .csv to %2")
                       .arg(QString::fromStdString(figure_.id), directory));
}

void FigureWindow::UpdateButtons() {
  const bool busy = worker_.running();
  make_->setEnabled(!busy);
  stop_->setEnabled(busy);
  figure_box_->setEnabled(!busy);
  runs_->setEnabled(!busy);
  fraction_->setEnabled(!busy);
  export_->setEnabled(!busy && !figure_.panels.empty());
}

}  // namespace bps::workbench
