#include "forms/preset_picker.h"

#include <QComboBox>
#include <QLabel>
#include <QVBoxLayout>

#include "experiment/presets/presets.h"
#include "forms/experiment_form.h"

namespace bps::widgets {

PresetPicker::PresetPicker(QWidget* parent)
    : QWidget(parent), combo_(new QComboBox(this)), description_(new QLabel(this)) {
  for (const bps::PresetInfo& preset : bps::ListPresets()) {
    const QString name = QString::fromStdString(preset.name);
    combo_->addItem(preset.is_default ? tr("%1 (default)").arg(name) : name, name);
    combo_->setItemData(combo_->count() - 1, QString::fromStdString(preset.description),
                        Qt::ToolTipRole);
  }
  combo_->setCurrentIndex(combo_->findData(QString::fromStdString(bps::DefaultPresetName())));
  combo_->setToolTip(tr("Load one of the experiments that ship with the program"));
  description_->setWordWrap(true);
  description_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(combo_);
  layout->addWidget(description_);
  ShowDescription();
  connect(combo_, &QComboBox::currentIndexChanged, this, &PresetPicker::ShowDescription);
  connect(combo_, &QComboBox::activated, this,
          [this](int index) { LoadPreset(combo_->itemData(index).toString()); });
}

QString PresetPicker::current_name() const { return combo_->currentData().toString(); }

void PresetPicker::ShowDescription() {
  description_->setText(combo_->currentData(Qt::ToolTipRole).toString());
}

bool PresetPicker::LoadPreset(const QString& name) {
  const std::optional<std::string> json = bps::PresetJson(name.toStdString());
  if (!json) return false;
  const bps::Experiment experiment = bps::ParseExperiment(*json);
  combo_->setCurrentIndex(combo_->findData(name));
  if (form_ != nullptr) form_->SetExperiment(experiment);
  emit presetLoaded(name, experiment);
  return true;
}

}  // namespace bps::widgets
