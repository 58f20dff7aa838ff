#include "optimization/full_body/full_body_transcription.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "framework/math/smoothstep.h"
#include "framework/math/so3.h"
#include "models/a1/a1_parameters.h"
#include "models/multibody/center_of_mass.h"
#include "models/multibody/centroidal.h"
#include "models/multibody/configuration.h"
#include "models/multibody/jacobian.h"
#include "models/multibody/kinematics.h"
#include "models/multibody/leg_inverse_kinematics.h"
#include "models/multibody/rnea.h"
#include "optimization/full_body/centroidal_momentum_constraint.h"
#include "optimization/full_body/com_position.h"
#include "optimization/full_body/contact_force_limits.h"
#include "optimization/full_body/first_order_knot_set.h"
#include "optimization/full_body/full_body_costs.h"
#include "optimization/full_body/full_body_dynamics_constraint.h"
#include "optimization/full_body/integration_residual.h"
#include "optimization/full_body/knot_step.h"
#include "optimization/full_body/link_geometry.h"
#include "optimization/full_body/stance_foot_position.h"
#include "optimization/jump_task/jump_task_validator.h"
#include "optimization/nlp/infinity.h"
#include "optimization/nlp/knot_cost_term.h"
#include "optimization/nlp/partial_hessian_knot_set.h"

namespace caper::opt {
namespace {

constexpr int kGeometryPoints = 16;  // 4 knee + 4 foot spheres + 8 trunk corners (A1)
constexpr int kGeometryPairs = 16;   // knee/foot spheres of 4 neighbouring leg pairs
constexpr int kGeometryTrunk = 4;    // foot spheres against the trunk
using A1Geometry = LinkGeometry<kGeometryPoints, kGeometryPairs, kGeometryTrunk>;

// The closed-form first derivatives (stance_foot_position.h, full_body_costs.h): a signature that
// drifted would fall back to AutoDiff silently.
static_assert(FirstOrderKnotSet<StanceFootPosition>::kAnalyticJacobian);
static_assert(KnotCostTerm<TrackingCost, kFbKnotSize>::kAnalyticGradient);
static_assert(FirstOrderKnotSet<IntegrationResidual>::kAnalyticJacobian);

[[noreturn]] void Fail(const std::string& what) {
  throw std::invalid_argument("full-body transcription: " + what);
}

// A nonlinear per-knot block: with exact Hessians over the functor's kHessianInputs
// (PartialHessianKnotSet), else first derivatives only.
template <class Functor>
std::unique_ptr<ConstraintSet> MakeNonlinearKnotSet(bool exact_hessian, std::string name,
                                                    std::vector<std::string> variable_sets,
                                                    Eigen::MatrixXi knot_inputs, Functor functor) {
  if (exact_hessian) {
    return MakePartialHessianKnotSet(std::move(name), std::move(variable_sets),
                                     std::move(knot_inputs), std::move(functor));
  }
  return MakeFirstOrderKnotSet(std::move(name), std::move(variable_sets), std::move(knot_inputs),
                               std::move(functor));
}

}  // namespace

FullBodyTranscription::FullBodyTranscription(const multibody::Model& model, const JumpTask& task,
                                             const FullBodyReference& reference,
                                             const FullBodyOptions& options)
    : model_(model),
      task_(task),
      options_(WithTaskSettings(options, task.full_body)),
      data_(std::make_shared<FullBodyKnotData>()),
      sets_{"fb_q", "fb_v", "fb_tau", "fb_force"} {
  if (!model.floating_base || model.nq != 19 || model.nv != 18) {
    Fail("the model must have a floating base and 12 joints (nq 19, nv 18)");
  }
  if (!(options_.dt > 0.0)) Fail("dt must be positive (or 0: the task's)");
  reference.Validate();
  // The caller's dt is one step for every phase; dt 0 takes the task's, phase_dt included.
  if (options.dt != 0.0 || task.full_body.phase_dt.empty()) {
    phase_dt_.assign(reference.durations.size(), options_.dt);
  } else {
    phase_dt_ = FullBodyKnotSteps(task);
    if (phase_dt_.size() != reference.durations.size()) {
      Fail("full_body.phase_dt needs a reference with the task's " +
           std::to_string(phase_dt_.size()) + " phases, got " +
           std::to_string(reference.durations.size()));
    }
  }
  for (const std::string& foot : reference.feet) {
    const std::string frame = foot + "_foot";
    if (!model.HasFrame(frame)) Fail("no frame '" + frame + "' for foot " + foot);
    foot_frames_.push_back(model.FrameIndex(frame));
  }
  BuildSchedule(reference);
  AddVariables(reference);
  AddDynamics();
  AddStanceAndContact(reference);
  AddGeometry();
  AddCosts();
}

int FullBodyTranscription::PhaseOfInterval(int k) const {
  if (k >= num_intervals_) return static_cast<int>(phase_knots_.size()) - 1;
  return interval_phase_[k];
}

bool FullBodyTranscription::InStance(int k, int foot) const {
  if (k < 0 || k >= num_intervals_) return false;
  const auto& s = stance_[interval_phase_[k]];
  return std::find(s.begin(), s.end(), foot) != s.end();
}

void FullBodyTranscription::BuildSchedule(const FullBodyReference& reference) {
  const int num_phases = static_cast<int>(reference.durations.size());
  stance_ = reference.stance;
  std::vector<double> phase_start(num_phases, 0.0);
  for (int i = 0; i < num_phases; ++i) {
    phase_knots_.push_back(
        std::max(1, static_cast<int>(std::lround(reference.durations[i] / phase_dt_[i]))));
    if (i > 0) phase_start[i] = phase_start[i - 1] + reference.durations[i - 1];
    for (int m = 0; m < phase_knots_[i]; ++m) {
      interval_phase_.push_back(i);
      interval_dt_.push_back(phase_dt_[i]);
    }
  }
  num_intervals_ = static_cast<int>(interval_phase_.size());
  plan_times_.assign(1, 0.0);
  for (const double h : interval_dt_) plan_times_.push_back(plan_times_.back() + h);
  output_dt_ = *std::min_element(phase_dt_.begin(), phase_dt_.end());
  if (stance_[0].empty()) Fail("the first phase must have feet in stance");
  // Feet may only lift off: a foot in stance in phase i was in stance in every earlier phase.
  for (int i = 1; i < num_phases; ++i) {
    for (const int f : stance_[i]) {
      if (std::find(stance_[i - 1].begin(), stance_[i - 1].end(), f) == stance_[i - 1].end()) {
        Fail("foot " + reference.feet[f] + " touches down in phase " + std::to_string(i) +
             " (the transcription ends before landing)");
      }
    }
  }
  pre_landing_ = options_.pre_landing_knots >= 0 ? options_.pre_landing_knots
                                                 : task_.full_body.pre_landing_knots;
  if (pre_landing_ < 0 || pre_landing_ >= num_intervals_) {
    Fail("pre-landing knots a = " + std::to_string(pre_landing_) +
         " must be in [0, N) with N = " + std::to_string(num_intervals_));
  }

  FullBodyKnotData& d = *data_;
  d.model = &model_;
  d.dt = options_.dt;
  d.interval_dt = interval_dt_;
  d.world_frame_step = options_.world_frame_step;
  if (task_.full_body.joint_friction) {
    const a1::A1Parameters a1;
    d.joint_damping = a1.joint_damping;
    d.joint_coulomb = a1.joint_friction;
  }
  const a1::A1Parameters a1;
  if (options_.contact_below_foot) d.contact_depth = a1.foot_radius;
  if (task_.full_body.final_joint_angles.empty()) {
    d.final_joints = a1.AllLegs(a1.standing_leg_pose);
  } else if (task_.full_body.final_joint_angles.size() == 12) {
    d.final_joints =
        Eigen::Map<const Eigen::VectorXd>(task_.full_body.final_joint_angles.data(), 12);
  } else {
    Fail("final_joint_angles needs 12 entries");
  }
  // Knot m of phase i reads the reference at T_start,i + (m / N_i) T_i.
  int k = 0;
  for (int i = 0; i < num_phases; ++i) {
    for (int m = 0; m < phase_knots_[i] + (i + 1 == num_phases ? 1 : 0); ++m, ++k) {
      const double t = phase_start[i] + reference.durations[i] * m / phase_knots_[i];
      Eigen::Vector3d p;
      Eigen::Matrix3d r;
      reference.Sample(t, p, r);
      knot_times_.push_back(t);
      d.reference_com.push_back(p);
      d.reference_rotation.push_back(r);
      d.reference_quaternion.push_back(math::RotationToQuaternion(r));
    }
  }
}

void FullBodyTranscription::AddVariables(const FullBodyReference& reference) {
  const int n = num_knots();
  const FullBodyKnotData& d = *data_;
  // Force slots: one per stance foot per interval.
  force_index_.assign(num_intervals_, std::vector<int>(reference.feet.size(), -1));
  num_forces_ = 0;
  for (int k = 0; k < num_intervals_; ++k) {
    for (const int f : stance_[interval_phase_[k]]) force_index_[k][f] = 3 * num_forces_++;
  }
  q_offset_ = 0;
  v_offset_ = 18 * n;
  tau_offset_ = v_offset_ + 18 * n;
  force_offset_ = tau_offset_ + 12 * num_intervals_;
  for (auto& row : force_index_) {
    for (int& i : row) {
      if (i >= 0) i += force_offset_;
    }
  }

  // Initial guess: the reference with the joints at q_N^d; base placed so the COM is on p_ref.
  multibody::Data work(model_);
  Eigen::VectorXd q_body = multibody::Neutral(model_);
  q_body.tail(12) = d.final_joints;
  const Eigen::Vector3d com_in_base = multibody::CenterOfMass(model_, work, q_body);
  Eigen::VectorXd q_lo(18 * n), q_hi(18 * n), q_init(18 * n);
  Eigen::VectorXd v_lo(18 * n), v_hi(18 * n), v_init = Eigen::VectorXd::Zero(18 * n);
  const int first_posing = num_intervals_ - pre_landing_;
  for (int k = 0; k < n; ++k) {
    const Eigen::Matrix3d& r = d.reference_rotation[k];
    q_init.segment<3>(18 * k) = d.reference_com[k] - r * com_in_base;
    q_init.segment<3>(18 * k + 3).setZero();
    q_init.segment<12>(18 * k + 6) = d.final_joints;
    q_lo.segment<6>(18 * k).setConstant(-kInf);
    q_hi.segment<6>(18 * k).setConstant(kInf);
    q_lo.segment<12>(18 * k + 6) = model_.lower_position_limit.tail(12);
    q_hi.segment<12>(18 * k + 6) = model_.upper_position_limit.tail(12);
    v_lo.segment<6>(18 * k).setConstant(-kInf);
    v_hi.segment<6>(18 * k).setConstant(kInf);
    v_hi.segment<12>(18 * k + 6) = task_.full_body.speed_fraction * model_.velocity_limit.tail(12);
    v_lo.segment<12>(18 * k + 6) = -v_hi.segment<12>(18 * k + 6);
    if (k >= first_posing) {  // pre-landing configuration (and the final one at k = N)
      q_lo.segment<12>(18 * k + 6) = d.final_joints;
      q_hi.segment<12>(18 * k + 6) = d.final_joints;
      v_lo.segment<12>(18 * k + 6).setZero();
      v_hi.segment<12>(18 * k + 6).setZero();
    }
    if (k > 0) {
      const Eigen::Matrix3d& r0 = d.reference_rotation[k - 1];
      const double h = interval_dt_[k - 1];
      v_init.segment<3>(18 * k) = r.transpose() * (d.reference_com[k] - d.reference_com[k - 1]) / h;
      v_init.segment<3>(18 * k + 3) = math::Log(Eigen::Matrix3d(r0.transpose() * r)) / h;
    }
  }
  // The final orientation near the SRB's at touchdown: the paper's final configuration q_N = q_N^d
  // holds the base too. Without it only the terminal cost pulls the flight towards the target,
  // and the torque cost wins: a lazy jump that falls short (measured: 0.12 of 0.3 m sideways).
  if (options_.final_rotation_tolerance >= 0.0) {
    q_lo.segment<3>(18 * (n - 1) + 3).setConstant(-options_.final_rotation_tolerance);
    q_hi.segment<3>(18 * (n - 1) + 3).setConstant(options_.final_rotation_tolerance);
  }
  // Initial orientation and velocity.
  q_lo.segment<3>(3).setZero();
  q_hi.segment<3>(3).setZero();
  v_lo.head(18).setZero();
  v_hi.head(18).setZero();
  v_init.head(18).setZero();
  const Eigen::VectorXd tau_max =
      (task_.full_body.effort_fraction * model_.effort_limit.tail(12)).replicate(num_intervals_, 1);
  Eigen::VectorXd tau_init = Eigen::VectorXd::Zero(12 * num_intervals_);

  const double weight = model_.TotalMass() * -model_.gravity.z();
  const double f_min = std::max(task_.full_body.min_normal_force, task_.min_normal_force);
  Eigen::VectorXd f_lo(3 * num_forces_), f_hi(3 * num_forces_), f_init(3 * num_forces_);
  for (int k = 0; k < num_intervals_; ++k) {
    const double share = weight / static_cast<double>(stance_[interval_phase_[k]].size());
    for (std::size_t f = 0; f < reference.feet.size(); ++f) {
      const int i = force_index_[k][f] - force_offset_;
      if (i < 0) continue;
      f_lo.segment<3>(i) << -kInf, -kInf, f_min;
      f_hi.segment<3>(i) << kInf, kInf, task_.max_normal_force;
      f_init.segment<3>(i) << 0.0, 0.0, std::clamp(share, f_min, task_.max_normal_force);
    }
  }
  if (options_.initial_guess == FullBodyInitialGuess::kLegInverseKinematics) {
    LegInverseKinematicsGuess(reference, q_init, v_init, tau_init, f_init);
  }
  const FullBodyVariableScales& scales = options_.variable_scales;
  program_.AddVariableSet(VariableSet("fb_q", q_lo, q_hi, q_init.cwiseMax(q_lo).cwiseMin(q_hi)))
      .SetScale(scales.configuration);
  program_.AddVariableSet(VariableSet("fb_v", v_lo, v_hi, v_init.cwiseMax(v_lo).cwiseMin(v_hi)))
      .SetScale(scales.velocity);
  program_
      .AddVariableSet(
          VariableSet("fb_tau", -tau_max, tau_max, tau_init.cwiseMax(-tau_max).cwiseMin(tau_max)))
      .SetScale(scales.torque);
  program_.AddVariableSet(VariableSet("fb_force", f_lo, f_hi, f_init)).SetScale(scales.force);
}

void FullBodyTranscription::LegInverseKinematicsGuess(const FullBodyReference& reference,
                                                      Eigen::VectorXd& q_init,
                                                      Eigen::VectorXd& v_init,
                                                      Eigen::VectorXd& tau_init,
                                                      Eigen::VectorXd& f_init) const {
  const FullBodyKnotData& d = *data_;
  const int n = num_knots();
  const int num_feet = static_cast<int>(foot_frames_.size());
  const int first_posing = num_intervals_ - pre_landing_;
  const a1::A1Parameters a1;
  // A foot is held on its contact point at knot k if it pushes over interval k or k − 1 (as in
  // AddStanceAndContact); after its last such knot it is in flight.
  const auto held = [this](int k, int f) { return InStance(k, f) || InStance(k - 1, f); };
  std::vector<int> last_held(num_feet, -1);
  for (int f = 0; f < num_feet; ++f) {
    for (int k = 0; k < n; ++k) {
      if (held(k, f)) last_held[f] = k;
    }
  }
  // Each foot's leg: the joints between the base and the foot (their q indices, hip first).
  std::vector<std::vector<int>> leg_q(num_feet);
  for (int f = 0; f < num_feet; ++f) {
    for (const int j : model_.support[model_.frames[foot_frames_[f]].body]) {
      if (model_.joint_type[j] != multibody::JointType::kFree) leg_q[f].push_back(model_.idx_q[j]);
    }
  }
  multibody::Data work(model_);
  std::vector<Eigen::VectorXd> q(n);
  Eigen::VectorXd qk = multibody::Neutral(model_);
  qk.tail(12) = d.final_joints;  // knot 0's Newton starts from the landing posture
  for (int k = 0; k < n; ++k) {
    // Flight legs: from the angles at the last held knot to q_N^d, reached the knot before the
    // pre-landing ones (those are bounded to q_N^d at rest, so q_{N−a} − q_{N−a−1} = v_{N−a} dt =
    // 0).
    for (int f = 0; f < num_feet; ++f) {
      if (k <= last_held[f]) continue;
      const int from = std::max(last_held[f], 0);
      const int span = first_posing - 1 - from;
      const double u = span > 0 ? static_cast<double>(k - from) / span : 1.0;
      for (const int iq : leg_q[f]) {
        const double goal = d.final_joints[iq - 7];
        const double start = last_held[f] >= 0 ? q[from][iq] : goal;
        qk[iq] = start + math::Smoothstep(u) * (goal - start);
      }
    }
    // Base and stance legs: the base placed so that the whole-body COM is on p_ref, the held feet
    // on their contact points; the two alternate (the legs carry a good part of the mass) until
    // the COM moves by less than 1e-9 m.
    Eigen::Vector3d base = qk.head<3>();
    for (int pass = 0; pass < 20; ++pass) {
      qk.head<7>() << 0, 0, 0, 0, 0, 0, 1;
      const Eigen::Vector3d com_in_base = multibody::CenterOfMass(model_, work, qk);
      const Eigen::Vector3d next = d.reference_com[k] - d.reference_rotation[k] * com_in_base;
      const bool settled = pass > 0 && (next - base).norm() < 1e-9;
      base = next;
      qk.head<3>() = base;
      qk.segment<4>(3) = d.reference_quaternion[k];
      if (settled) break;
      for (int f = 0; f < num_feet; ++f) {
        if (!held(k, f)) continue;
        const Eigen::Vector3d target =
            reference.contact_points.col(f) + Eigen::Vector3d(0.0, 0.0, a1.foot_radius);
        multibody::SolveLegInverseKinematics(model_, work, foot_frames_[f], target, &qk);
      }
    }
    q[k] = qk;
    q_init.segment<3>(18 * k) = base;
    q_init.segment<3>(18 * k + 3).setZero();
    q_init.segment<12>(18 * k + 6) = qk.tail(12);
  }
  // Velocities: the step of knot_step.h from q_{k−1} to q_k (the integration residual's), v_0 = 0.
  v_init.head(18).setZero();
  for (int k = 1; k < n; ++k) {
    const double h = interval_dt_[k - 1];
    v_init.segment<18>(18 * k) =
        (options_.world_frame_step ? KnotStepVelocity(q[k - 1], q[k], h, true)
                                   : multibody::Difference(model_, q[k - 1], q[k]) / h);
  }
  // Optionally (FullBodyOptions::initial_forces_from_reference): the forces from the reference
  // (the SRB's at the interval's midpoint), inside the friction cone and the normal-force
  // bounds, and torques balancing them through the stance legs, τ = −J_legᵀ F. Otherwise the
  // weight share and τ = 0 stay.
  if (!options_.initial_forces_from_reference) return;
  const double f_min = std::max(task_.full_body.min_normal_force, task_.min_normal_force);
  multibody::Matrix6X<double> jacobian(6, model_.nv);
  for (int k = 0; k < num_intervals_; ++k) {
    const Eigen::Matrix3Xd* forces = nullptr;
    if (reference.has_forces()) {
      forces = &reference.SampleForces(0.5 * (knot_times_[k] + knot_times_[k + 1]));
    }
    multibody::ForwardKinematics(model_, work, q[k]);
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(12);
    for (int f = 0; f < num_feet; ++f) {
      const int i = force_index_[k][f] - force_offset_;
      if (i < 0) continue;
      Eigen::Vector3d force = f_init.segment<3>(i);
      if (forces != nullptr) {
        force = forces->col(f);
        force.z() = std::clamp(force.z(), f_min, task_.max_normal_force);
        force = FrictionPolygon{task_.friction}.Clamped(force);
        f_init.segment<3>(i) = force;
      }
      multibody::FrameJacobian(model_, work, foot_frames_[f],
                               multibody::ReferenceFrame::kLocalWorldAligned, jacobian);
      tau -= jacobian.block<3, 12>(0, 6).transpose() * force;
    }
    tau_init.segment<12>(12 * k) = tau;
  }
}

void FullBodyTranscription::AddDynamics() {
  // (4), one set for all intervals.
  std::vector<FullBodyDynamicsConstraint::Knot> knots;
  for (int k = 0; k < num_intervals_; ++k) {
    FullBodyDynamicsConstraint::Knot knot;
    knot.interval = k;
    knot.q = q_index(k);
    knot.v = v_index(k);
    knot.v_next = v_index(k + 1);
    knot.tau = tau_index(k);
    for (const int f : stance_[interval_phase_[k]]) {
      knot.foot_frames.push_back(foot_frames_[f]);
      knot.forces.push_back(force_index(k, f));
    }
    knots.push_back(std::move(knot));
  }
  const bool momentum = options_.base_dynamics == FullBodyBaseDynamics::kMomentumBalance;
  if (momentum) {
    if (options_.exact_hessian) {
      throw std::invalid_argument(
          "FullBodyTranscription: exact_hessian needs base_dynamics kNewtonEuler (the momentum "
          "balance rows have no Hessian)");
    }
    std::vector<CentroidalMomentumConstraint::Knot> balance;
    for (const auto& knot : knots) {
      balance.push_back({knot.interval, knot.q, knot.v, q_index(knot.interval + 1), knot.v_next,
                         knot.foot_frames, knot.forces});
    }
    program_.AddConstraintSet(std::make_unique<CentroidalMomentumConstraint>(
        "fb_momentum", sets_, data_, std::move(balance), options_.com_step));
  }
  program_.AddConstraintSet(std::make_unique<FullBodyDynamicsConstraint>(
      "fb_dynamics", sets_, data_, std::move(knots),
      FullBodyDynamicsConstraint::JacobianMethod::kAnalytic, options_.exact_hessian,
      momentum ? FullBodyDynamicsConstraint::Rows::kJoints
               : FullBodyDynamicsConstraint::Rows::kAll));
  // q_{k+1} = q_k ⊕ v_{k+1} dt.
  IntegrationResidual integration;
  integration.data = data_;
  Eigen::MatrixXi inputs(54, num_intervals_);
  for (int k = 0; k < num_intervals_; ++k) {
    integration.knots.push_back(k);
    for (int r = 0; r < 18; ++r) {
      inputs(r, k) = q_index(k) + r;
      inputs(18 + r, k) = q_index(k + 1) + r;
      inputs(36 + r, k) = v_index(k + 1) + r;
    }
  }
  if (momentum && options_.com_step) {  // fb_momentum moves the base position
    program_.AddConstraintSet(MakeNonlinearKnotSet(options_.exact_hessian, "fb_integration", sets_,
                                                   inputs, RotationAndJointStep{integration}));
  } else {
    program_.AddConstraintSet(MakeNonlinearKnotSet(options_.exact_hessian, "fb_integration", sets_,
                                                   inputs, std::move(integration)));
  }
}

void FullBodyTranscription::AddStanceAndContact(const FullBodyReference& reference) {
  const a1::A1Parameters a1;
  // Stance feet at their contact points: the foot centre one radius above it (flat terrain),
  // rolling from there (stance_foot_position.h) with the rotation of the guess's first knot.
  StanceFootPosition stance;
  stance.data = data_;
  if (options_.contact_below_foot && options_.rolling_feet) stance.rolling_radius = a1.foot_radius;
  const Eigen::VectorXd& q_guess = program_.variable_set("fb_q").initial();
  multibody::Data guess_work(model_);
  std::vector<Eigen::Vector3d> targets;
  // A foot is held at both ends of every interval it pushes over (knots k with the foot in stance
  // over interval k or k − 1). Holding only the start knots let the last stance interval kick:
  // the foot left the ground within the interval its force acted over, and the plan's legs
  // snapped away at the joint speed limit at lift-off with twice the force (measured).
  for (int k = 0; k <= num_intervals_; ++k) {
    for (std::size_t f = 0; f < foot_frames_.size(); ++f) {
      const int foot = static_cast<int>(f);
      if (!InStance(k, foot) && !InStance(k - 1, foot)) continue;
      stance.knots.push_back(k);
      stance.foot_frames.push_back(foot_frames_[f]);
      if (stance.rolling()) {
        int first = k;
        while (first > 0 && (InStance(first - 1, foot) || InStance(first - 2, foot))) --first;
        multibody::ForwardKinematics(
            model_, guess_work,
            data_->Configuration<double>(first, q_guess.segment<18>(18 * first)));
        stance.rest_rotations.push_back(
            multibody::UpdateFramePlacement(model_, guess_work, foot_frames_[f]).rotation());
      }
      targets.push_back(reference.contact_points.col(static_cast<int>(f)) +
                        Eigen::Vector3d(0.0, 0.0, a1.foot_radius));
    }
  }
  const int num_stance = static_cast<int>(targets.size());
  Eigen::MatrixXi inputs(18, num_stance);
  Eigen::VectorXd bound(3 * num_stance);
  for (int j = 0; j < num_stance; ++j) {
    for (int r = 0; r < 18; ++r) inputs(r, j) = q_index(stance.knots[j]) + r;
    bound.segment<3>(3 * j) = targets[j];
  }
  auto stance_set = MakeNonlinearKnotSet(options_.exact_hessian, "fb_stance_feet", sets_, inputs,
                                         std::move(stance));
  stance_set->SetBounds(bound, bound);
  program_.AddConstraintSet(std::move(stance_set));

  // The initial COM on the reference's.
  ComPosition com;
  com.data = data_;
  com.knots = {0};
  Eigen::MatrixXi com_inputs(18, 1);
  for (int r = 0; r < 18; ++r) com_inputs(r, 0) = q_index(0) + r;
  auto com_set = MakeNonlinearKnotSet(options_.exact_hessian, "fb_initial_com", sets_, com_inputs,
                                      std::move(com));
  com_set->SetBounds(data_->reference_com[0], data_->reference_com[0]);
  program_.AddConstraintSet(std::move(com_set));

  // The final COM near the SRB's at touchdown (see the final orientation in AddVariables).
  if (options_.final_com_tolerance >= 0.0) {
    ComPosition final_com;
    final_com.data = data_;
    final_com.knots = {num_intervals_};
    Eigen::MatrixXi final_inputs(18, 1);
    for (int r = 0; r < 18; ++r) final_inputs(r, 0) = q_index(num_intervals_) + r;
    auto final_set = MakeNonlinearKnotSet(options_.exact_hessian, "fb_final_com", sets_,
                                          final_inputs, std::move(final_com));
    const Eigen::Vector3d tol = Eigen::Vector3d::Constant(options_.final_com_tolerance);
    final_set->SetBounds(data_->reference_com[num_intervals_] - tol,
                         data_->reference_com[num_intervals_] + tol);
    program_.AddConstraintSet(std::move(final_set));
  }

  // The friction cone (its inscribed octagon) per stance force.
  if (num_forces_ > 0) {
    Eigen::MatrixXi f_inputs(3, num_forces_);
    for (int j = 0; j < num_forces_; ++j) {
      for (int c = 0; c < 3; ++c) f_inputs(c, j) = force_offset_ + 3 * j + c;
    }
    auto friction = MakeFirstOrderKnotSet("fb_friction", sets_, f_inputs,
                                          FrictionPolygon{task_.friction}, /*affine=*/true);
    friction->SetBounds(
        Eigen::VectorXd::Constant(FrictionPolygon::kOutputSize * num_forces_, -kInf),
        Eigen::VectorXd::Zero(FrictionPolygon::kOutputSize * num_forces_));
    program_.AddConstraintSet(std::move(friction));
  }

  if (options_.voltage_envelope) {
    const a1::ActuatorModel& m = a1.actuator;
    VoltageEnvelope envelope;
    envelope.torque_gain = m.winding_resistance / (m.torque_constant * m.gear_ratio);
    envelope.speed_gain = m.gear_ratio * m.torque_constant;
    Eigen::MatrixXi v_inputs(36, num_intervals_);
    for (int k = 0; k < num_intervals_; ++k) {
      for (int r = 0; r < 12; ++r) {
        v_inputs(r, k) = tau_index(k) + r;
        v_inputs(12 + r, k) = v_index(k) + 6 + r;
        v_inputs(24 + r, k) = v_index(k + 1) + 6 + r;
      }
    }
    auto set = MakeFirstOrderKnotSet("fb_voltage", sets_, v_inputs, envelope, /*affine=*/true);
    const Eigen::VectorXd vmax = Eigen::VectorXd::Constant(24, m.max_voltage);
    set->SetBounds((-vmax).replicate(num_intervals_, 1), vmax.replicate(num_intervals_, 1));
    program_.AddConstraintSet(std::move(set));
  }
}

void FullBodyTranscription::AddGeometry() {
  if (!options_.clearance && !options_.self_collision) return;
  A1Geometry geometry;
  geometry.data = data_;
  std::vector<BodyPoint> points;
  std::vector<int> point_leg;  // index into foot_frames_ of the sphere's leg, -1 for the trunk
  std::vector<int> foot_point(foot_frames_.size(), -1), knee_point(foot_frames_.size(), -1);
  const int trunk = 1;
  for (const multibody::CollisionGeometry& c : model_.collisions) {
    if (c.type == multibody::GeometryType::kSphere) {
      int leg = -1;
      for (std::size_t f = 0; f < task_.feet.size(); ++f) {
        if (c.link.rfind(task_.feet[f] + "_", 0) == 0) leg = static_cast<int>(f);
      }
      if (leg < 0) continue;
      const bool is_foot = c.link == task_.feet[leg] + "_foot";
      (is_foot ? foot_point : knee_point)[leg] = static_cast<int>(points.size());
      points.push_back({c.body, c.placement.translation(), c.radius});
    } else if (c.body == trunk) {
      geometry.trunk_body = trunk;
      geometry.trunk_center = c.placement.translation();
      const Eigen::Vector3d half = 0.5 * c.size;
      const a1::A1Parameters a1;
      geometry.trunk_semi_axes =
          std::pow(3.0, 0.125) *
          (half + Eigen::Vector3d::Constant(a1.foot_radius + options_.self_collision_margin));
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d sign((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1,
                                   (corner & 4) ? 1 : -1);
        points.push_back(
            {trunk, c.placement.translation() + c.placement.rotation() * sign.cwiseProduct(half),
             0.0});
      }
    }
  }
  if (static_cast<int>(points.size()) != kGeometryPoints || foot_frames_.size() != 4) {
    Fail("the geometry constraints expect 4 knee spheres, 4 foot spheres and a trunk box");
  }
  for (int f = 0; f < 4; ++f) {
    if (foot_point[f] < 0 || knee_point[f] < 0) Fail("missing knee or foot sphere");
  }
  std::copy(points.begin(), points.end(), geometry.points.begin());
  // Neighbouring legs in FR, FL, RR, RL order: FR-FL, RR-RL, FR-RR, FL-RL.
  const std::array<std::array<int, 2>, 4> legs{{{0, 1}, {2, 3}, {0, 2}, {1, 3}}};
  Eigen::VectorXd pair_min(kGeometryPairs);
  int p = 0;
  for (const auto& lp : legs) {
    for (const int a : {knee_point[lp[0]], foot_point[lp[0]]}) {
      for (const int b : {knee_point[lp[1]], foot_point[lp[1]]}) {
        geometry.pairs[p] = {a, b};
        const double d = points[a].radius + points[b].radius + options_.self_collision_margin;
        pair_min[p++] = d * d;
      }
    }
  }
  for (int f = 0; f < 4; ++f) geometry.trunk_points[f] = foot_point[f];

  for (const Platform& platform : task_.platforms) {
    geometry.platforms.push_back({platform.center.x(), platform.center.y(), 0.5 * platform.size.x(),
                                  0.5 * platform.size.y(), platform.top()});
  }

  // Bounds per knot: each point at least the margin above the terrain under it.
  const int n = num_knots();
  Eigen::VectorXd lower(A1Geometry::kOutputSize * n), upper(A1Geometry::kOutputSize * n);
  upper.setConstant(kInf);
  Eigen::MatrixXi inputs(18, n);
  for (int k = 0; k < n; ++k) {
    geometry.knots.push_back(k);
    for (int r = 0; r < 18; ++r) inputs(r, k) = q_index(k) + r;
    const int row = A1Geometry::kOutputSize * k;
    lower.segment(row, kGeometryPoints)
        .setConstant(options_.clearance ? options_.clearance_margin : -kInf);
    for (int f = 0; f < 4; ++f) {
      // Stance feet sit on the terrain (held by fb_stance_feet); so does any foot at knot 0.
      if (InStance(k, f) || InStance(k - 1, f) || k == 0) lower[row + foot_point[f]] = -kInf;
    }
    lower.segment(row + kGeometryPoints, kGeometryPairs) =
        options_.self_collision ? pair_min : Eigen::VectorXd::Constant(kGeometryPairs, -kInf);
    lower.segment(row + kGeometryPoints + kGeometryPairs, kGeometryTrunk)
        .setConstant(options_.self_collision ? 1.0 : -kInf);
  }
  auto set = MakeNonlinearKnotSet(options_.exact_hessian, "fb_geometry", sets_, inputs,
                                  std::move(geometry));
  set->SetBounds(lower, upper);
  program_.AddConstraintSet(std::move(set));
}

void FullBodyTranscription::AddCosts() {
  const FullBodySettings& s = task_.full_body;
  TrackingCost tracking;
  tracking.data = data_;
  const int n = num_knots();
  Eigen::MatrixXi inputs(18, n - 1);
  // Weighted by each interval's share of time (full_body_costs.h); the terminal term is not.
  for (int k = 1; k < n; ++k) {
    tracking.knots.push_back(k);
    tracking.weights.push_back(k == n - 1 ? s.weight_terminal
                                          : s.weight_configuration * TimeShare(k - 1));
    for (int r = 0; r < 18; ++r) inputs(r, k - 1) = q_index(k) + r;
  }
  program_.AddCostTerm(std::make_unique<KnotCostTerm<TrackingCost, 18>>(
      "fb_tracking", sets_, inputs, std::move(tracking), options_.exact_hessian));
  Eigen::MatrixXi tau_inputs(12, num_intervals_);
  TorqueCost torque;
  for (int k = 0; k < num_intervals_; ++k) {
    for (int r = 0; r < 12; ++r) tau_inputs(r, k) = tau_index(k) + r;
    torque.weights.push_back(s.weight_torque * TimeShare(k));
  }
  program_.AddCostTerm(std::make_unique<KnotCostTerm<TorqueCost, 12>>(
      "fb_torque", sets_, tau_inputs, std::move(torque), options_.exact_hessian));
}

Eigen::VectorXd FullBodyTranscription::Configuration(const Eigen::VectorXd& x, int k) const {
  Eigen::VectorXd q = data_->Configuration<double>(k, x.segment<18>(q_index(k)));
  return q;
}

JointPlan FullBodyTranscription::KnotPlan(const Eigen::VectorXd& x) const {
  const int n = num_knots();
  const int nf = static_cast<int>(foot_frames_.size());
  JointPlan plan;
  plan.task = task_.name;
  plan.dt = options_.dt;
  plan.feet = task_.feet;
  plan.q.resize(model_.nq, n);
  plan.v.resize(model_.nv, n);
  plan.joint_torques.resize(12, n);
  plan.foot_positions.resize(3 * nf, n);
  plan.foot_velocities.resize(3 * nf, n);
  plan.contact_forces = Eigen::MatrixXd::Zero(3 * nf, n);
  plan.posing_time = plan_times_[num_intervals_ - pre_landing_];
  multibody::Data work(model_);
  for (int k = 0; k < n; ++k) {
    plan.q.col(k) = Configuration(x, k);
    plan.v.col(k) = x.segment<18>(v_index(k));
    plan.joint_torques.col(k) = x.segment<12>(tau_index(std::min(k, num_intervals_ - 1)));
    // Feet relative to their hips in the base frame: kinematics with the base at the identity.
    Eigen::VectorXd q_local = plan.q.col(k);
    q_local.head<7>() << 0, 0, 0, 0, 0, 0, 1;
    Eigen::VectorXd v_local = plan.v.col(k);
    v_local.head<6>().setZero();
    multibody::ForwardKinematics(model_, work, q_local, v_local);
    multibody::UpdateFramePlacements(model_, work);
    for (int f = 0; f < nf; ++f) {
      const int hip = model_.FrameIndex(task_.feet[f] + "_hip");
      plan.foot_positions.col(k).segment<3>(3 * f) =
          work.oMf[foot_frames_[f]].translation() - work.oMf[hip].translation();
      plan.foot_velocities.col(k).segment<3>(3 * f) =
          multibody::FrameVelocity(model_, work, foot_frames_[f],
                                   multibody::ReferenceFrame::kLocalWorldAligned)
              .head<3>();
      if (k < num_intervals_ && force_index(k, f) >= 0) {
        plan.contact_forces.col(k).segment<3>(3 * f) = x.segment<3>(force_index(k, f));
      }
    }
  }
  return plan;
}

JointPlan FullBodyTranscription::PlanFromSolution(const Eigen::VectorXd& x) const {
  JointPlan knots = KnotPlan(x);
  if (std::all_of(interval_dt_.begin(), interval_dt_.end(),
                  [this](double h) { return h == output_dt_; })) {
    knots.dt = output_dt_;  // which phase_dt may set for every phase
    return knots;
  }
  // Knot steps that differ by phase: every column on the grid of the smallest step, linearly
  // between the knots, as TrajectoryInterpolator reads a plan (so the controllers see the same
  // references); the base quaternion by normalized lerp on the knots' common hemisphere (each
  // knot's has w >= 0 from its reference, so a flip through 180° changes its sign).
  const auto matrices = [](auto& p) {
    return std::array{
        &p.q, &p.v, &p.joint_torques, &p.foot_positions, &p.foot_velocities, &p.contact_forces};
  };
  JointPlan plan = knots;
  plan.dt = output_dt_;
  const int samples = static_cast<int>(std::lround(plan_times_.back() / output_dt_)) + 1;
  const auto from = matrices(knots);
  const auto to = matrices(plan);
  for (Eigen::MatrixXd* m : to) m->resize(m->rows(), samples);
  int k = 0;
  for (int j = 0; j < samples; ++j) {
    const double t = j * output_dt_;
    while (k + 1 < num_intervals_ && plan_times_[k + 1] <= t + 1e-9 * output_dt_) ++k;
    const double u = std::clamp((t - plan_times_[k]) / interval_dt_[k], 0.0, 1.0);
    for (std::size_t m = 0; m < to.size(); ++m) {
      to[m]->col(j) = (1.0 - u) * from[m]->col(k) + u * from[m]->col(k + 1);
    }
    const Eigen::Vector4d q0 = knots.q.col(k).segment<4>(3);
    Eigen::Vector4d q1 = knots.q.col(k + 1).segment<4>(3);
    if (q0.dot(q1) < 0.0) q1 = -q1;
    plan.q.col(j).segment<4>(3) = ((1.0 - u) * q0 + u * q1).normalized();
  }
  return plan;
}

double FullBodyTranscription::MaxDynamicsResidual(const Eigen::VectorXd& x) const {
  const JointPlan plan = KnotPlan(x);
  multibody::Data work(model_);
  multibody::Matrix6X<double> jacobian(6, model_.nv);
  const bool com_step =
      options_.base_dynamics == FullBodyBaseDynamics::kMomentumBalance && options_.com_step;
  double worst = 0.0;
  for (int k = 0; k < num_intervals_; ++k) {
    const Eigen::VectorXd q = plan.q.col(k);
    const Eigen::VectorXd v = plan.v.col(k);
    const Eigen::VectorXd v_next = plan.v.col(k + 1);
    const double h = interval_dt_[k];
    const Eigen::VectorXd a = KnotAcceleration<double>(v, v_next, h, options_.world_frame_step);
    Eigen::VectorXd residual = multibody::Rnea(model_, work, q, v, a);
    residual.tail(12) -= plan.joint_torques.col(k);
    for (int i = 0; i < 12; ++i) {
      residual[6 + i] += data_->joint_damping * v_next[6 + i] +
                         data_->joint_coulomb * std::tanh(v_next[6 + i] / data_->coulomb_smoothing);
    }
    multibody::ForwardKinematics(model_, work, q);
    for (std::size_t f = 0; f < foot_frames_.size(); ++f) {
      if (!InStance(k, static_cast<int>(f))) continue;
      multibody::FrameJacobian(model_, work, foot_frames_[f],
                               multibody::ReferenceFrame::kLocalWorldAligned, jacobian);
      // The contact point's: the frame's origin moved by o = −depth·e_z, J_lin − [o]× J_ang.
      const Eigen::Vector3d offset(0.0, 0.0, -data_->contact_depth);
      const Eigen::Matrix3Xd point_jacobian =
          jacobian.topRows<3>() - math::Hat(offset) * jacobian.bottomRows<3>();
      residual -= point_jacobian.transpose() *
                  plan.contact_forces.col(k).segment<3>(3 * static_cast<int>(f));
    }
    // The knots' centroidal momenta and COMs (the momentum balance's and the COM step's).
    multibody::Vector6<double> momentum = multibody::Vector6<double>::Zero();
    multibody::Vector6<double> momentum_next = momentum;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    Eigen::Vector3d com_next = com;
    if (options_.base_dynamics == FullBodyBaseDynamics::kMomentumBalance) {
      // The base rows are the momentum balance: (h_{k+1} − h_k)/dt − m g − Σ_s wrench_s.
      momentum = multibody::CentroidalMomentum(model_, work, q, v);
      com = work.com;
      momentum_next = multibody::CentroidalMomentum(model_, work, plan.q.col(k + 1), v_next);
      com_next = work.com;
      multibody::Vector6<double> balance = (momentum_next - momentum) / h;
      balance.head<3>() -= model_.TotalMass() * model_.gravity;
      multibody::ForwardKinematics(model_, work, q);
      multibody::UpdateFramePlacements(model_, work);
      for (std::size_t f = 0; f < foot_frames_.size(); ++f) {
        if (!InStance(k, static_cast<int>(f))) continue;
        const Eigen::Vector3d force =
            plan.contact_forces.col(k).segment<3>(3 * static_cast<int>(f));
        balance.head<3>() -= force;
        balance.tail<3>() -=
            (data_->ContactPoint<double>(work.oMf[foot_frames_[f]].translation()) - com)
                .cross(force);
      }
      residual.head<6>() = balance;
    }
    worst = std::max(worst, residual.lpNorm<Eigen::Infinity>());
    const Eigen::VectorXd predicted = options_.world_frame_step
                                          ? KnotStepConfiguration(q, v_next, h, true)
                                          : multibody::Integrate(model_, q, v_next, h);
    Eigen::VectorXd step = multibody::Difference(model_, predicted, plan.q.col(k + 1));
    if (com_step) {
      // The base moves with the COM: c_{k+1} − c_k − h (l_k + l_{k+1}) / 2m, and the rest of the
      // step (orientation, joints) as above; Difference's first three rows are the base frame's.
      step.head<3>() =
          com_next - com -
          (0.5 * h / model_.TotalMass()) * (momentum.head<3>() + momentum_next.head<3>());
    }
    worst = std::max(worst, step.lpNorm<Eigen::Infinity>());
  }
  return worst;
}

}  // namespace caper::opt
