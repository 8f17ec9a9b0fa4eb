#include "figures/figure_view.h"

#include <algorithm>
#include <map>

#include <QGridLayout>
#include <QLabel>
#include <QPalette>
#include <QVBoxLayout>

#include "figures/figure_legend.h"
#include "figures/figure_panel_plot.h"
#include "plots/chain_colors.h"

namespace bps::widgets {
namespace {

constexpr int kPanelExportWidth = 480;
constexpr int kPanelExportHeight = 320;
constexpr int kTitleExportHeight = 40;
// The charts' fonts are enlarged as much (figure_panel_plot.cpp): captions match them.
constexpr double kCaptionFontFactor = 1.2;
constexpr double kTitleFontFactor = 1.4;

QLabel* NewLabel(QWidget* parent, double font_factor, const char* object_name) {
  auto* label = new QLabel(parent);
  QFont font = label->font();
  font.setPointSizeF(font.pointSizeF() * font_factor);
  label->setFont(font);
  label->setWordWrap(true);
  label->setAlignment(Qt::AlignCenter);
  label->setObjectName(QString::fromLatin1(object_name));
  return label;
}

QStringList Names(const std::vector<LegendEntry>& entries) {
  QStringList names;
  for (const LegendEntry& entry : entries) names.append(entry.name);
  return names;
}

}  // namespace

FigureView::FigureView(QWidget* parent)
    : QWidget(parent),
      title_(NewLabel(this, kTitleFontFactor, "figure_title")),
      legend_(NewLabel(this, kCaptionFontFactor, "figure_legend")),
      notes_(NewLabel(this, 1.0, "figure_notes")),
      grid_(new QGridLayout()) {
  // White, like the page the figure goes on (the export renders the widget as it is).
  QPalette page = palette();
  page.setColor(QPalette::Window, Qt::white);
  page.setColor(QPalette::WindowText, Qt::black);
  setPalette(page);
  setAutoFillBackground(true);
  QFont title_font = title_->font();
  title_font.setBold(true);
  title_->setFont(title_font);
  legend_->setTextFormat(Qt::RichText);
  legend_->hide();
  notes_->setAlignment(Qt::AlignLeft | Qt::AlignVCenter);
  notes_->setTextFormat(Qt::PlainText);
  QPalette notes_palette = notes_->palette();
  notes_palette.setColor(QPalette::WindowText, QColor(80, 80, 80));
  notes_->setPalette(notes_palette);
  notes_->hide();
  grid_->setHorizontalSpacing(2);
  grid_->setVerticalSpacing(0);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->setSpacing(4);
  layout->addWidget(title_);
  layout->addWidget(legend_);
  layout->addLayout(grid_, 1);
  layout->addWidget(notes_);
}

void FigureView::SetFigure(const bps::FigureData& figure) {
  figure_ = figure;
  for (ChartPlot* panel : panels_) delete panel;
  for (QLabel* caption : captions_) delete caption;
  panels_.clear();
  captions_.clear();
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

  // One legend beneath the title when every panel repeats the same names; else each panel
  // its own (none for a panel whose only series is named as its title).
  std::vector<std::vector<LegendEntry>> entries;
  for (const bps::FigurePanel& panel : figure.panels) {
    entries.push_back(PanelLegendEntries(panel, color_of));
  }
  bool shared = entries.size() > 1 && !entries.front().empty();
  for (const auto& panel_entries : entries) {
    shared = shared && Names(panel_entries) == Names(entries.front());
  }
  legend_->setText(shared ? LegendHtml(entries.front()) : QString());
  legend_->setVisible(shared);

  const int columns = std::max(figure.columns, 1);
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    const bps::FigurePanel& panel = figure.panels[p];
    const QString panel_title = QString::fromStdString(panel.title);
    const bool redundant = entries[p].size() == 1 && entries[p].front().name == panel_title;
    QStringList caption_lines;
    if (!panel_title.isEmpty()) {
      caption_lines.append(QStringLiteral("<b>%1</b>").arg(panel_title.toHtmlEscaped()));
    }
    if (!shared && !redundant && !entries[p].empty()) {
      caption_lines.append(LegendHtml(entries[p]));
    }
    auto* caption = NewLabel(this, kCaptionFontFactor, "panel_caption");
    caption->setTextFormat(Qt::RichText);
    caption->setText(caption_lines.join(QStringLiteral("<br>")));
    caption->setVisible(!caption_lines.isEmpty());
    auto* plot = new FigurePanelPlot(panel, color_of, this);
    const int index = static_cast<int>(p);
    grid_->addWidget(caption, 2 * (index / columns), index % columns);
    grid_->addWidget(plot, 2 * (index / columns) + 1, index % columns);
    captions_.push_back(caption);
    panels_.push_back(plot);
  }
  const int used_columns = std::min(columns, std::max(panel_count(), 1));
  for (int c = 0; c < used_columns; ++c) grid_->setColumnStretch(c, 1);
  for (int r = 0; r < (panel_count() + columns - 1) / columns; ++r) {
    grid_->setRowStretch(2 * r + 1, 1);
  }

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
