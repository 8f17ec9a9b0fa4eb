#include "adaptation_settings.h"

#include <cmath>
#include <exception>

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>

#include "forms/experiment_json.h"

namespace bps::workbench {
namespace {

// Depth-first: the section's own keys before those of its nested objects.
void Find(const QJsonObject& object, AdaptationSettings* settings, bool* found_pre_run,
          bool* found_target) {
  const QJsonValue pre_run = object.value(QStringLiteral("pre_run"));
  if (!*found_pre_run && pre_run.isDouble() && pre_run.toDouble() >= 0.0) {
    settings->pre_run = static_cast<int>(std::lround(pre_run.toDouble()));
    *found_pre_run = true;
  }
  const QJsonValue target = object.value(QStringLiteral("target_acceptance"));
  if (!*found_target && target.isDouble()) {
    settings->target_acceptance = target.toDouble();
    *found_target = true;
  }
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (it.value().isObject()) Find(it.value().toObject(), settings, found_pre_run, found_target);
  }
}

}  // namespace

AdaptationSettings ReadAdaptationSettings(const bps::Experiment& experiment) {
  AdaptationSettings settings;
  try {
    const QJsonObject document = bps::widgets::ExperimentToObject(experiment);
    bool found_pre_run = false;
    bool found_target = false;
    Find(document.value(QStringLiteral("algorithm")).toObject(), &settings, &found_pre_run,
         &found_target);
  } catch (const std::exception&) {
    return AdaptationSettings{};  // nothing to mark
  }
  return settings;
}

}  // namespace bps::workbench
