#include "export/signal_units.h"

#include <QRegularExpression>

namespace bps::widgets {
namespace {

QString BaseUnit(const QString& base) {
  static const QRegularExpression kJointAngle(QStringLiteral("^q[0-9]+$"));
  if (base == u"phi" || base.startsWith(u"phi_") || base == u"theta" ||
      base.startsWith(u"theta_") || kJointAngle.match(base).hasMatch()) {
    return QStringLiteral("rad");
  }
  if (base == u"p" || base == u"x" || base == u"y" || base.startsWith(u"e_")) {
    return QStringLiteral("m");
  }
  if (base == u"a") return QStringLiteral("N");
  if (base == u"t") return QStringLiteral("s");
  return QString();
}

}  // namespace

QString SignalUnit(const QString& name) {
  // "_ddot" first: it also ends in "dot".
  if (name.endsWith(u"_ddot")) {
    const QString unit = BaseUnit(name.chopped(5));
    return unit.isEmpty() ? unit : unit + QStringLiteral("/s^2");
  }
  if (name.endsWith(u"_dot")) {
    const QString unit = BaseUnit(name.chopped(4));
    return unit.isEmpty() ? unit : unit + QStringLiteral("/s");
  }
  return BaseUnit(name);
}

QString PlantSignalUnit(const bps::Plant& plant, const QString& name) {
  const std::string wanted = name.toStdString();
  for (const auto& infos : {plant.StateSignals(), plant.ActionSignals(), plant.OutputSignals()}) {
    for (const bps::SignalInfo& signal : infos) {
      if (signal.name == wanted) return QString::fromStdString(signal.unit);
    }
  }
  return QString();
}

QString UnitColumnName(const QString& name, const QString& unit) {
  if (unit.isEmpty()) return name;
  QString spelled = unit;
  spelled.replace(QStringLiteral("/"), QStringLiteral("_per_"))
      .replace(QStringLiteral("^"), QString())
      .replace(u' ', u'_');
  return name + u'_' + spelled;
}

QString SignalLabel(const QString& name, const QString& unit) {
  return unit.isEmpty() ? name : name + QStringLiteral(" [") + unit + u']';
}

QString UnitColumnName(const QString& name) { return UnitColumnName(name, SignalUnit(name)); }

QString SignalLabel(const QString& name) { return SignalLabel(name, SignalUnit(name)); }

}  // namespace bps::widgets
