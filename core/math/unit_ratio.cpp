#include "math/unit_ratio.h"

#include <charconv>
#include <sstream>
#include <utility>
#include <vector>

namespace bps {
namespace {

// Symbols and their powers, in the order they first appear.
using Powers = std::vector<std::pair<std::string, int>>;

void Add(Powers* powers, const std::string& symbol, int power) {
  for (auto& [name, p] : *powers) {
    if (name == symbol) {
      p += power;
      return;
    }
  }
  powers->emplace_back(symbol, power);
}

// Adds the symbols of a space-separated product ("N m", "s^2", "1") times `sign`; false when a
// token does not parse (an empty symbol or a power that is not an integer).
bool AddProduct(const std::string& product, int sign, Powers* powers) {
  std::istringstream tokens(product);
  std::string token;
  while (tokens >> token) {
    if (token == "1") continue;
    int power = 1;
    const std::size_t caret = token.find('^');
    std::string symbol = token.substr(0, caret);
    if (caret != std::string::npos) {
      const char* first = token.data() + caret + 1;
      const char* last = token.data() + token.size();
      const auto [end, error] = std::from_chars(first, last, power);
      if (error != std::errc() || end != last) return false;
    }
    if (symbol.empty()) return false;
    Add(powers, symbol, sign * power);
  }
  return true;
}

// `unit` times `sign` into `powers`; a unit that does not parse is one opaque symbol.
void AddUnit(const std::string& unit, int sign, Powers* powers) {
  Powers parsed;
  const std::size_t slash = unit.find('/');
  bool ok = slash == std::string::npos || unit.find('/', slash + 1) == std::string::npos;
  if (ok) {
    ok = AddProduct(unit.substr(0, slash), 1, &parsed) &&
         (slash == std::string::npos || AddProduct(unit.substr(slash + 1), -1, &parsed));
  }
  if (!ok) {
    const bool compound = unit.find_first_of(" /") != std::string::npos;
    parsed = {{compound ? "(" + unit + ")" : unit, 1}};
  }
  for (const auto& [symbol, power] : parsed) Add(powers, symbol, sign * power);
}

std::string Product(const Powers& powers, int sign, int* count) {
  std::string text;
  *count = 0;
  for (const auto& [symbol, power] : powers) {
    if (power * sign <= 0) continue;
    if (!text.empty()) text += ' ';
    text += symbol;
    if (power * sign != 1) text += '^' + std::to_string(power * sign);
    ++*count;
  }
  return text;
}

}  // namespace

std::string UnitRatio(const std::string& numerator, const std::string& denominator) {
  Powers powers;
  AddUnit(numerator, 1, &powers);
  AddUnit(denominator, -1, &powers);
  int above = 0, below = 0;
  const std::string top = Product(powers, 1, &above);
  const std::string bottom = Product(powers, -1, &below);
  if (below == 0) return top;  // "" when everything cancelled
  return (above == 0 ? std::string("1") : top) + "/" +
         (below > 1 ? "(" + bottom + ")" : bottom);
}

}  // namespace bps
