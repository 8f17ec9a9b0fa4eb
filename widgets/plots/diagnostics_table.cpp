#include "plots/diagnostics_table.h"

#include <cmath>

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace bps::widgets {
namespace {

const QColor kWarningBackground(255, 205, 205);

QString Figure(double value, char format, int precision) {
  return std::isfinite(value) ? QString::number(value, format, precision) : QStringLiteral("–");
}

QString CsvNumber(double value) {
  if (std::isnan(value)) return QStringLiteral("nan");
  return QString::number(value, 'g', 17);
}

}  // namespace

DiagnosticsTable::DiagnosticsTable(QWidget* parent)
    : QWidget(parent),
      summary_(new QLabel(this)),
      status_(new QLabel(this)),
      table_(new QTableWidget(this)) {
  summary_->setWordWrap(true);
  status_->setWordWrap(true);
  status_->setStyleSheet(QStringLiteral("color: #555555"));
  table_->setColumnCount(kColumns);
  table_->setHorizontalHeaderLabels({tr("R-hat"), tr("bulk ESS"), tr("tail ESS"),
                                     tr("MCSE"), tr("mean"), tr("sd")});
  table_->horizontalHeaderItem(kRhat)->setToolTip(
      tr("Rank-normalised split R-hat (Vehtari et al. 2021); above %1 the chains have not "
         "mixed").arg(rhat_threshold_));
  table_->horizontalHeaderItem(kEssBulk)->setToolTip(
      tr("Effective sample size of the rank-normalised draws; below 100 per chain R-hat and "
         "the MCSE are not to be trusted"));
  table_->horizontalHeaderItem(kEssTail)->setToolTip(
      tr("Effective sample size of the 5% and 95% quantiles (the smaller)"));
  table_->horizontalHeaderItem(kMcse)->setToolTip(
      tr("Monte Carlo standard error of the posterior mean: sd / sqrt(ESS)"));
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(summary_);
  layout->addWidget(status_);
  layout->addWidget(table_, 1);
  Clear({});
}

void DiagnosticsTable::SetThresholds(double rhat, double ess_per_chain) {
  rhat_threshold_ = rhat;
  ess_per_chain_ = ess_per_chain;
}

void DiagnosticsTable::Clear(const QStringList& names) {
  SetDiagnostics(names, {}, 0, 0);
  summary_->setText(tr("No draws after burn-in yet."));
  status_->clear();
}

void DiagnosticsTable::SetDiagnostics(const QStringList& names,
                                      const std::vector<bps::ParameterDiagnostics>& parameters,
                                      int chains, int draws_per_chain, const QString& status) {
  names_ = names;
  parameters_ = parameters;
  table_->setRowCount(static_cast<int>(names.size()));
  table_->setVerticalHeaderLabels(names);
  rhat_warnings_ = 0;
  ess_warnings_ = 0;
  rhat_marked_.assign(static_cast<std::size_t>(names.size()), false);
  ess_marked_.assign(static_cast<std::size_t>(names.size()), false);
  const double ess_minimum = ess_per_chain_ * std::max(chains, 1);
  for (int k = 0; k < names.size(); ++k) {
    const bool known = k < static_cast<int>(parameters.size());
    const bps::ParameterDiagnostics d = known ? parameters[k] : bps::ParameterDiagnostics{};
    const double nan = std::nan("");
    const double values[kColumns] = {known ? d.rhat : nan,      known ? d.ess_bulk : nan,
                                     known ? d.ess_tail : nan,  known ? d.mcse_mean : nan,
                                     known ? d.mean : nan,      known ? d.sd : nan};
    // R-hat to 3 decimals (the threshold is 1.01), ESS whole, the rest 4 significant digits.
    const QString texts[kColumns] = {Figure(values[0], 'f', 3), Figure(values[1], 'f', 0),
                                     Figure(values[2], 'f', 0), Figure(values[3], 'g', 3),
                                     Figure(values[4], 'g', 4), Figure(values[5], 'g', 4)};
    const bool rhat_bad = known && std::isfinite(d.rhat) && d.rhat > rhat_threshold_;
    const bool ess_bad = known && std::isfinite(d.ess_bulk) && d.ess_bulk < ess_minimum;
    rhat_marked_[k] = rhat_bad;
    ess_marked_[k] = ess_bad;
    rhat_warnings_ += rhat_bad ? 1 : 0;
    ess_warnings_ += ess_bad ? 1 : 0;
    for (int column = 0; column < kColumns; ++column) {
      QTableWidgetItem* item = table_->item(k, column);
      if (item == nullptr) {
        item = new QTableWidgetItem();
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->setItem(k, column, item);
      }
      item->setText(texts[column]);
      const bool marked = (column == kRhat && rhat_bad) || (column == kEssBulk && ess_bad);
      item->setBackground(marked ? QBrush(kWarningBackground) : QBrush());
      item->setToolTip(column == kRhat && rhat_bad
                           ? tr("R-hat above %1: the chains disagree").arg(rhat_threshold_)
                       : column == kEssBulk && ess_bad
                           ? tr("fewer than %1 effective draws (%2 per chain)")
                                 .arg(ess_minimum)
                                 .arg(ess_per_chain_)
                           : QString());
    }
  }
  QStringList parts;
  QStringList about;
  about << (chains == 1 ? tr("1 chain of %1 draws after burn-in").arg(draws_per_chain)
                         : tr("%1 chains of %2 draws after burn-in each")
                               .arg(chains)
                               .arg(draws_per_chain));
  if (rhat_warnings_ > 0) {
    parts << (rhat_warnings_ == 1 ? tr("1 parameter with R-hat > %1").arg(rhat_threshold_)
                                  : tr("%1 parameters with R-hat > %2")
                                        .arg(rhat_warnings_)
                                        .arg(rhat_threshold_));
  }
  if (ess_warnings_ > 0) {
    parts << (ess_warnings_ == 1 ? tr("1 parameter with bulk ESS < %1").arg(ess_minimum)
                                 : tr("%1 parameters with bulk ESS < %2")
                                       .arg(ess_warnings_)
                                       .arg(ess_minimum));
  }
  if (rhat_warnings_ == 0 && ess_warnings_ == 0 && !parameters.empty()) {
    parts << tr("no warnings");
  }
  if (!status.isEmpty()) about << status;
  summary_->setText(parts.join(QStringLiteral("; ")));
  status_->setText(about.join(QStringLiteral("; ")));
  const bool warn = rhat_warnings_ > 0 || ess_warnings_ > 0;
  summary_->setStyleSheet(warn ? QStringLiteral("color: #b00000; font-weight: bold")
                               : QString());
}

QString DiagnosticsTable::ToCsv() const {
  QString csv = QStringLiteral(
      "parameter,rhat,ess_bulk,ess_tail,mcse_mean,mean,sd,rhat_warning,ess_warning\n");
  for (int k = 0; k < names_.size(); ++k) {
    const bool known = k < static_cast<int>(parameters_.size());
    const bps::ParameterDiagnostics d = known ? parameters_[k] : bps::ParameterDiagnostics{};
    const double nan = std::nan("");
    QStringList fields{names_[k]};
    for (double v : {known ? d.rhat : nan, known ? d.ess_bulk : nan, known ? d.ess_tail : nan,
                     known ? d.mcse_mean : nan, known ? d.mean : nan, known ? d.sd : nan}) {
      fields << CsvNumber(v);
    }
    fields << QString::number(rhat_marked_[k] ? 1 : 0) << QString::number(ess_marked_[k] ? 1 : 0);
    csv += fields.join(QLatin1Char(',')) + QLatin1Char('\n');
  }
  return csv;
}

}  // namespace bps::widgets
