#include "plots/smc_stage_table.h"

#include <algorithm>
#include <cmath>

namespace bps::widgets {

int SmcStageTable::NewestComplete(int population) const {
  for (int s = size() - 1; s >= 0; --s) {
    if (rows[static_cast<std::size_t>(s)] >= population) return s;
  }
  return -1;
}

SmcStageTable ReadSmcStages(const std::vector<std::vector<double>>& values) {
  SmcStageTable table;
  if (values.size() < static_cast<std::size_t>(kSmcValueColumnCount)) return table;
  const std::vector<double>& stage = values[kSmcStage];
  for (std::size_t i = 0; i < stage.size(); ++i) {
    if (!std::isfinite(stage[i])) continue;  // a record without the column (NaN-padded)
    const int s = static_cast<int>(std::lround(stage[i]));
    if (table.size() > 0 && table.stage.back() == s) {
      ++table.rows.back();
      continue;
    }
    const auto at = [&](int column) {
      const std::vector<double>& v = values[static_cast<std::size_t>(column)];
      return i < v.size() ? v[i] : std::nan("");
    };
    table.stage.push_back(s);
    table.beta.push_back(at(kSmcBeta));
    table.ess.push_back(at(kSmcEss));
    table.acceptance.push_back(at(kSmcAcceptance));
    table.log_evidence.push_back(at(kSmcLogEvidence));
    table.first_row.push_back(static_cast<int>(i));
    table.rows.push_back(1);
  }
  return table;
}

std::vector<int> PickSmcStages(const SmcStageTable& table, int population, int count) {
  std::vector<int> complete;
  for (int s = 0; s < table.size(); ++s) {
    if (table.rows[static_cast<std::size_t>(s)] >= population) complete.push_back(s);
  }
  const int n = static_cast<int>(complete.size());
  if (n <= count || count <= 0) return count <= 0 ? std::vector<int>{} : complete;
  if (count == 1) return {complete.back()};
  std::vector<int> picked;
  for (int j = 0; j < count; ++j) {
    // Evenly spaced positions 0 .. n - 1, rounded; distinct since n > count.
    const auto position = static_cast<std::size_t>(std::lround(
        static_cast<double>(j) * (n - 1) / (count - 1)));
    picked.push_back(complete[position]);
  }
  picked.erase(std::unique(picked.begin(), picked.end()), picked.end());
  return picked;
}

}  // namespace bps::widgets
