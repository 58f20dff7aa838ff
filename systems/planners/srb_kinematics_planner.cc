#include "systems/planners/srb_kinematics_planner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "framework/math/format_fixed.h"
#include "framework/math/smoothstep.h"
#include "framework/math/so3.h"
#include "models/a1/a1_parameters.h"
#include "models/multibody/center_of_mass.h"
#include "models/multibody/configuration.h"
#include "models/multibody/leg_inverse_kinematics.h"
#include "systems/controllers/leg_kinematics.h"

namespace caper {
namespace {

using math::FormatFixed;

// The names of the joint vector's entries (joint k of the model owns entry idx_v[k] − nv_base).
std::vector<std::string> JointVectorNames(const multibody::Model& model, int base_nv,
                                          int num_joints) {
  std::vector<std::string> names(num_joints);
  for (int j = 1; j < model.njoints; ++j) {
    const int entry = model.idx_v[j] - base_nv;
    if (model.nv_joint[j] == 1 && entry >= 0 && entry < num_joints) {
      names[entry] = model.joint_name[j];
    }
  }
  return names;
}

}  // namespace

SrbKinematicsPlannerOptions SrbKinematicsPlannerOptions::FromFullBody(
    const FullBodyPlannerOptions& full_body) {
  SrbKinematicsPlannerOptions o;
  o.dt = full_body.full_body.dt;
  o.pre_landing_knots = full_body.full_body.pre_landing_knots;
  o.landing_extension_time = full_body.landing_extension_time;
  o.max_landing_extension = full_body.max_landing_extension;
  o.foot_frames = full_body.foot_frames;
  return o;
}

opt::JointPlan PlanSrbKinematics(const multibody::Model& model, const opt::JumpTask& task,
                                 const opt::SrbPlan& srb, const SrbKinematicsPlannerOptions& given,
                                 const std::string& block, SrbKinematicsReport* report) {
  SrbKinematicsPlannerOptions options = given;
  if (options.dt == 0.0) options.dt = task.full_body.dt;
  const std::string who = "SrbKinematicsPlanner '" + block + "': task '" + task.name + "': ";
  const auto bad_input = [&](const std::string& what) {
    throw std::invalid_argument(who + "input port 'srb_plan': " + what);
  };
  if (!srb.ok()) bad_input("the SRB plan failed (" + srb.report.backend_status + ")");
  if (srb.num_samples() < 2) bad_input("the SRB plan has fewer than 2 samples");
  if (srb.durations.size() != task.phases.size() ||
      srb.phase_start_times.size() != srb.durations.size() ||
      srb.stance_feet.size() != srb.durations.size()) {
    bad_input("the plan has " + std::to_string(srb.durations.size()) + " phases, the task " +
              std::to_string(task.phases.size()));
  }
  if (!(options.dt > 0.0))
    throw std::invalid_argument(who + "dt must be positive (or 0: the task's)");

  LegKinematics legs(model, options.foot_frames);
  const int num_feet = legs.num_feet();
  const int nj = legs.num_joints();
  const int nq = static_cast<int>(model.nq), nv = static_cast<int>(model.nv);
  const int joint_q = legs.layout().joint_position_offset;
  if (joint_q != 7 || legs.layout().joint_velocity_offset != 6) {
    throw std::invalid_argument(who + "the model needs a floating base");
  }
  if (static_cast<int>(srb.feet.size()) != num_feet) {
    bad_input("the plan has " + std::to_string(srb.feet.size()) + " feet, the block's model " +
              std::to_string(num_feet) + " legs");
  }
  for (int f = 0; f < num_feet; ++f) {
    if (srb.feet[f] + "_foot" != legs.foot_frame(f)) {
      bad_input("foot " + std::to_string(f) + " is '" + srb.feet[f] + "', the block's leg '" +
                legs.foot_frame(f) + "'");
    }
  }
  const std::vector<std::string> joint_names =
      JointVectorNames(model, legs.layout().joint_velocity_offset, nj);
  std::vector<int> foot_frames;
  for (int f = 0; f < num_feet; ++f) foot_frames.push_back(model.FrameIndex(legs.foot_frame(f)));

  // The landing posture q_N^d (as the full-body problem's).
  Eigen::VectorXd final_joints;
  if (!task.full_body.final_joint_angles.empty()) {
    if (static_cast<int>(task.full_body.final_joint_angles.size()) != nj) {
      throw std::invalid_argument(who + "final_joint_angles needs " + std::to_string(nj) +
                                  " entries");
    }
    final_joints = Eigen::Map<const Eigen::VectorXd>(task.full_body.final_joint_angles.data(), nj);
  } else {
    const a1::A1Parameters a1;
    if (nj != a1::A1Parameters::kNumJoints) {
      throw std::invalid_argument(who + "the task has no final_joint_angles for " +
                                  std::to_string(nj) + " joints");
    }
    final_joints = a1.AllLegs(a1.standing_leg_pose);
  }

  // The knot schedule of the full-body problem.
  std::vector<double> knot_time;
  std::vector<int> knot_phase;  // the phase of interval k (the last phase for the final knot)
  const int num_phases = static_cast<int>(srb.durations.size());
  for (int i = 0; i < num_phases; ++i) {
    const int n_i = std::max(1, static_cast<int>(std::lround(srb.durations[i] / options.dt)));
    for (int m = 0; m < n_i; ++m) {
      knot_time.push_back(srb.phase_start_times[i] + srb.durations[i] * m / n_i);
      knot_phase.push_back(i);
    }
  }
  const int num_intervals = static_cast<int>(knot_time.size());
  knot_time.push_back(srb.total_time());
  knot_phase.push_back(num_phases - 1);
  const int n = num_intervals + 1;
  const int pre_landing =
      options.pre_landing_knots >= 0 ? options.pre_landing_knots : task.full_body.pre_landing_knots;
  if (pre_landing < 0 || pre_landing >= num_intervals) {
    throw std::invalid_argument(who + "pre-landing knots a = " + std::to_string(pre_landing) +
                                " must be in [0, N) with N = " + std::to_string(num_intervals));
  }
  const int posing_knot = num_intervals - pre_landing;
  // A foot is in stance at knot k if it is in contact during interval k's phase; the final knot
  // is in no interval (in flight, as in the full-body problem).
  const auto in_stance = [&](int k, int f) {
    return k < num_intervals && srb.InContact(knot_phase[k], f);
  };

  opt::JointPlan plan;
  plan.task = task.name;
  plan.dt = options.dt;
  plan.feet = srb.feet;
  plan.q.resize(nq, n);
  plan.v = Eigen::MatrixXd::Zero(nv, n);
  plan.joint_torques = Eigen::MatrixXd::Zero(nj, n);
  plan.foot_positions.resize(3 * num_feet, n);
  plan.foot_velocities.resize(3 * num_feet, n);
  plan.contact_forces = Eigen::MatrixXd::Zero(3 * num_feet, n);
  plan.posing_time = posing_knot * options.dt;

  multibody::Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq);
  q.segment<4>(3) << 0, 0, 0, 1;
  q.segment(joint_q, nj) = final_joints;  // the first knot's Newton starts from the posture
  Eigen::VectorXd q_local = q;
  // Per foot: the knot it last stood on and its joint angles there (-1: not yet lifted off).
  std::vector<int> lift_knot(num_feet, -1);
  std::vector<Eigen::Vector3d> lift_angles(num_feet, Eigen::Vector3d::Zero());
  const multibody::LegIkOptions ik;
  // Per foot: the first knot it is not in stance (its lift-off), and the push-off window.
  std::vector<int> lift_off_ahead(num_feet, n - 1);
  for (int f = 0; f < num_feet; ++f) {
    for (int k = 1; k < n; ++k) {
      if (!in_stance(k, f)) {
        lift_off_ahead[f] = k;
        break;
      }
    }
  }
  const int window_knots = static_cast<int>(std::lround(options.lift_off_window / options.dt));
  SrbKinematicsReport report_out;

  for (int k = 0; k < n; ++k) {
    const opt::SrbSample s = srb.SampleAt(knot_time[k]);
    const Eigen::Matrix3d& rotation = s.rotation;
    // Flight legs: towards the landing posture, reached at the posing time.
    for (int f = 0; f < num_feet; ++f) {
      if (in_stance(k, f)) continue;
      if (lift_knot[f] < 0) {
        lift_knot[f] = std::max(0, k - 1);
        for (int j = 0; j < 3; ++j) lift_angles[f][j] = q[joint_q + legs.leg_joints(f)[j]];
      }
      const int span = posing_knot - lift_knot[f];
      const double u = span > 0 ? static_cast<double>(k - lift_knot[f]) / span : 1.0;
      for (int j = 0; j < 3; ++j) {
        const int entry = legs.leg_joints(f)[j];
        q[joint_q + entry] =
            lift_angles[f][j] + math::Smoothstep(u) * (final_joints[entry] - lift_angles[f][j]);
      }
    }
    // Base and stance legs: the COM on the SRB's, the stance feet on their contact points.
    Eigen::Vector3d base = s.position;
    std::vector<multibody::LegIkResult> reach(num_feet);
    for (int pass = 0; pass < 3; ++pass) {
      q_local = q;
      q_local.head<7>() << 0, 0, 0, 0, 0, 0, 1;
      const Eigen::Vector3d com_in_base = multibody::CenterOfMass(model, data, q_local);
      base = s.position - rotation * com_in_base;
      for (int f = 0; f < num_feet; ++f) {
        if (!in_stance(k, f)) continue;
        // The base at the identity (q_local): the target is the contact point in the base frame.
        const Eigen::Vector3d target = rotation.transpose() * (s.foot_positions.col(f) - base);
        reach[f] =
            multibody::SolveLegInverseKinematics(model, data, foot_frames[f], target, &q_local, ik);
      }
      q.tail(nj) = q_local.tail(nj);
    }
    for (int f = 0; f < num_feet; ++f) {
      if (!in_stance(k, f) || reach[f].error <= options.reach_tolerance) continue;
      if (lift_off_ahead[f] - k <= window_knots && reach[f].error <= options.max_lift_off_deficit) {
        // Push-off past the leg's reach: the foot leaves the ground early, the leg clamped.
        ++report_out.early_lift_off_knots;
        if (reach[f].error > report_out.max_lift_off_deficit_m) {
          report_out.max_lift_off_deficit_m = reach[f].error;
          report_out.worst = "foot " + srb.feet[f] + " at knot " + std::to_string(k) +
                             " (t = " + FormatFixed(knot_time[k], 3) + " s)";
        }
        continue;
      }
      std::string at_limit;
      for (const int entry : legs.leg_joints(f)) {
        const int iq = joint_q + entry;
        if (q[iq] <= model.lower_position_limit[iq] + 1e-9 ||
            q[iq] >= model.upper_position_limit[iq] - 1e-9) {
          at_limit += (at_limit.empty() ? "" : ", ") + joint_names[entry] + " at its limit " +
                      FormatFixed(q[iq], 3) + " rad";
        }
      }
      throw std::runtime_error(
          who + "knot " + std::to_string(k) + " (t = " + FormatFixed(knot_time[k], 3) +
          " s): stance foot " + srb.feet[f] + " is out of reach, " +
          FormatFixed(reach[f].error, 3) + " m from its contact point (" +
          (at_limit.empty() ? std::string("no joint at a limit") : at_limit) + ")");
    }
    q.head<3>() = base;
    q.segment<4>(3) = math::RotationToQuaternion(rotation);
    plan.q.col(k) = q;

    // Torques from the SRB forces, and the feet relative to their hips.
    legs.Update(q);
    for (int f = 0; f < num_feet; ++f) {
      if (!in_stance(k, f)) continue;
      const Eigen::Vector3d force = s.forces.col(f);
      plan.contact_forces.col(k).segment<3>(3 * f) = force;
      const Eigen::Vector3d leg_torque =
          -legs.jacobian(f).transpose() * (rotation.transpose() * force);
      for (int j = 0; j < 3; ++j) plan.joint_torques(legs.leg_joints(f)[j], k) = leg_torque[j];
    }
    for (int f = 0; f < num_feet; ++f) {
      plan.foot_positions.col(k).segment<3>(3 * f) = legs.foot_position(f);
    }
  }

  // Velocities by backward differences (q_k = q_{k−1} ⊕ v_k dt), checked against the limits.
  for (int k = 1; k < n; ++k) {
    plan.v.col(k) = multibody::Difference(model, plan.q.col(k - 1), plan.q.col(k)) / options.dt;
    for (int j = 0; j < nj; ++j) {
      const int iv = legs.layout().joint_velocity_offset + j;
      const double speed = std::abs(plan.v(iv, k));
      if (speed > model.velocity_limit[iv] + 1e-9) {
        throw std::runtime_error(
            who + "knot " + std::to_string(k) + " (t = " + FormatFixed(knot_time[k], 3) +
            " s): joint " + joint_names[j] + " moves at " + FormatFixed(speed, 1) +
            " rad/s, beyond its limit " + FormatFixed(model.velocity_limit[iv], 1) + " rad/s");
      }
    }
  }
  for (int k = 0; k < n; ++k) {
    legs.Update(plan.q.col(k));
    const Eigen::VectorXd qd = plan.v.col(k).segment(legs.layout().joint_velocity_offset, nj);
    for (int f = 0; f < num_feet; ++f) {
      plan.foot_velocities.col(k).segment<3>(3 * f) = legs.FootVelocity(f, qd);
    }
  }

  // Remark 4, as the full-body planner applies it.
  FullBodyPlannerOptions landing;
  landing.landing_extension_time = options.landing_extension_time;
  landing.max_landing_extension = options.max_landing_extension;
  landing.foot_frames = options.foot_frames;
  ApplyLandingExtension(model, landing, &plan);
  if (report != nullptr) *report = report_out;
  return plan;
}

SrbKinematicsPlanner::SrbKinematicsPlanner(const multibody::Model& model, const opt::JumpTask& task,
                                           SrbKinematicsPlannerOptions options)
    : model_(model), options_(std::move(options)) {
  set_name("srb_kinematics_planner");
  DeclareAbstractInputPort<opt::SrbPlan>("srb_plan");
  DeclareAbstractParameter(task);
  DeclareAbstractOutputPort("joint_plan", opt::JointPlan{}, &SrbKinematicsPlanner::CalcPlan,
                            {DependencyTicket::Input(0), DependencyTicket::Parameters()});
}

const opt::JumpTask& SrbKinematicsPlanner::GetTask(const Context& context) const {
  ValidateContext(context);
  return context.as_leaf().get_abstract_parameter<opt::JumpTask>(0);
}

void SrbKinematicsPlanner::CalcPlan(const Context& context, opt::JointPlan* plan) const {
  *plan = PlanSrbKinematics(model_, GetTask(context), get_input_port(0).Eval<opt::SrbPlan>(context),
                            options_, get_name());
}

}  // namespace caper
