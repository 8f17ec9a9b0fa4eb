// What each plant says about itself (core/rollout/plant.h): units with one entry per state and
// action, its task (reported signals, success and region bounds, tracking), its deterministic
// test-run start, and the pantograph's output signals against its kinematics and torques.

#include <QTest>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "plants/cart_pole.h"
#include "plants/linear_gaussian.h"
#include "plants/pantograph/five_bar_kinematics.h"
#include "plants/pantograph/pantograph.h"
#include "rollout/plant.h"
#include "rollout/random.h"

namespace bps {
namespace {

LinearGaussianPlant TwoStatePlant() {
  LinearGaussianParameters p;
  p.A = Eigen::Matrix2d::Identity();
  p.B = Eigen::Vector2d(0.0, 1.0);
  p.W = 0.01 * Eigen::Matrix2d::Identity();
  p.m0 = Eigen::Vector2d(1.0, -1.0);
  p.S0 = 0.25 * Eigen::Matrix2d::Identity();
  return LinearGaussianPlant(p);
}

// One unit per state and action, and the signals pair names with units in order.
void CheckUnitShape(const Plant& plant) {
  QCOMPARE(static_cast<int>(plant.state_units().size()), plant.state_dim());
  QCOMPARE(static_cast<int>(plant.action_units().size()), plant.action_dim());
  const std::vector<SignalInfo> states = plant.StateSignals();
  const std::vector<SignalInfo> actions = plant.ActionSignals();
  QCOMPARE(static_cast<int>(states.size()), plant.state_dim());
  QCOMPARE(static_cast<int>(actions.size()), plant.action_dim());
  for (int k = 0; k < plant.state_dim(); ++k) {
    QCOMPARE(states[k].name, plant.state_names()[k]);
    QCOMPARE(states[k].unit, plant.state_units()[k]);
  }
  for (int j = 0; j < plant.action_dim(); ++j) {
    QCOMPARE(actions[j].name, plant.action_names()[j]);
    QCOMPARE(actions[j].unit, plant.action_units()[j]);
  }
}

// Every name the task refers to is one of the plant's states or actions; bounds index states.
void CheckTaskRefersToThePlant(const Plant& plant) {
  std::vector<std::string> names = plant.state_names();
  for (const std::string& name : plant.action_names()) names.push_back(name);
  const PlantTask task = plant.task();
  for (const auto* list : {&task.reported_signals, &task.combined_signals}) {
    for (const std::string& name : *list) {
      QVERIFY2(std::find(names.begin(), names.end(), name) != names.end(), name.c_str());
    }
  }
  // What a time response shows at first may also name the plant's outputs (the pantograph's
  // motor torques), never the time itself.
  std::vector<std::string> shown_at_first = names;
  for (const SignalInfo& output : plant.OutputSignals()) shown_at_first.push_back(output.name);
  for (const std::string& name : task.time_response_signals) {
    QVERIFY2(std::find(shown_at_first.begin(), shown_at_first.end(), name) !=
                 shown_at_first.end(),
             name.c_str());
    QVERIFY(name != "t");
  }
  for (const auto* bounds : {&task.success_bounds, &task.region_bounds}) {
    for (const StateBound& bound : *bounds) {
      QVERIFY(bound.state >= 0 && bound.state < plant.state_dim());
      QVERIFY(bound.bound > 0.0);
    }
  }
}

}  // namespace

class PlantDescriptionTest : public QObject {
  Q_OBJECT

 private slots:
  void cartPoleUnits();
  void cartPoleTask();
  void cartPoleTestRunStart();
  void linearGaussianHasNoUnitsAndTheDefaultTask();
  void pantographUnits();
  void pantographTask();
  void pantographOutputsAgreeWithItsKinematics();
  void keepsBoundsBreaksOnNaNAndExcess();
};

void PlantDescriptionTest::cartPoleUnits() {
  const CartPole plant;
  CheckUnitShape(plant);
  QCOMPARE(plant.state_units(), (std::vector<std::string>{"rad", "rad/s", "m", "m/s"}));
  QCOMPARE(plant.action_units(), (std::vector<std::string>{"N"}));
  QVERIFY(plant.OutputSignals().empty());
}

void PlantDescriptionTest::cartPoleTask() {
  const CartPole plant;
  CheckTaskRefersToThePlant(plant);
  const PlantTask task = plant.task();
  // Table 5.3 and the values metrics/test_run.cpp and bps simulate used before the move, bit
  // for bit (the two spellings of 12 deg differ in the last bit).
  QCOMPARE(task.reported_signals, (std::vector<std::string>{"phi", "p", "a"}));
  QCOMPARE(task.time_response_signals, task.reported_signals);
  QCOMPARE(task.combined_signals, (std::vector<std::string>{"phi", "p", "a"}));
  QCOMPARE(task.success_bounds.size(), std::size_t{1});
  QCOMPARE(task.success_bounds[0].state, static_cast<int>(CartPole::kPhi));
  QCOMPARE(task.success_bounds[0].bound, 12.0 * (3.14159265358979323846 / 180.0));
  QCOMPARE(task.region_bounds.size(), std::size_t{2});
  QCOMPARE(task.region_bounds[0].state, static_cast<int>(CartPole::kPhi));
  QCOMPARE(task.region_bounds[0].bound, 12.0 * 3.14159265358979323846 / 180.0);
  QCOMPARE(task.region_bounds[1].state, static_cast<int>(CartPole::kP));
  QCOMPARE(task.region_bounds[1].bound, 1.5);
  QCOMPARE(task.region_text, std::string("|phi| <= 12 deg and |p| <= 1.5 m"));
  QVERIFY(!task.tracking);
}

void PlantDescriptionTest::cartPoleTestRunStart() {
  const CartPole plant;
  double s[4] = {1.0, 2.0, 3.0, 4.0};
  plant.TestRunInitialState(s);
  // 'bps compare' documents this start as 0.17453292519943295,0,0,0 (phi = 10 deg).
  QCOMPARE(s[CartPole::kPhi], 0.17453292519943295);
  QCOMPARE(s[CartPole::kPhiDot], 0.0);
  QCOMPARE(s[CartPole::kP], 0.0);
  QCOMPARE(s[CartPole::kPDot], 0.0);
}

void PlantDescriptionTest::linearGaussianHasNoUnitsAndTheDefaultTask() {
  const LinearGaussianPlant plant = TwoStatePlant();
  CheckUnitShape(plant);
  for (const std::string& unit : plant.state_units()) QVERIFY(unit.empty());
  for (const std::string& unit : plant.action_units()) QVERIFY(unit.empty());
  const PlantTask task = plant.task();
  QVERIFY(task.reported_signals.empty());  // every state and action
  QVERIFY(task.success_bounds.empty());
  QVERIFY(task.region_bounds.empty());
  QVERIFY(task.combined_signals.empty());
  QVERIFY(!task.tracking);
  // The default start: one draw from eta with the fixed seed, the same every time.
  double expected[2], first[2], second[2];
  Rng rng(Plant::kTestRunStateSeed);
  plant.SampleInitialState(expected, rng);
  plant.TestRunInitialState(first);
  plant.TestRunInitialState(second);
  for (int k = 0; k < 2; ++k) {
    QCOMPARE(first[k], expected[k]);
    QCOMPARE(second[k], expected[k]);
  }
}

void PlantDescriptionTest::pantographUnits() {
  PantographParameters parameters;
  const PantographPlant computed_torque(parameters);
  CheckUnitShape(computed_torque);
  QCOMPARE(computed_torque.state_units(),
           (std::vector<std::string>{"m", "m", "m/s", "m/s", "rad", "rad", "rad/s", "rad/s",
                                     "s"}));
  QCOMPARE(computed_torque.action_units(), (std::vector<std::string>{"m/s^2", "m/s^2"}));
  parameters.control_law = PantographControlLaw::kPlainPd;
  const PantographPlant plain_pd(parameters);
  CheckUnitShape(plain_pd);
  QCOMPARE(plain_pd.action_units(), (std::vector<std::string>{"N", "N"}));
  const std::vector<SignalInfo> outputs = plain_pd.OutputSignals();
  QCOMPARE(static_cast<int>(outputs.size()), static_cast<int>(PantographPlant::kOutputDim));
  const std::vector<std::string> names{"tau1", "tau2", "x", "y", "x_ref", "y_ref"};
  const std::vector<std::string> units{"N m", "N m", "m", "m", "m", "m"};
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    QCOMPARE(outputs[i].name, names[i]);
    QCOMPARE(outputs[i].unit, units[i]);
  }
}

void PlantDescriptionTest::pantographTask() {
  const PantographPlant plant;
  CheckTaskRefersToThePlant(plant);
  const PlantTask task = plant.task();
  QCOMPARE(task.reported_signals, (std::vector<std::string>{"e_x", "e_y"}));
  // Thesis Fig. 6.5: the errors and the motor torques (outputs); the IAE stays on the errors.
  QCOMPARE(task.time_response_signals, (std::vector<std::string>{"e_x", "e_y", "tau1", "tau2"}));
  QVERIFY(task.success_bounds.empty());  // the whole horizon without a failure
  QVERIFY(task.region_bounds.empty());
  QVERIFY(task.combined_signals.empty());
  QVERIFY(task.tracking.has_value());
  QCOMPARE(plant.state_names()[task.tracking->error_x], std::string("e_x"));
  QCOMPARE(plant.state_names()[task.tracking->error_y], std::string("e_y"));
  const std::vector<SignalInfo> outputs = plant.OutputSignals();
  QCOMPARE(outputs[task.tracking->x].name, std::string("x"));
  QCOMPARE(outputs[task.tracking->y].name, std::string("y"));
  QCOMPARE(outputs[task.tracking->x_ref].name, std::string("x_ref"));
  QCOMPARE(outputs[task.tracking->y_ref].name, std::string("y_ref"));
  // The test run starts at home: SampleInitialState, which draws nothing.
  double home[PantographPlant::kStateDim], start[PantographPlant::kStateDim];
  Rng rng(12345);
  plant.SampleInitialState(home, rng);
  plant.TestRunInitialState(start);
  for (int k = 0; k < PantographPlant::kStateDim; ++k) QCOMPARE(start[k], home[k]);
}

void PlantDescriptionTest::pantographOutputsAgreeWithItsKinematics() {
  for (const PantographControlLaw law :
       {PantographControlLaw::kComputedTorque, PantographControlLaw::kPlainPd}) {
    PantographParameters parameters;
    parameters.control_law = law;
    const PantographPlant plant(parameters);
    const PlanarTracking tracking = *plant.task().tracking;
    Rng rng(7);
    for (int trial = 0; trial < 50; ++trial) {
      // Joint states about home, a time on and off the radius ramp, any action.
      const double q1 = plant.HomeAngles().x() + 0.3 * (2.0 * Uniform01(rng) - 1.0);
      const double q2 = plant.HomeAngles().y() + 0.3 * (2.0 * Uniform01(rng) - 1.0);
      const double t = 3.0 * Uniform01(rng);
      double s[PantographPlant::kStateDim];
      plant.MakeState(q1, q2, 2.0 * Uniform01(rng) - 1.0, 2.0 * Uniform01(rng) - 1.0, t, s);
      const double a[2] = {50.0 * (2.0 * Uniform01(rng) - 1.0),
                           50.0 * (2.0 * Uniform01(rng) - 1.0)};
      double out[PantographPlant::kOutputDim];
      plant.Outputs(s, a, out);
      // The path is forward kinematics of the joint angles (the default geometry is a
      // parallelogram, whose closed form the plant uses: agreement to rounding, 1e-12 m).
      Eigen::Vector2d x;
      QVERIFY(FiveBarForwardKinematics(parameters.geometry, q1, q2, &x));
      QVERIFY(std::abs(out[tracking.x] - x.x()) < 1e-12);
      QVERIFY(std::abs(out[tracking.y] - x.y()) < 1e-12);
      // Reference minus path is the error state (the same arithmetic: exact).
      QCOMPARE(out[tracking.x_ref] - out[tracking.x], s[tracking.error_x]);
      QCOMPARE(out[tracking.y_ref] - out[tracking.y], s[tracking.error_y]);
      // The reference and the torques are the plant's own, bit for bit.
      const Eigen::Vector2d reference = plant.Reference(t).position;
      QCOMPARE(out[tracking.x_ref], reference.x());
      QCOMPARE(out[tracking.y_ref], reference.y());
      const Eigen::Vector2d tau = plant.JointTorque(s, a);
      QCOMPARE(out[PantographPlant::kTau1], tau.x());
      QCOMPARE(out[PantographPlant::kTau2], tau.y());
      QVERIFY(std::abs(tau.x()) <= parameters.torque_limit);
      QVERIFY(std::abs(tau.y()) <= parameters.torque_limit);
    }
  }
}

void PlantDescriptionTest::keepsBoundsBreaksOnNaNAndExcess() {
  const std::vector<StateBound> bounds{{0, 1.0}, {1, 2.0}};
  const double inside[] = {1.0, -2.0, -1.0, 2.0};  // two steps of two states, on the bounds
  QVERIFY(KeepsBounds(bounds, inside, 2, 2));
  const double outside[] = {1.0, -2.0, -1.0, 2.0000001};
  QVERIFY(!KeepsBounds(bounds, outside, 2, 2));
  const double nan[] = {1.0, -2.0, std::nan(""), 0.0};
  QVERIFY(!KeepsBounds(bounds, nan, 2, 2));
  QVERIFY(KeepsBounds({}, nan, 2, 2));  // no bounds: nothing to break
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::PlantDescriptionTest)
#include "plant_description_test.moc"
