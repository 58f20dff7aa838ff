#include "systems/planners/full_body_planner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "framework/math/so3.h"
#include "models/a1/a1_parameters.h"
#include "models/multibody/centroidal.h"
#include "models/multibody/leg_inverse_kinematics.h"
#include "optimization/full_body/full_body_reference.h"
#include "systems/controllers/leg_kinematics.h"
#include "systems/planners/plan_key.h"

namespace caper {

opt::FullBodyResult PlanFullBody(const multibody::Model& model, const opt::JumpTask& task,
                                 const opt::SrbPlan& srb_plan,
                                 const FullBodyPlannerOptions& options) {
  const opt::FullBodyReference reference =
      opt::FullBodyReference::FromSrbPlan(srb_plan, a1::A1Parameters{}.foot_radius);
  opt::FullBodyResult result = opt::SolveFullBody(model, task, reference, options.full_body);
  opt::JointPlan& plan = result.plan;
  plan.task = task.name;
  const opt::SolverResult& r = result.solver;
  opt::FullBodySolveReport& report = plan.report;
  report.status = r.success ? "ok" : r.backend_status;
  report.solve_time_s = r.wall_time_s;
  report.iterations = r.iterations;
  report.objective = r.objective;
  report.max_constraint_violation = r.max_constraint_violation;
  report.max_dynamics_residual = result.max_dynamics_residual;
  report.derivative_time_s = result.evaluation.derivative_s;
  report.value_time_s = result.evaluation.value_s;
  if (!result.ok()) {
    report.failure = "the full-body optimization failed: " + r.backend_status + " (status " +
                     opt::ToString(r.status) + ", " + std::to_string(r.iterations) + " iterations)";
  }
  if (result.ok()) ApplyLandingExtension(model, options, &plan);
  return result;
}

void ApplyLandingExtension(const multibody::Model& model, const FullBodyPlannerOptions& options,
                           opt::JointPlan* plan) {
  const int n = plan->num_knots();
  if (options.landing_extension_time <= 0.0 || options.max_landing_extension <= 0.0 || n < 2) {
    return;
  }
  LegKinematics legs(model, options.foot_frames);
  if (legs.num_feet() != plan->num_feet() || legs.num_joints() != plan->num_joints()) {
    throw std::invalid_argument("ApplyLandingExtension: the plan's feet and joints (" +
                                std::to_string(plan->num_feet()) + ", " +
                                std::to_string(plan->num_joints()) + ") are not the model's legs");
  }
  const int first =
      std::clamp(static_cast<int>(std::lround(plan->posing_time / plan->dt)), 1, n - 1);
  // The impact velocity: the last knot's base velocity, horizontal part, back in the base frame.
  const Eigen::VectorXd& q_end = plan->q.col(n - 1);
  const Eigen::Matrix3d rotation = math::QuaternionToRotation(q_end.segment<4>(3));
  Eigen::Vector3d velocity = rotation * plan->v.col(n - 1).head<3>();
  velocity.z() = 0.0;
  Eigen::Vector3d extension = rotation.transpose() * velocity * options.landing_extension_time;
  if (extension.norm() > options.max_landing_extension) {
    extension *= options.max_landing_extension / extension.norm();
  }
  // The landing posture's foot positions (the pre-landing joints are held at q_N^d).
  legs.Update(q_end);
  std::vector<Eigen::Vector3d> posture(legs.num_feet());
  for (int f = 0; f < legs.num_feet(); ++f) posture[f] = legs.foot_position(f);
  const double ramp_knots = std::max(1.0, 0.5 * (n - first));
  std::vector<int> foot_frames;
  for (const std::string& name : options.foot_frames) foot_frames.push_back(model.FrameIndex(name));
  multibody::Data data(model);
  const opt::JointPlan unedited = *plan;
  Eigen::VectorXd q = q_end;
  for (int k = first; k < n; ++k) {
    const double s = std::min(1.0, (k - first + 1) / ramp_knots);
    q = plan->q.col(k);
    // The base at the identity: the targets are hip + p_f in the base frame.
    q.head<7>() << 0, 0, 0, 0, 0, 0, 1;
    for (int f = 0; f < legs.num_feet(); ++f) {
      // Newton on the leg's 3 joints from the posture (a few steps: the move is centimetres).
      multibody::SolveLegInverseKinematics(model, data, foot_frames[f],
                                           legs.hip_position(f) + posture[f] + s * extension, &q);
    }
    legs.Update(q);
    plan->q.col(k).tail(plan->num_joints()) = q.tail(plan->num_joints());
    for (int f = 0; f < legs.num_feet(); ++f) {
      plan->foot_positions.col(k).segment<3>(3 * f) = legs.foot_position(f);
    }
  }
  KeepFlightMomentum(model, options.foot_frames, unedited, first, plan);
}

void KeepFlightMomentum(const multibody::Model& model, const std::vector<std::string>& foot_frames,
                        const opt::JointPlan& unedited, int first, opt::JointPlan* plan) {
  const int n = plan->num_knots();
  const int nj = plan->num_joints();
  if (first < 1 || first >= n || nj != model.nv - 6 || unedited.num_knots() != n ||
      unedited.q.rows() != plan->q.rows()) {
    throw std::invalid_argument("KeepFlightMomentum: knot " + std::to_string(first) +
                                " is not inside a plan of " + std::to_string(n) +
                                " knots, or the plans' sizes are not the model's");
  }
  multibody::Data data(model);
  const double dt = plan->dt;
  Eigen::VectorXd q(model.nq), v(model.nv);
  for (int k = first; k < n; ++k) {
    // A knot with a foot on the ground is not in flight: the feet, not the momentum, place it.
    if (!unedited.contact_forces.col(k).isZero(0.0)) continue;
    const multibody::Vector6<double> momentum =
        multibody::CentroidalMomentum(model, data, unedited.q.col(k), unedited.v.col(k));
    const Eigen::Vector3d com = data.com;
    q = plan->q.col(k);
    v.tail(nj) = (plan->q.col(k).tail(nj) - plan->q.col(k - 1).tail(nj)) / dt;
    v.head<6>() = plan->v.col(k).head<6>();
    const Eigen::Vector4d previous_quaternion = plan->q.col(k - 1).segment<4>(3);
    const Eigen::Matrix3d previous = math::QuaternionToRotation(previous_quaternion);
    // The base velocity that gives the knot its momentum, with the orientation stepped by it
    // from the previous knot (R_k = R_{k−1} Exp(ω_k dt), the transcription's step): a fixed point
    // in ω, which moves R_k by ω dt, a few hundredths of a radian, so it converges in a few steps.
    for (int iteration = 0; iteration < 20; ++iteration) {
      Eigen::Vector4d quaternion =
          math::RotationToQuaternion(Eigen::Matrix3d(previous * math::Exp(v.segment<3>(3) * dt)));
      if (quaternion.dot(plan->q.col(k).segment<4>(3)) < 0.0) quaternion = -quaternion;
      q.segment<4>(3) = quaternion;
      const multibody::Matrix6X<double>& ag = multibody::CentroidalMomentumMatrix(model, data, q);
      q.head<3>() += com - data.com;  // A_g does not depend on the base position
      const multibody::Vector6<double> base =
          ag.leftCols<6>().partialPivLu().solve(momentum - ag.rightCols(nj) * v.tail(nj));
      const double change = (base - v.head<6>()).lpNorm<Eigen::Infinity>();
      v.head<6>() = base;
      if (change < 1e-12) break;
    }
    plan->q.col(k) = q;
    plan->v.col(k) = v;
  }
  LegKinematics legs(model, foot_frames);
  for (int k = first; k < n; ++k) {
    legs.Update(plan->q.col(k));
    for (int f = 0; f < legs.num_feet(); ++f) {
      plan->foot_velocities.col(k).segment<3>(3 * f) =
          legs.FootVelocity(f, plan->v.col(k).tail(nj));
    }
  }
}

FullBodyPlanner::FullBodyPlanner(const multibody::Model& model, const opt::JumpTask& task,
                                 FullBodyPlannerOptions options, std::shared_ptr<PlanCache> cache)
    : model_(model), options_(std::move(options)), cache_(std::move(cache)) {
  set_name("full_body_planner");
  DeclareAbstractInputPort<opt::SrbPlan>("srb_plan");
  DeclareAbstractParameter(task);
  DeclareAbstractOutputPort("joint_plan", opt::JointPlan{}, &FullBodyPlanner::CalcPlan,
                            {DependencyTicket::Input(0), DependencyTicket::Parameters()});
}

const opt::JumpTask& FullBodyPlanner::GetTask(const Context& context) const {
  ValidateContext(context);
  return context.as_leaf().get_abstract_parameter<opt::JumpTask>(0);
}

void FullBodyPlanner::SetTask(Context* context, const opt::JumpTask& task) const {
  ValidateContext(*context);
  context->as_leaf().get_mutable_abstract_parameter<opt::JumpTask>(0) = task;
}

void FullBodyPlanner::CalcPlan(const Context& context, opt::JointPlan* plan) const {
  const opt::JumpTask& task = GetTask(context);
  const opt::SrbPlan& srb_plan = get_input_port(0).Eval<opt::SrbPlan>(context);
  const std::string key = cache_ ? JointPlanKey(model_, task, srb_plan, options_) : std::string();
  if (cache_) {
    if (std::optional<opt::JointPlan> cached = cache_->FindJointPlan(key)) {
      *plan = std::move(*cached);
      plan->report.from_cache = true;
      return;
    }
  }
  opt::FullBodyResult result = PlanFullBody(model_, task, srb_plan, options_);
  if (cache_) cache_->StoreJointPlan(key, result.plan);
  if (!result.ok()) {
    throw std::runtime_error("FullBodyPlanner '" + get_name() + "': task '" + task.name +
                             "': " + result.plan.report.failure);
  }
  *plan = std::move(result.plan);
}

}  // namespace caper
