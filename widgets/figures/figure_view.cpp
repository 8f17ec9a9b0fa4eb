#include "figures/figure_view.h"

#include <algorithm>
#include <map>

#include <QGridLayout>
#include <QLabel>
#include <QPalette>
#include <QVBoxLayout>

#include "figures/figure_panel_plot.h"
#include "plots/chain_colors.h"

namespace bps::widgets {
namespace {

constexpr int kPanelExportWidth = 480;
constexpr int kPanelExportHeight = 320;
constexpr int kTitleExportHeight = 40;

// The names a panel's legend lists, in order: each once, nameless series left out.
std::vector<std::string> LegendNames(const bps::FigurePanel& panel) {
  std::vector<std::string> names;
  for (const bps::FigureSeries& series : panel.series) {
    if (series.name.empty()) continue;
    if (std::find(names.begin(), names.end(), series.name) == names.end()) {
      names.push_back(series.name);
    }
  }
  return names;
}

}  // namespace

FigureView::FigureView(QWidget* parent)
    : QWidget(parent),
      title_(new QLabel(this)),
      notes_(new QLabel(this)),
      grid_(new QGridLayout()) {
  // White, like the page the figure goes on (the export renders the widget as it is).
  QPalette page = palette();
  page.setColor(QPalette::Window, Qt::white);
  page.setColor(QPalette::WindowText, Qt::black);
  setPalette(page);
  setAutoFillBackground(true);
  QFont title_font = title_->font();
  title_font.setBold(true);
  title_font.setPointSizeF(title_font.pointSizeF() * 1.25);
  title_->setFont(title_font);
  title_->setWordWrap(true);
  title_->setAlignment(Qt::AlignCenter);
  notes_->setWordWrap(true);
  QPalette notes_palette = notes_->palette();
  notes_palette.setColor(QPalette::WindowText, QColor(80, 80, 80));
  notes_->setPalette(notes_palette);
  notes_->hide();
  grid_->setSpacing(2);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->setSpacing(4);
  layout->addWidget(title_);
  layout->addLayout(grid_, 1);
  layout->addWidget(notes_);
}

void FigureView::SetFigure(const bps::FigureData& figure) {
  figure_ = figure;
  for (ChartPlot* panel : panels_) delete panel;
  panels_.clear();
  for (int c = 0; c < grid_->columnCount(); ++c) grid_->setColumnStretch(c, 0);
  for (int r = 0; r < grid_->rowCount(); ++r) grid_->setRowStretch(r, 0);

  const QString numbers = QString::fromStdString(figure.numbers);
  const QString title = QString::fromStdString(figure.title);
  // "Figs." for a set the thesis prints as several figures ("5.26-5.27").
  const bool several = numbers.contains(u'-') || numbers.contains(u',');
  if (numbers.isEmpty()) {
    title_->setText(title);
  } else {
    title_->setText(several ? tr("Figs. %1: %2").arg(numbers, title)
                            : tr("Fig. %1: %2").arg(numbers, title));
  }
  setWindowTitle(title_->text());

  // A name has one colour in every panel, in order of first appearance; references (dashed)
  // are grey and take no colour from the palette.
  std::map<std::string, int> colour_index;
  for (const bps::FigurePanel& panel : figure.panels) {
    for (const bps::FigureSeries& series : panel.series) {
      if (series.style == SeriesStyle::kDashed) continue;
      colour_index.emplace(series.name, static_cast<int>(colour_index.size()));
    }
  }
  const auto color_of = [&colour_index](const std::string& name) {
    const auto found = colour_index.find(name);
    return ChainColor(found == colour_index.end() ? 0 : found->second);
  };

  // One legend on the first panel when every panel repeats the same names (the rest of the
  // first row keeps its space, for plot areas in line); else each its own (a panel whose
  // only series is named as its title needs none).
  bool shared_legend = figure.panels.size() > 1;
  for (const bps::FigurePanel& panel : figure.panels) {
    shared_legend = shared_legend && LegendNames(panel) == LegendNames(figure.panels.front());
  }
  const int columns = std::max(figure.columns, 1);
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    const bps::FigurePanel& panel = figure.panels[p];
    const std::vector<std::string> names = LegendNames(panel);
    const bool redundant = names.size() == 1 && names.front() == panel.title;
    const int index = static_cast<int>(p);
    PanelLegend legend = PanelLegend::kNone;
    if (!names.empty() && !redundant) {
      legend = !shared_legend || p == 0 ? PanelLegend::kShown
               : index < columns        ? PanelLegend::kSpaceOnly
                                        : PanelLegend::kNone;
    }
    auto* plot = new FigurePanelPlot(panel, color_of, legend, this);
    grid_->addWidget(plot, index / columns, index % columns);
    panels_.push_back(plot);
  }
  const int used_columns = std::min(columns, std::max(panel_count(), 1));
  for (int c = 0; c < used_columns; ++c) grid_->setColumnStretch(c, 1);
  for (int r = 0; r < (panel_count() + columns - 1) / columns; ++r) grid_->setRowStretch(r, 1);

  QStringList notes;
  for (const std::string& note : figure.notes) notes.append(QString::fromStdString(note));
  notes_->setText(notes.join(QStringLiteral("\n")));
  notes_->setVisible(!notes.isEmpty());
}

QSize FigureView::ExportSize(int panels, int columns) {
  columns = std::max(columns, 1);
  panels = std::max(panels, 1);
  const int used_columns = std::min(columns, panels);
  const int rows = (panels + columns - 1) / columns;
  return QSize(kPanelExportWidth * used_columns, kPanelExportHeight * rows + kTitleExportHeight);
}

}  // namespace bps::widgets
