#include "forms/section_type_switch.h"

#include <QJsonDocument>
#include <QStringList>

#include "experiment/schema/option_schema.h"
#include "experiment/presets/presets.h"
#include "forms/experiment_json.h"

namespace bps::widgets {

namespace {

// Keys sized by the plant's or the policy's dimensions, per section; "plant" and "policy" say
// which change makes them stale.
struct DimensionKeys {
  const char* changed;
  const char* section;
  QStringList keys;
};

const QList<DimensionKeys>& StaleKeys() {
  static const QList<DimensionKeys> keys = {
      {"plant", "reward", {"Q", "C", "state_weights", "action_weights", "box"}},
      {"plant", "policy", {"error_state", "rate_state"}},
      {"plant", "algorithm", {"proposal_cov", "prior_mean", "prior_cov", "initial_theta"}},
      {"policy", "algorithm", {"proposal_cov", "prior_mean", "prior_cov", "initial_theta"}},
  };
  return keys;
}

// `document` without the keys that a change of `changed` makes stale in the other sections.
QJsonObject WithoutStaleKeys(QJsonObject document, const QString& changed) {
  for (const DimensionKeys& stale : StaleKeys()) {
    if (changed != QLatin1String(stale.changed)) continue;
    const QString section = QLatin1String(stale.section);
    QJsonObject object = document.value(section).toObject();
    for (const QString& key : stale.keys) object.remove(key);
    document.insert(section, object);
  }
  return document;
}

// Parses `document` into `result`; true when valid, else the error is kept.
bool Try(const QJsonObject& document, TypeSwitch* result) {
  result->document = document;
  try {
    result->experiment = ParseExperimentObject(document);
    result->ok = true;
    result->error.clear();
    result->field.clear();
  } catch (const bps::ExperimentError& error) {
    result->ok = false;
    result->error = QString::fromStdString(error.what());
    result->field = QString::fromStdString(error.field());
  }
  return result->ok;
}

bool Parses(const QJsonObject& document) {
  TypeSwitch ignored;
  return Try(document, &ignored);
}

// Attempt 3 for one preset: its document with the user's values put back where they fit.
QJsonObject MergeIntoPreset(QJsonObject preset, const QJsonObject& user, const QString& section) {
  QJsonObject top = preset;
  for (auto it = user.begin(); it != user.end(); ++it) {
    if (!it.value().isObject()) top.insert(it.key(), it.value());
  }
  if (Parses(top)) preset = top;
  for (const std::string& name : bps::OptionSections()) {
    const QString other = QString::fromStdString(name);
    if (other == section || !user.contains(other)) continue;
    QJsonObject candidate = preset;
    candidate.insert(other, user.value(other));
    if (Parses(candidate)) {
      preset = candidate;
      continue;
    }
    candidate = WithoutStaleKeys(candidate, section);
    if (Parses(candidate)) preset = candidate;
  }
  return preset;
}

}  // namespace

TypeSwitch SwitchSectionType(const QJsonObject& document, const QString& section,
                             const QString& type) {
  TypeSwitch result;
  QJsonObject candidate = document;
  candidate.insert(section, QJsonObject{{QStringLiteral("type"), type}});
  if (Try(candidate, &result)) return result;
  const QJsonObject bare = candidate;
  const bool changes_dimensions = section == QLatin1String("plant") ||
                                  section == QLatin1String("policy");
  if (changes_dimensions) {
    candidate = WithoutStaleKeys(candidate, section);
    if (Try(candidate, &result)) return result;
  }
  TypeSwitch failed = result;
  bool have_template = false;
  for (const bps::PresetInfo& info : bps::ListPresets()) {
    const QJsonObject preset =
        QJsonDocument::fromJson(QByteArray::fromStdString(*bps::PresetJson(info.name))).object();
    const QJsonValue preset_section = preset.value(section);
    if (preset_section.toObject().value(QStringLiteral("type")).toString() != type) continue;
    // The preset's section as a template: every key of the type, to edit where it is wrong.
    candidate = bare;
    candidate.insert(section, preset_section);
    if (Try(candidate, &result)) return result;
    if (!have_template) {
      failed = result;
      have_template = true;
    }
    // Only a new plant may bring the preset's other sections: a new policy, reward or
    // algorithm never replaces the user's plant.
    if (section == QLatin1String("plant") &&
        Try(MergeIntoPreset(preset, document, section), &result)) {
      return result;
    }
  }
  return failed;
}

}  // namespace bps::widgets
