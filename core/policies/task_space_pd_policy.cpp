#include "policies/task_space_pd_policy.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "math/unit_ratio.h"

namespace bps {
namespace {

[[noreturn]] void Reject(const std::string& problem) {
  throw std::invalid_argument("TaskSpacePdParameters: " + problem);
}

void Validate(const TaskSpacePdParameters& p) {
  if (p.state_dim < 1) Reject("state_dim must be >= 1, got " + std::to_string(p.state_dim));
  const char* names[4] = {"e_x", "e_y", "e_x_dot", "e_y_dot"};
  for (int k = 0; k < 4; ++k) {
    const int index = p.error_indices[k];
    if (index < 0 || index >= p.state_dim) {
      Reject(std::string("error_indices[") + std::to_string(k) + "] (" + names[k] +
             ") must be in [0, " + std::to_string(p.state_dim - 1) + "], got " +
             std::to_string(index));
    }
    for (int j = 0; j < k; ++j) {
      if (p.error_indices[j] == index) {
        Reject(std::string("error_indices: ") + names[j] + " and " + names[k] +
               " both read state " + std::to_string(index));
      }
    }
  }
  if (!(std::isfinite(p.sigma) && p.sigma > 0.0)) {
    std::ostringstream out;
    out << "sigma must be finite and > 0, got " << p.sigma;
    Reject(out.str());
  }
}

}  // namespace

TaskSpacePdPolicy::TaskSpacePdPolicy(const TaskSpacePdParameters& parameters)
    : parameters_(parameters) {
  Validate(parameters_);
}

std::vector<std::string> TaskSpacePdPolicy::parameter_names() const {
  return {"kp_x", "kp_y", "kd_x", "kd_y"};
}

std::vector<std::string> TaskSpacePdPolicy::parameter_units(
    const std::vector<std::string>& state_units,
    const std::vector<std::string>& action_units) const {
  const auto at = [](const std::vector<std::string>& units, int index) {
    return index >= 0 && index < static_cast<int>(units.size()) ? units[index] : std::string();
  };
  const std::array<int, 4>& i = parameters_.error_indices;
  std::vector<std::string> units(4);
  units[kKpX] = UnitRatio(at(action_units, 0), at(state_units, i[0]));
  units[kKpY] = UnitRatio(at(action_units, 1), at(state_units, i[1]));
  units[kKdX] = UnitRatio(at(action_units, 0), at(state_units, i[2]));
  units[kKdY] = UnitRatio(at(action_units, 1), at(state_units, i[3]));
  return units;
}

std::array<double, 4> TaskSpacePdPolicy::Error(const double* s) const {
  const std::array<int, 4>& i = parameters_.error_indices;
  return {s[i[0]], s[i[1]], s[i[2]], s[i[3]]};
}

std::array<double, 8> TaskSpacePdPolicy::ActionSensitivity(const double* s) const {
  const std::array<double, 4> e = Error(s);
  return {e[0], 0.0, e[2], 0.0,  // d a_x / d (kp_x, kp_y, kd_x, kd_y)
          0.0, e[1], 0.0, e[3]};  // d a_y / d (kp_x, kp_y, kd_x, kd_y)
}

void TaskSpacePdPolicy::Mean(const double* theta, const double* s, double* a_mean) const {
  const std::array<double, 4> e = Error(s);
  a_mean[0] = theta[kKpX] * e[0] + theta[kKdX] * e[2];
  a_mean[1] = theta[kKpY] * e[1] + theta[kKdY] * e[3];
}

void TaskSpacePdPolicy::MeanBatch(const double* theta, const double* s, int count,
                                  double* a_mean) const {
  const std::array<int, 4>& i = parameters_.error_indices;
  const double* e_x = s + i[0] * count;
  const double* e_y = s + i[1] * count;
  const double* e_x_dot = s + i[2] * count;
  const double* e_y_dot = s + i[3] * count;
  double* a_x = a_mean;
  double* a_y = a_mean + count;
  const double kp_x = theta[kKpX], kp_y = theta[kKpY], kd_x = theta[kKdX], kd_y = theta[kKdY];
  for (int p = 0; p < count; ++p) {
    a_x[p] = kp_x * e_x[p] + kd_x * e_x_dot[p];
    a_y[p] = kp_y * e_y[p] + kd_y * e_y_dot[p];
  }
}

void TaskSpacePdPolicy::SampleAction(const double* theta, const double* s, double* a, Rng& rng,
                                     bool noise_free) const {
  Mean(theta, s, a);
  if (noise_free) return;
  a[0] += parameters_.sigma * StandardNormal(rng);
  a[1] += parameters_.sigma * StandardNormal(rng);
}

void TaskSpacePdPolicy::AccumulateGradLogDensity(const double* theta, const double* s,
                                                 const double* a, double* grad) const {
  double mean[2];
  Mean(theta, s, mean);
  const double inverse_variance = 1.0 / (parameters_.sigma * parameters_.sigma);
  const double residual_x = (a[0] - mean[0]) * inverse_variance;
  const double residual_y = (a[1] - mean[1]) * inverse_variance;
  const std::array<double, 4> e = Error(s);
  grad[kKpX] += residual_x * e[0];
  grad[kKpY] += residual_y * e[1];
  grad[kKdX] += residual_x * e[2];
  grad[kKdY] += residual_y * e[3];
}

}  // namespace bps
