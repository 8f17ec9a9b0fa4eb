#include "plots/chain_colors.h"

#include <array>
#include <cstdlib>

#include <QCoreApplication>

namespace bps::widgets {

QColor ChainColor(int chain) {
  // Blue, vermillion, bluish green, orange, reddish purple, sky blue, yellow, black.
  static constexpr std::array<QRgb, 8> kPalette = {0x0072B2, 0xD55E00, 0x009E73, 0xE69F00,
                                                   0xCC79A7, 0x56B4E9, 0xF0E442, 0x000000};
  return QColor(kPalette[static_cast<std::size_t>(std::abs(chain)) % kPalette.size()]);
}

QString ChainName(int chain) {
  if (chain == 0) return QCoreApplication::translate("ChainColors", "chain 1");
  return QString::number(chain + 1);
}

}  // namespace bps::widgets
