// The option schema (core/experiment/schema/option_schema.h) covers the experiment format: every key
// of every preset's complete document (ExperimentToJson writes every default) has an entry with
// a label, so a key added without metadata fails here instead of showing up unlabelled in the
// form; every type the reader accepts is described and reachable; the choices parse; paths
// inside options resolve to the option; the hints hold for the shipped presets.
#include <cmath>
#include <set>
#include <utility>
#include <vector>
#include <string>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

#include "experiment/experiment.h"
#include "experiment/schema/option_schema.h"
#include "experiment/presets/presets.h"
#include "experiment/types/registry.h"
#include "support/experiment_access.h"

// The typed-section accessors (PmmhOf, CartPoleOf, ...).
using namespace bps::testing;

namespace bps {
namespace {

QJsonObject ToObject(const std::string& text) {
  return QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
}

// The complete document of preset `name`, as the form shows it.
QJsonObject FullPreset(const std::string& name) {
  return ToObject(ExperimentToJson(ParseExperiment(*PresetJson(name))));
}

bool Parses(const QJsonObject& document, std::string* error) {
  try {
    ParseExperiment(QJsonDocument(document).toJson().toStdString());
    return true;
  } catch (const ExperimentError& e) {
    *error = e.what();
    return false;
  }
}

// Calls `visit(path, section_type, value)` for every key of a document, one level into the
// sections (deeper values, such as a box's states, belong to their option).
template <typename Visit>
void ForEachOption(const QJsonObject& document, Visit visit) {
  for (auto it = document.begin(); it != document.end(); ++it) {
    if (!it.value().isObject()) {
      visit(it.key().toStdString(), std::string(), it.value());
      continue;
    }
    const QJsonObject section = it.value().toObject();
    const std::string type = section.value("type").toString().toStdString();
    for (auto key = section.begin(); key != section.end(); ++key) {
      visit(it.key().toStdString() + "." + key.key().toStdString(), type, key.value());
    }
  }
}

std::vector<std::string> CoreTypes(const std::string& section) {
  if (section == "plant") return internal::NamesOf(internal::PlantTypes());
  if (section == "policy") return internal::NamesOf(internal::PolicyTypes());
  if (section == "reward") return internal::NamesOf(internal::RewardTypes());
  return internal::NamesOf(internal::AlgorithmTypes());
}

}  // namespace

class OptionSchemaTest : public QObject {
  Q_OBJECT

 private slots:
  void EveryPresetKeyHasALabelledEntry() {
    std::set<std::string> missing;
    int checked = 0;
    for (const PresetInfo& preset : ListPresets()) {
      ForEachOption(FullPreset(preset.name),
                    [&](const std::string& path, const std::string& type, const QJsonValue&) {
                      const OptionInfo info = DescribeOption(path, type);
                      ++checked;
                      if (!info.known || info.label.empty() || info.tooltip.empty()) {
                        missing.insert(path + " (" + type + ", preset " + preset.name + ")");
                      }
                    });
    }
    std::string list;
    for (const std::string& path : missing) list += "\n  " + path;
    QVERIFY2(missing.empty(), ("keys without a schema entry:" + list).c_str());
    // 23+ presets of 30-40 keys each: the walk really visited the documents.
    QVERIFY(checked > 20 * 30);
  }

  void EveryReaderTypeIsDescribedAndOffered() {
    for (const std::string& section : OptionSections()) {
      const std::vector<TypeInfo> offered = SectionTypes(section);
      std::set<std::string> offered_names;
      for (const TypeInfo& type : offered) offered_names.insert(type.name);
      const std::vector<std::string>& core = CoreTypes(section);
      QCOMPARE(offered_names, std::set<std::string>(core.begin(), core.end()));
      std::set<std::string> described;
      for (const TypeInfo& type : DescribedTypes(section)) described.insert(type.name);
      for (const std::string& name : core) {
        QVERIFY2(described.count(name) == 1, (section + " type without an entry: " + name).c_str());
      }
      // The type key's choices are the offered types, in the same order.
      const OptionInfo type_info = DescribeOption(section + ".type");
      QCOMPARE(type_info.kind, OptionEditorKind::kChoice);
      QCOMPARE(type_info.choices.size(), offered.size());
      for (std::size_t i = 0; i < offered.size(); ++i) {
        QCOMPARE(type_info.choices[i], offered[i].name);
      }
    }
    // Described ahead of the reader: the pantograph plant, its policy and adaptive PD.
    const auto has = [](const std::string& section, const std::string& name) {
      for (const TypeInfo& type : DescribedTypes(section)) {
        if (type.name == name) return true;
      }
      return false;
    };
    QVERIFY(has("plant", "pantograph"));
    QVERIFY(has("policy", "task_space_pd"));
    QVERIFY(has("algorithm", "adaptive_pd"));
  }

  // Each offered type can be chosen: with only its "type" key in the default preset (the
  // reader fills the defaults), or, for a type without defaults, as some preset uses it.
  void EveryOfferedTypeParses() {
    const QJsonObject base = FullPreset(DefaultPresetName());
    for (const std::string& section : OptionSections()) {
      for (const TypeInfo& type : SectionTypes(section)) {
        QJsonObject document = base;
        document.insert(QString::fromStdString(section),
                        QJsonObject{{"type", QString::fromStdString(type.name)}});
        std::string error;
        bool reachable = Parses(document, &error);
        for (const PresetInfo& preset : ListPresets()) {
          if (reachable) break;
          const QJsonObject full = FullPreset(preset.name);
          reachable = full.value(QString::fromStdString(section)).toObject().value("type") ==
                      QString::fromStdString(type.name);
        }
        QVERIFY2(reachable, (section + " type " + type.name + " has no defaults (" + error +
                             ") and no preset uses it: the form cannot offer it")
                                .c_str());
      }
    }
  }

  // The pantograph's document as ExperimentToJson writes it, with each algorithm family:
  // every key is described too.
  void PantographKeysAreDescribed() {
    for (const std::string preset :
         {"pantograph-5p3-pmmh", "pantograph-5p3-enac", "pantograph-5p3-adaptive-pd"}) {
      const std::string algorithm = preset;
      const Experiment experiment = ParseExperiment(*PresetJson(preset));
      std::set<std::string> missing;
      int checked = 0;
      ForEachOption(ToObject(ExperimentToJson(experiment)),
                    [&](const std::string& path, const std::string& type, const QJsonValue&) {
                      ++checked;
                      const OptionInfo info = DescribeOption(path, type);
                      if (!info.known || info.label.empty()) missing.insert(path);
                    });
      std::string list;
      for (const std::string& path : missing) list += " " + path;
      QVERIFY2(missing.empty(), (algorithm + ": keys without a schema entry:" + list).c_str());
      QVERIFY(checked > 30);  // the pantograph alone has 30 plant keys
    }
    QCOMPARE(DescribeOption("plant.control_law", "pantograph").choices.size(), std::size_t{2});
    QCOMPARE(StateUnit("pantograph", "e_x_dot"), std::string("m/s"));
  }

  void EnumerationChoicesParse() {
    const QJsonObject pmmh = FullPreset(DefaultPresetName());
    const OptionInfo resampling = DescribeOption("algorithm.resampling", "pmmh");
    QCOMPARE(resampling.choices.size(), std::size_t{4});
    for (const std::string& choice : resampling.choices) {
      QJsonObject document = pmmh;
      QJsonObject algorithm = document.value("algorithm").toObject();
      algorithm.insert("resampling", QString::fromStdString(choice));
      document.insert("algorithm", algorithm);
      std::string error;
      QVERIFY2(Parses(document, &error), error.c_str());
    }
    const QJsonObject gradient = FullPreset("cartpole-quadratic-enac");
    const OptionInfo baseline = DescribeOption("algorithm.baseline", "enac");
    QVERIFY(!baseline.choices.empty());
    for (const std::string& choice : baseline.choices) {
      QJsonObject document = gradient;
      QJsonObject algorithm = document.value("algorithm").toObject();
      algorithm.insert("baseline", QString::fromStdString(choice));
      document.insert("algorithm", algorithm);
      std::string error;
      QVERIFY2(Parses(document, &error), error.c_str());
    }
  }

  void PathsInsideAnOptionResolveToIt() {
    QCOMPARE(OptionPathOf("reward.Q[1][0]"), std::string("reward.Q"));
    QCOMPARE(OptionPathOf("reward.box.phi[0]"), std::string("reward.box"));
    QCOMPARE(OptionPathOf("reward.box.phi"), std::string("reward.box"));
    QCOMPARE(OptionPathOf("groups[2]"), std::string("groups"));
    QCOMPARE(OptionPathOf("horizon"), std::string("horizon"));
    QCOMPARE(OptionPathOf("algorithm"), std::string("algorithm"));
    QCOMPARE(DescribeOption("reward.Q[1][0]", "quadratic").label, std::string("Q"));
    QVERIFY(DescribeOption("reward.Q", "quadratic").symmetric);
    const OptionInfo pole = DescribeOption("plant.pole_length", "cart_pole");
    QCOMPARE(pole.unit, std::string("m"));
    QVERIFY(pole.tooltip.find("table 5.2") != std::string::npos);
    QVERIFY(DescribeOption("algorithm.proposal_cov", "pmmh").tooltip.find("Sigma_q") !=
            std::string::npos);
  }

  void TypeSpecificEntriesWinAndUnknownPathsAreGeneric() {
    // The absolute reward's failure default is -1000 (thesis 5.1), the quadratic's -1e8.
    QVERIFY(DescribeOption("reward.failure", "absolute").tooltip.find("-1000") !=
            std::string::npos);
    QVERIFY(DescribeOption("reward.failure", "quadratic").tooltip.find("-1e8") !=
            std::string::npos);
    QVERIFY(DescribeOption("plant.dt", "linear_gaussian").tooltip !=
            DescribeOption("plant.dt", "cart_pole").tooltip);
    const OptionInfo unknown = DescribeOption("plant.mystery_knob", "cart_pole");
    QVERIFY(!unknown.known);
    QCOMPARE(unknown.label, std::string("mystery_knob"));
    QCOMPARE(unknown.kind, OptionEditorKind::kAuto);
    QCOMPARE(DescribeOption("top_level_unknown").label, std::string("top_level_unknown"));
    // The documented order: the type first in every section, horizon before the seed.
    QVERIFY(DescribeOption("plant.type").order < DescribeOption("plant.pole_mass").order);
    QVERIFY(DescribeOption("horizon").order < DescribeOption("seed").order);
    QCOMPARE(StateUnit("cart_pole", "phi_dot"), std::string("rad/s"));
    QCOMPARE(StateUnit("linear_gaussian", "s1"), std::string());
    // The values the table kept before StateUnit asked the plants.
    const std::vector<std::pair<std::string, std::string>> cart_pole = {
        {"phi", "rad"}, {"phi_dot", "rad/s"}, {"p", "m"}, {"p_dot", "m/s"}};
    for (const auto& [state, unit] : cart_pole) QCOMPARE(StateUnit("cart_pole", state), unit);
    const std::vector<std::pair<std::string, std::string>> pantograph = {
        {"e_x", "m"},      {"e_y", "m"},      {"e_x_dot", "m/s"}, {"e_y_dot", "m/s"},
        {"q1", "rad"},     {"q2", "rad"},     {"q1_dot", "rad/s"}, {"q2_dot", "rad/s"},
        {"t", "s"}};
    for (const auto& [state, unit] : pantograph) QCOMPARE(StateUnit("pantograph", state), unit);
    QCOMPARE(StateUnit("cart_pole", "e_x"), std::string());
    QCOMPARE(StateUnit("pantograph", "phi"), std::string());
    QCOMPARE(StateUnit("no_such_plant", "phi"), std::string());
  }

  // The hints describe the values the thesis' presets use, so none of them lies outside.
  void PresetValuesLieWithinTheHints() {
    int bounded = 0;
    for (const PresetInfo& preset : ListPresets()) {
      ForEachOption(FullPreset(preset.name), [&](const std::string& path, const std::string& type,
                                                 const QJsonValue& value) {
        if (!value.isDouble()) return;
        const OptionInfo info = DescribeOption(path, type);
        const double x = value.toDouble();
        if (!std::isnan(info.minimum)) {
          ++bounded;
          QVERIFY2(x >= info.minimum, (preset.name + ": " + path).c_str());
        }
        if (!std::isnan(info.maximum)) QVERIFY2(x <= info.maximum, (preset.name + ": " + path).c_str());
      });
    }
    QVERIFY(bounded > 0);
  }
};

}  // namespace bps

QTEST_GUILESS_MAIN(bps::OptionSchemaTest)
#include "option_schema_test.moc"
