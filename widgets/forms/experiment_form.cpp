#include "forms/experiment_form.h"

#include <algorithm>

#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QScrollArea>
#include <QVBoxLayout>

#include "experiment/schema/option_schema.h"
#include "forms/experiment_json.h"
#include "forms/section_type_switch.h"

namespace bps::widgets {

namespace {

bool IsSection(const QString& key) {
  const std::vector<std::string>& sections = bps::OptionSections();
  return std::find(sections.begin(), sections.end(), key.toStdString()) != sections.end();
}

QString JoinPath(const QString& section, const QString& key) {
  return section.isEmpty() ? key : section + QLatin1Char('.') + key;
}

// The keys of `values` in the documented order (the schema's), unknown keys last by name.
QStringList OrderedKeys(const QJsonObject& values, const QString& section,
                        const std::string& type) {
  QStringList keys = values.keys();
  const auto order = [&](const QString& key) {
    return bps::DescribeOption(JoinPath(section, key).toStdString(), type).order;
  };
  std::stable_sort(keys.begin(), keys.end(), [&order](const QString& a, const QString& b) {
    return order(a) < order(b);
  });
  return keys;
}

EditorContext ContextOf(const bps::Experiment& experiment) {
  EditorContext context;
  const bps::ExperimentModel model(experiment);
  for (const std::string& state : model.plant().state_names()) {
    context.states << QString::fromStdString(state);
    context.state_units << QString::fromStdString(bps::StateUnit(experiment.plant.type(), state));
  }
  return context;
}

}  // namespace

ExperimentForm::ExperimentForm(QWidget* parent) : QWidget(parent) {
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* content = new QWidget(scroll);
  groups_layout_ = new QVBoxLayout(content);
  groups_layout_->addStretch(1);
  scroll->setWidget(content);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(scroll);
}

void ExperimentForm::SetExperiment(const bps::Experiment& experiment) {
  context_ = ContextOf(experiment);
  Rebuild(ExperimentToObject(experiment));
  Accept(experiment);
}

QJsonObject ExperimentForm::document() const {
  QJsonObject document;
  QString problem;
  OptionEditor* culprit = nullptr;
  return Assemble(&document, &problem, &culprit) ? document : shown_;
}

OptionEditor* ExperimentForm::EditorFor(const QString& field) const {
  OptionEditor* best = nullptr;
  for (auto it = editors_.begin(); it != editors_.end(); ++it) {
    const QString& path = it.key();
    const bool matches = field == path || field.startsWith(path + QLatin1Char('[')) ||
                         field.startsWith(path + QLatin1Char('.'));
    if (matches && (best == nullptr || path.size() > best->path().size())) best = it.value();
  }
  // A problem of a whole section ("algorithm: ...") marks its type.
  if (best == nullptr && IsSection(field)) best = editor(field + QStringLiteral(".type"));
  return best;
}

void ExperimentForm::Rebuild(const QJsonObject& document) {
  // deleteLater: the type combo that asked for the rebuild is still in its signal.
  for (QGroupBox* group : groups_) {
    group->hide();
    group->deleteLater();
  }
  groups_.clear();
  editors_.clear();
  shown_ = document;
  QJsonObject top;
  for (auto it = document.begin(); it != document.end(); ++it) {
    if (!it.value().isObject()) top.insert(it.key(), it.value());
  }
  groups_.append(BuildGroup(tr("Experiment"), QString(), top, ""));
  QStringList sections;
  for (const std::string& section : bps::OptionSections()) {
    sections << QString::fromStdString(section);
  }
  for (auto it = document.begin(); it != document.end(); ++it) {
    if (it.value().isObject() && !sections.contains(it.key())) sections << it.key();
  }
  for (const QString& section : sections) {
    if (!document.value(section).isObject()) continue;
    const QJsonObject values = document.value(section).toObject();
    const std::string type = values.value(QStringLiteral("type")).toString().toStdString();
    const bps::OptionInfo info = bps::DescribeOption(section.toStdString() + ".type");
    const QString title = info.known ? OptionLabel(info) : section;
    groups_.append(BuildGroup(title, section, values, type));
  }
  for (int i = 0; i < groups_.size(); ++i) groups_layout_->insertWidget(i, groups_[i]);
}

QGroupBox* ExperimentForm::BuildGroup(const QString& title, const QString& section,
                                      const QJsonObject& values, const std::string& type) {
  auto* group = new QGroupBox(title);
  auto* layout = new QFormLayout(group);
  layout->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  for (const QString& key : OrderedKeys(values, section, type)) {
    const QString path = JoinPath(section, key);
    const bps::OptionInfo info = bps::DescribeOption(path.toStdString(), type);
    OptionEditor* option = MakeOptionEditor(path, values.value(key), info, context_, group);
    auto* label = new QLabel(OptionLabel(info), group);
    label->setToolTip(option->toolTip());
    label->setBuddy(option);
    layout->addRow(label, option);
    editors_.insert(path, option);
    connect(option, &OptionEditor::edited, this, [this, option] { OnEdited(option); });
  }
  return group;
}

void ExperimentForm::OnEdited(OptionEditor* option) {
  const QString section = option->path().section(QLatin1Char('.'), 0, 0);
  if (IsSection(section) && option->path() == section + QStringLiteral(".type")) {
    QString problem;
    const std::optional<QJsonValue> type = option->Value(&problem);
    OnTypeChosen(section, type->toString());
    return;
  }
  if (qobject_cast<FlagEditor*>(option) != nullptr) {
    OnFlagToggled(option);
    return;
  }
  Revalidate();
}

void ExperimentForm::OnFlagToggled(OptionEditor* option) {
  QJsonObject document;
  QString problem;
  OptionEditor* culprit = nullptr;
  if (!Assemble(&document, &problem, &culprit)) {
    Reject(problem, culprit);
    return;
  }
  // Switched on, the keys it enables are absent and take their defaults; switched off, the
  // check names each key that needs the flag ("algorithm.pre_run: ... set \"adaptive\": true"):
  // drop it and try again. Either way the form is rebuilt from the written document, so the
  // dependent keys appear with their defaults or disappear.
  const QString section = option->path().section(QLatin1Char('.'), 0, 0);
  const QString flag = option->path().section(QLatin1Char('.'), 1);
  QJsonObject values = document.value(section).toObject();
  for (qsizetype attempt = 0; attempt <= values.size(); ++attempt) {
    try {
      SetExperiment(ParseExperimentObject(document));
      return;
    } catch (const bps::ExperimentError& error) {
      const QString field = QString::fromStdString(error.field());
      const QString key = field.section(QLatin1Char('.'), 1);
      if (field.section(QLatin1Char('.'), 0, 0) != section || key == flag ||
          !values.contains(key)) {
        Reject(QString::fromStdString(error.what()), EditorFor(field));
        return;
      }
      values.remove(key);
      document.insert(section, values);
    }
  }
  Revalidate();
}

void ExperimentForm::OnTypeChosen(const QString& section, const QString& type) {
  QJsonObject document;
  QString problem;
  OptionEditor* culprit = nullptr;
  // An editor without a value (half-typed text) gives way to the last document built.
  if (!Assemble(&document, &problem, &culprit)) document = shown_;
  const TypeSwitch result = SwitchSectionType(document, section, type);
  if (result.ok) {
    SetExperiment(result.experiment);
    return;
  }
  Rebuild(result.document);
  Reject(result.error, EditorFor(result.field));
}

bool ExperimentForm::Assemble(QJsonObject* document, QString* problem,
                              OptionEditor** culprit) const {
  QJsonObject top;
  QHash<QString, QJsonObject> sections;
  for (auto it = editors_.begin(); it != editors_.end(); ++it) {
    QString local;
    const std::optional<QJsonValue> value = it.value()->Value(&local);
    if (!value) {
      *problem = it.key() + QStringLiteral(": ") + local;
      *culprit = it.value();
      return false;
    }
    const QString section = it.key().section(QLatin1Char('.'), 0, 0);
    if (it.key().contains(QLatin1Char('.'))) {
      sections[section].insert(it.key().section(QLatin1Char('.'), 1), *value);
    } else {
      top.insert(it.key(), *value);
    }
  }
  for (auto it = sections.begin(); it != sections.end(); ++it) top.insert(it.key(), it.value());
  *document = top;
  return true;
}

void ExperimentForm::Revalidate() {
  QJsonObject document;
  QString problem;
  OptionEditor* culprit = nullptr;
  if (!Assemble(&document, &problem, &culprit)) {
    Reject(problem, culprit);
    return;
  }
  try {
    Accept(ParseExperimentObject(document));
  } catch (const bps::ExperimentError& error) {
    Reject(QString::fromStdString(error.what()),
           EditorFor(QString::fromStdString(error.field())));
  }
}

void ExperimentForm::Accept(const bps::Experiment& experiment) {
  experiment_ = experiment;
  valid_ = true;
  problem_.clear();
  for (OptionEditor* option : editors_) option->SetError(QString());
  emit experimentChanged(experiment_);
  emit validityChanged(true, QString());
}

void ExperimentForm::Reject(const QString& message, OptionEditor* marked) {
  valid_ = false;
  problem_ = message;
  for (OptionEditor* option : editors_) option->SetError(option == marked ? message : QString());
  emit validityChanged(false, message);
}

}  // namespace bps::widgets
