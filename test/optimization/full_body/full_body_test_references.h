#pragma once

// Small hand-made references for the full-body tests (in place of an SRB solution): the A1
// crouched on flat ground, a vertical hop, and a flight turning about the body x axis.

#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Core>

#include "framework/math/so3.h"
#include "models/a1/a1_parameters.h"
#include "models/multibody/center_of_mass.h"
#include "models/multibody/configuration.h"
#include "models/multibody/kinematics.h"
#include "models/multibody/urdf_parser.h"
#include "optimization/full_body/full_body_reference.h"
#include "optimization/full_body/joint_plan.h"
#include "optimization/full_body/plan_physics.h"
#include "optimization/jump_task/jump_task.h"

namespace caper::opt::testing {

inline multibody::Model A1Model() {
  multibody::UrdfOptions options;
  options.floating_base = true;
  return multibody::ModelFromUrdfFile(a1::A1UrdfPath(), options);
}

/// The A1's contact points for a plan's feet, as the plant has them: each foot sphere's lowest
/// point.
inline PlanContactPoints A1PlanContacts(const JointPlan& plan) {
  PlanContactPoints contacts;
  for (const std::string& foot : plan.feet) contacts.foot_frames.push_back(foot + "_foot");
  contacts.depth = a1::A1Parameters{}.foot_radius;
  return contacts;
}

/// The crouch with the feet on z = 0 and the base above the origin: its COM and contact points.
inline void CrouchOnGround(const multibody::Model& model, Eigen::Vector3d& com,
                           Eigen::Matrix3Xd& contacts) {
  const a1::A1Parameters a1;
  Eigen::VectorXd q = multibody::Neutral(model);
  q.tail(12) = a1.AllLegs(a1.crouch_leg_pose);
  multibody::Data data(model);
  multibody::ForwardKinematics(model, data, q);
  multibody::UpdateFramePlacements(model, data);
  contacts.resize(3, 4);
  for (int f = 0; f < 4; ++f) {
    contacts.col(f) = data.oMf[model.FrameIndex(std::string(a1.foot_frames[f]))].translation();
  }
  const double lift = -contacts.row(2).minCoeff() + a1.foot_radius;
  q[2] += lift;
  com = multibody::CenterOfMass(model, data, q);
  contacts.row(2).setZero();
}

/// Four legs for `stance_time`, then a flight of `flight_time` with the COM accelerating evenly
/// up to the take-off speed that returns it to the take-off height, and the trunk turning by
/// `flight_rotation` (rotation vector, body frame) at a constant rate in the flight.
inline FullBodyReference HopReference(
    const multibody::Model& model, double stance_time, double flight_time,
    const Eigen::Vector3d& flight_rotation = Eigen::Vector3d::Zero(),
    const Eigen::Vector3d& flight_shift = Eigen::Vector3d::Zero()) {
  FullBodyReference ref;
  ref.feet = {"FR", "FL", "RR", "RL"};
  ref.durations = {stance_time, flight_time};
  ref.stance = {{0, 1, 2, 3}, {}};
  Eigen::Vector3d com0;
  CrouchOnGround(model, com0, ref.contact_points);
  const double g = 9.81;
  const double vz = 0.5 * g * flight_time;
  const double accel = vz / stance_time;
  const Eigen::Vector3d v_shift = flight_shift / flight_time;
  const int samples = static_cast<int>(std::lround((stance_time + flight_time) / 0.01)) + 1;
  ref.com.resize(3, samples);
  for (int i = 0; i < samples; ++i) {
    const double t = std::min(i * 0.01, stance_time + flight_time);
    ref.times.push_back(t);
    Eigen::Vector3d p = com0;
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    if (t <= stance_time) {
      p.z() += 0.5 * accel * t * t;
    } else {
      const double s = t - stance_time;
      p.z() += 0.5 * accel * stance_time * stance_time + vz * s - 0.5 * g * s * s;
      p += v_shift * s;
      r = math::Exp(Eigen::Vector3d(flight_rotation * (s / flight_time)));
    }
    ref.com.col(i) = p;
    ref.rotation.push_back(r);
  }
  return ref;
}

inline JumpTask HopTask(int pre_landing_knots) {
  JumpTask task;
  task.name = "full_body_hop_test";
  ContactPhase stance;
  stance.name = "four_legs";
  stance.stance_feet = {"FR", "FL", "RR", "RL"};
  ContactPhase flight;
  flight.name = "flight";
  task.phases = {stance, flight};
  task.friction = 0.6;
  task.full_body.pre_landing_knots = pre_landing_knots;
  // The Newton-Euler base rows, whose blocks these tests count (and the exact Hessian needs);
  // the momentum balance's tests ask for it in their options.
  task.full_body.momentum_transcription = false;
  task.full_body.weight_configuration = 1.0;
  task.full_body.weight_torque = 1e-3;
  task.full_body.weight_terminal = 10.0;
  task.full_body.min_normal_force = 5.0;
  return task;
}

}  // namespace caper::opt::testing
