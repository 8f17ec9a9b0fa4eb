#include "time_response_csv.h"

#include <algorithm>
#include <string>
#include <vector>

#include "io/csv_writer.h"

namespace bps::cli {

void WriteTimeResponseCsv(std::FILE* file, const Trajectory& trajectory, const Plant& plant) {
  CsvWriter csv(file);
  const std::vector<std::string> state_names = plant.state_names();
  const std::vector<std::string> action_names = plant.action_names();
  const std::vector<SignalInfo> outputs = plant.OutputSignals();
  // A plant whose state carries its time (the pantograph's "t") gets no second "t" column.
  const bool time_is_state =
      std::find(state_names.begin(), state_names.end(), "t") != state_names.end();
  std::vector<std::string> header;
  if (!time_is_state) header.push_back("t");
  header.insert(header.end(), state_names.begin(), state_names.end());
  header.insert(header.end(), action_names.begin(), action_names.end());
  header.push_back("r");
  for (const SignalInfo& output : outputs) header.push_back(output.name);
  csv.Header(header);
  const int ds = trajectory.state_dim;
  const int da = trajectory.action_dim;
  std::vector<double> values(outputs.size());
  for (int i = 0; i < trajectory.steps(); ++i) {
    if (!time_is_state) csv.Double(i * trajectory.dt);  // step i + 1 starts at (step - 1) dt
    const double* s = &trajectory.states[i * ds];
    const double* a = &trajectory.actions[i * da];
    for (int k = 0; k < ds; ++k) csv.Double(s[k]);
    for (int j = 0; j < da; ++j) csv.Double(a[j]);
    csv.Double(trajectory.rewards[i]);
    if (!values.empty()) {
      plant.Outputs(s, a, values.data());
      for (double value : values) csv.Double(value);
    }
    csv.EndRow();
  }
}

}  // namespace bps::cli
