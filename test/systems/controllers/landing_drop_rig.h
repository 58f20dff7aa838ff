#pragma once

// The drop-test rig shared by drop_test.cc and drop_slow_test.cc.
//
// Diagram: the plant's `state` and the ContactDetector's `contact` (from the plant's
// `contact_forces`, threshold 8 N) feed the LandingQpController at 1 kHz, whose `tau` goes
// straight to the plant's motors, as in the paper (the landing controller's torque is the motor
// command; a 10 kHz JointPdController with zero gains in between would only re-sample it).
// The swing posture `q_des` is a constant: the drop's initial (pre-landing) pose. The detector's
// posing time is 0: the landing controller is in charge from the start.
//
// A monitor, called after every 1 ms step, records touchdown, per-foot first contact, crashes
// (`body_contact`), the height and tilt errors, and checks the commanded forces of every tick
// against the QP's constraints (pyramid, normal bounds; zero on feet out of contact).

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/core/diagram_builder.h"
#include "framework/math/so3.h"
#include "framework/primitives/constant_vector_source.h"
#include "framework/simulator/simulator.h"
#include "models/a1/a1_parameters.h"
#include "systems/controllers/contact_detector.h"
#include "systems/controllers/landing_qp_controller.h"
#include "systems/plant/a1_plant.h"

namespace caper::drop_test {

inline const std::vector<std::string> kFeet{"FR_foot", "FL_foot", "RR_foot", "RL_foot"};

struct DropResult {
  double touchdown = -1.0;           // first time any foot force is at least 8 N
  std::vector<double> contact_time;  // per foot, first time in contact
  double height_error = 1e9;         // |z − commanded| at the end (1 s after touchdown)
  double tilt_deg = 1e9;             // angle between the trunk's z axis and the world's
  double max_height_error_standing = 0.0;
  double max_tilt_standing_deg = 0.0;
  double max_horizontal_error = 0.0;
  bool body_contact = false;
  int constraint_violations = 0;  // ticks at which some commanded force broke the QP's constraints
  int swing_force_ticks = 0;      // ticks at which a foot out of contact got a force
  double qp_failures = 0.0;
};

class DropRig {
 public:
  DropRig(const Eigen::VectorXd& q0, const Eigen::VectorXd& q_des) {
    DiagramBuilder builder("drop");
    plant_ = builder.AddNamedSystem("plant", MakeA1Plant());
    const a1::A1Parameters a1;
    detector_ = builder.AddNamedSystem(
        "detector", std::make_unique<ContactDetector>(4, a1.contact_force_threshold));
    landing_ = builder.AddNamedSystem(
        "landing", std::make_unique<LandingQpController>(plant_->model(), kFeet));
    auto* posing = builder.AddNamedSystem(
        "posing_time", std::make_unique<ConstantVectorSource>(Eigen::VectorXd::Zero(1)));
    auto* posture = builder.AddNamedSystem("q_des", std::make_unique<ConstantVectorSource>(q_des));
    builder.Connect(plant_->GetOutputPort("contact_forces"),
                    detector_->GetInputPort("contact_forces"));
    builder.Connect(posing->get_output_port(0), detector_->GetInputPort("posing_time"));
    builder.Connect(plant_->GetOutputPort("state"), landing_->GetInputPort("state"));
    builder.Connect(detector_->GetOutputPort("contact"), landing_->GetInputPort("contact"));
    builder.Connect(posture->get_output_port(0), landing_->GetInputPort("q_des"));
    builder.Connect(landing_->GetOutputPort("tau"), plant_->GetInputPort("tau"));
    diagram_ = builder.Build();
    simulator_ = std::make_unique<Simulator>(*diagram_);
    Context& root = simulator_->get_mutable_context();
    plant_->SetDefaultState(&diagram_->GetMutableSubsystemContext(*plant_, &root), q0,
                            Eigen::VectorXd::Zero(18));
  }

  void SetSetpoint(const LandingSetpoint& setpoint) {
    landing_->SetSetpoint(
        &diagram_->GetMutableSubsystemContext(*landing_, &simulator_->get_mutable_context()),
        setpoint);
    setpoint_ = setpoint;
  }

  // Runs until `settle` seconds after the first touchdown (or until `duration` if `standing`).
  DropResult Run(double settle, bool standing = false, double duration = 0.0) {
    DropResult result;
    result.contact_time.assign(4, -1.0);
    const LandingQpParameters& p = landing_->parameters();
    Eigen::VectorXd previous_contact = Eigen::VectorXd::Zero(4);
    simulator_->set_monitor([&](const Context& root) {
      const double t = root.get_time();
      const Context& plant_context = diagram_->GetSubsystemContext(*plant_, root);
      const Context& landing_context = diagram_->GetSubsystemContext(*landing_, root);
      const Context& detector_context = diagram_->GetSubsystemContext(*detector_, root);
      const Eigen::VectorXd forces =
          plant_->GetOutputPort("contact_forces").EvalVector(plant_context);
      const Eigen::VectorXd state = plant_->GetOutputPort("state").EvalVector(plant_context);
      if (plant_->GetOutputPort("body_contact").EvalVector(plant_context)[0] > 0.5) {
        result.body_contact = true;
      }
      for (int i = 0; i < 4; ++i) {
        if (forces[3 * i + 2] >= 8.0 && result.contact_time[i] < 0) result.contact_time[i] = t;
      }
      if (result.touchdown < 0 && forces.reshaped(3, 4).row(2).maxCoeff() >= 8.0) {
        result.touchdown = t;
      }
      // The forces of the last tick were computed from the contact flags of the tick before.
      const Eigen::VectorXd grf = landing_->GetOutputPort("grf").EvalVector(landing_context);
      for (int i = 0; i < 4; ++i) {
        const Eigen::Vector3d f = grf.segment<3>(3 * i);
        if (previous_contact[i] < 0.5) {
          if (!f.isZero()) ++result.swing_force_ticks;
          continue;
        }
        const double tol = 1e-7;
        if (f.z() < p.min_normal_force - tol || f.z() > p.max_normal_force + tol ||
            std::abs(f.x()) > p.friction_coefficient * f.z() + tol ||
            std::abs(f.y()) > p.friction_coefficient * f.z() + tol) {
          ++result.constraint_violations;
        }
      }
      previous_contact = detector_->GetOutputPort("contact").EvalVector(detector_context);
      const Eigen::Matrix3d rotation = math::QuaternionToRotation(state.segment<4>(3));
      const double tilt = std::acos(std::clamp(rotation(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
      const double height_error = std::abs(state[2] - setpoint_.height);
      const double horizontal = std::hypot(state[0] - setpoint_.x, state[1] - setpoint_.y);
      if (standing) {
        result.max_height_error_standing = std::max(result.max_height_error_standing, height_error);
        result.max_tilt_standing_deg = std::max(result.max_tilt_standing_deg, tilt);
        result.max_horizontal_error = std::max(result.max_horizontal_error, horizontal);
      }
      result.height_error = height_error;
      result.tilt_deg = tilt;
      if (standing) return t >= duration ? MonitorResult::Stop("done") : MonitorResult::Continue();
      if (result.touchdown >= 0 && t >= result.touchdown + settle)
        return MonitorResult::Stop("done");
      return MonitorResult::Continue();
    });
    simulator_->AdvanceTo(standing ? duration + 0.01 : 3.0);
    result.qp_failures =
        landing_->GetOutputPort("qp_failures")
            .EvalVector(diagram_->GetSubsystemContext(*landing_, simulator_->get_context()))[0];
    return result;
  }

  const MultibodyPlant& plant() const { return *plant_; }

 private:
  MultibodyPlant* plant_ = nullptr;
  ContactDetector* detector_ = nullptr;
  LandingQpController* landing_ = nullptr;
  std::unique_ptr<Diagram> diagram_;
  std::unique_ptr<Simulator> simulator_;
  LandingSetpoint setpoint_;
};

// The A1 in the crouch (every leg), trunk level at height `height`.
inline Eigen::VectorXd CrouchedAt(double height, const std::array<double, 3>& fr_leg) {
  const a1::A1Parameters a1;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(19);
  q[2] = height;
  q[6] = 1.0;
  q.tail(12) = a1.AllLegs(a1.crouch_leg_pose);
  q.segment<3>(7) << fr_leg[0], fr_leg[1], fr_leg[2];
  return q;
}

// The drop test's pass criteria at the end of a run (1 s after touchdown).
inline void ExpectLandedAndStanding(const DropResult& r) {
  ASSERT_GE(r.touchdown, 0.0) << "never touched down";
  EXPECT_LT(r.height_error, 0.02);
  EXPECT_LT(r.tilt_deg, 2.0);
  EXPECT_FALSE(r.body_contact);
  EXPECT_EQ(r.constraint_violations, 0);
  EXPECT_EQ(r.swing_force_ticks, 0);
  EXPECT_EQ(r.qp_failures, 0.0);
}

}  // namespace caper::drop_test
