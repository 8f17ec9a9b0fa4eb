#include "duration_text.h"

#include <QObject>

namespace bps::workbench {

QString FormatDuration(double seconds) {
  if (seconds < 0) return QStringLiteral("?");
  const int total = static_cast<int>(seconds + 0.5);
  if (total < 60) return QObject::tr("%1 s").arg(total);
  if (total < 3600) return QObject::tr("%1 min %2 s").arg(total / 60).arg(total % 60);
  return QObject::tr("%1 h %2 min").arg(total / 3600).arg(total % 3600 / 60);
}

}  // namespace bps::workbench
