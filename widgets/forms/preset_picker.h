#pragma once
/// A combo box of the presets that ship with the program (bps::ListPresets()), each with its
/// one-line description as the item's tooltip and below the box. Choosing one loads it into
/// the attached form (and emits presetLoaded for the window's title, recent files, ...).

#include <QString>
#include <QWidget>

#include "experiment/experiment.h"

class QComboBox;
class QLabel;

namespace bps::widgets {

class ExperimentForm;

class PresetPicker : public QWidget {
  Q_OBJECT

 public:
  /// Lists the presets and selects the default one (without loading it).
  explicit PresetPicker(QWidget* parent = nullptr);

  /// The form that choosing a preset loads into; nullptr for none.
  void SetForm(ExperimentForm* form) { form_ = form; }
  /// Parses preset `name` and loads it (into the form, then presetLoaded); false for an
  /// unknown name. Presets are checked by the test suite, so a parse error is a bug: it throws.
  bool LoadPreset(const QString& name);
  QString current_name() const;
  QComboBox* combo_box() const { return combo_; }

 signals:
  void presetLoaded(const QString& name, const bps::Experiment& experiment);

 private:
  void ShowDescription();

  QComboBox* combo_;
  QLabel* description_;
  ExperimentForm* form_ = nullptr;
};

}  // namespace bps::widgets
