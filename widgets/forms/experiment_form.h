#pragma once
/// The experiment form: every key of the experiment's JSON document (ExperimentToJson, every
/// default written out) as an editor, generated from the document and the option schema
/// (core/experiment/schema/option_schema.h), so that a new plant, policy, reward or algorithm type
/// appears here with no GUI work. A group with the top-level keys (name, description, groups,
/// horizon, gamma, kappa, seed), then one group per section (plant, policy, reward, algorithm)
/// with its "type" first.
///
/// Each edit re-assembles the document and runs ParseExperiment, the command line's check: a
/// valid document emits experimentChanged and validityChanged(true, ""); an invalid one marks
/// the editor the error names (a prefix match: "reward.Q[1][0]" marks reward.Q) and emits
/// validityChanged(false, message), the message naming the field, so that the window can
/// disable Start with the reason. Choosing another type rebuilds that section from the new
/// type's defaults (section_type_switch.h).

#include <QHash>
#include <QJsonObject>
#include <QMetaType>
#include <QString>
#include <QWidget>

#include "experiment/experiment.h"
#include "forms/editor_factory.h"

Q_DECLARE_METATYPE(bps::Experiment)

class QGroupBox;
class QVBoxLayout;

namespace bps::widgets {

class ExperimentForm : public QWidget {
  Q_OBJECT

 public:
  explicit ExperimentForm(QWidget* parent = nullptr);

  /// Shows `experiment` (a valid one: it comes from ParseExperiment or a preset) and emits
  /// experimentChanged(experiment) and validityChanged(true, "").
  void SetExperiment(const bps::Experiment& experiment);

  /// The last valid experiment the form held (the current one when is_valid()).
  const bps::Experiment& experiment() const { return experiment_; }
  bool is_valid() const { return valid_; }
  /// Why the form is invalid ("gamma: must be in (0, 1], got 1.5"); "" when valid.
  const QString& problem() const { return problem_; }
  /// The document as the editors hold it now (it may be invalid).
  QJsonObject document() const;
  /// The editor of a JSON key ("horizon", "plant.pole_length", "reward.Q"), or nullptr.
  OptionEditor* editor(const QString& path) const { return editors_.value(path); }
  /// The editor that an error field marks ("reward.Q[1][0]" -> reward.Q), or nullptr.
  OptionEditor* EditorFor(const QString& field) const;

 signals:
  void experimentChanged(const bps::Experiment& experiment);
  /// Emitted after every edit and every SetExperiment; `reason` is "" when valid.
  void validityChanged(bool valid, const QString& reason);

 private:
  void Rebuild(const QJsonObject& document);
  /// A FlagEditor was toggled: re-parse and rebuild the section (see the .cpp).
  void OnFlagToggled(OptionEditor* option);
  QGroupBox* BuildGroup(const QString& title, const QString& section, const QJsonObject& values,
                        const std::string& type);
  void OnEdited(OptionEditor* editor);
  void OnTypeChosen(const QString& section, const QString& type);
  void Revalidate();
  void Accept(const bps::Experiment& experiment);
  void Reject(const QString& message, OptionEditor* marked);
  /// The editors' document; false with *problem and *culprit when an editor holds no value.
  bool Assemble(QJsonObject* document, QString* problem, OptionEditor** culprit) const;

  QVBoxLayout* groups_layout_;
  QList<QGroupBox*> groups_;
  QHash<QString, OptionEditor*> editors_;
  EditorContext context_;
  bps::Experiment experiment_;
  QJsonObject shown_;  // the document the editors were built from
  bool valid_ = false;
  QString problem_;
};

}  // namespace bps::widgets
