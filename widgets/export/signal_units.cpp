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

QString UnitColumnName(const QString& name) {
  QString unit = SignalUnit(name);
  if (unit.isEmpty()) return name;
  unit.replace(QStringLiteral("/"), QStringLiteral("_per_"))
      .replace(QStringLiteral("^"), QString());
  return name + u'_' + unit;
}

QString SignalLabel(const QString& name) {
  const QString unit = SignalUnit(name);
  return unit.isEmpty() ? name : name + QStringLiteral(" [") + unit + u']';
}

}  // namespace bps::widgets
