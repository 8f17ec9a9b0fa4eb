#pragma once
/// The pantograph's task-space PD policy in an experiment file (SPEC.md 3.2): "policy":
/// {"type": "task_space_pd", "sigma"}; theta = (kp_x, kp_y, kd_x, kd_y) on the plant's states
/// e_x, e_y, e_x_dot, e_y_dot, found by name; two actions; sigma in the action's unit (m/s^2
/// with computed torque, N with plain PD), default 2 as for every policy.

namespace bps {

class PolicyType;
const PolicyType& TaskSpacePdPolicyType();

struct TaskSpacePdPolicySpec {
  double sigma = 2.0;  ///< exploration noise sd on each task-space command, > 0
};

}  // namespace bps
