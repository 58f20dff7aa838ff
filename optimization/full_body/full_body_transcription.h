#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/multibody/model.h"
#include "optimization/full_body/dynamics_residual.h"
#include "optimization/full_body/full_body_options.h"
#include "optimization/full_body/full_body_reference.h"
#include "optimization/full_body/joint_plan.h"
#include "optimization/jump_task/jump_task.h"
#include "optimization/nlp/program.h"

namespace caper::opt {

/// Problem (5) of §II-C on the multibody model, transcribed at a knot step dt_i per phase (the
/// task's full_body.dt, or its phase_dt where given; one step for all when the caller sets
/// FullBodyOptions::dt).
///
/// Knots k = 0..N, N = Σ_i N_i with N_i = max(1, round(T_i/dt_i)) from the SRB timings; the SRB
/// reference is rescaled to the rounded phase times (knot m of phase i reads the reference at
/// t = Σ_{j<i} T_j + (m/N_i)·T_i). Interval k (from knot k to k+1) belongs to the phase that holds
/// it; its stance feet are that phase's.
///
/// Variables (four sets, in this order in x): "fb_q" the knot coordinates x_k (18 per knot:
/// base position, δ_k with R_k = R_ref,k Exp(δ_k), 12 joints), "fb_v" v_k (18 per knot, the
/// model's tangent: base linear and angular velocity in the base frame, joint rates), "fb_tau"
/// τ_k (12 per interval), "fb_force" F_s,k (3 per stance foot per interval, world frame).
///
/// Constraints: the dynamics (4) per interval (dynamics_residual.h) and the configuration update
/// (integration_residual.h; with the momentum balance and FullBodyOptions::com_step, the base
/// position by the COM's trapezoid step, centroidal_momentum_residual.h); each stance foot held at
/// its contact point (plus the foot radius) at both knots of every interval it is in stance over
/// (this fixes the initial configuration q_0 together with δ_0 = 0 and the COM row below); v_0 = 0;
/// the initial COM at the reference's; the pre-landing configuration q_j,k = q_N^d, q̇_j,k = 0 for k
/// ∈ [N − a, N] (which includes the final configuration, q_j,N = q_N^d); the final base near the
/// SRB touchdown pose (COM and δ_N within FullBodyOptions' tolerances: the base part of the paper's
/// q_N = q_N^d); joint position limits, |q̇_j| ≤ q̇_max, |τ| ≤ τ_max (model limits); the friction
/// cone (its inscribed octagon, contact_force_limits.h) and F_min ≤ F_z ≤ F_max; optionally the voltage envelope; clearance of the links from
/// the terrain and self-collision (link_geometry.h).
///
/// Cost (5): Σ_{k=1}^{N−1} ε_q(|c_k − p_ref,k|² + |δ_k|² + |q_j,k − q_N^d|²) + ε_τ Σ_k |τ_k|²
/// + ε_N(|c_N − p_ref,N|² + |δ_N|² + |q_j,N − q_N^d|²). The initial guess follows the reference
/// (paper: q_ref as the initial guess; FullBodyOptions::initial_guess): R = R_ref and the COM on
/// p_ref, with the stance legs by inverse kinematics on their contact points and the flight legs
/// moving to q_N^d (kLegInverseKinematics), or with every joint at q_N^d (kFinalJoints).
class FullBodyTranscription {
 public:
  /// Throws std::invalid_argument on an inconsistent reference or task (naming it), a model that
  /// is not a floating base with 12 joints, unknown feet, or feet that touch down again after
  /// lifting off (the transcription ends before landing).
  FullBodyTranscription(const multibody::Model& model, const JumpTask& task,
                        const FullBodyReference& reference, const FullBodyOptions& options);

  Program& program() { return program_; }
  const multibody::Model& model() const { return model_; }
  int num_intervals() const { return num_intervals_; }  // N
  int num_knots() const { return num_intervals_ + 1; }
  double dt() const { return options_.dt; }  // the base step (phases without phase_dt)
  /// dt_k of interval k = 0..N−1 (its phase's step).
  double interval_dt(int k) const { return interval_dt_[k]; }
  const std::vector<int>& phase_knots() const { return phase_knots_; }  // N_i
  int pre_landing_knots() const { return pre_landing_; }
  /// Phase of interval k (k = 0..N−1); the last phase for k = N.
  int PhaseOfInterval(int k) const;
  bool InStance(int k, int foot) const;
  const FullBodyKnotData& knot_data() const { return *data_; }

  /// Global indices into x.
  int q_index(int k) const { return q_offset_ + 18 * k; }
  int v_index(int k) const { return v_offset_ + 18 * k; }
  int tau_index(int k) const { return tau_offset_ + 12 * k; }
  /// -1 if the foot is not in stance over interval k.
  int force_index(int k, int foot) const { return force_index_[k][foot]; }

  /// The model configuration (nq, quaternion) of knot k at x.
  Eigen::VectorXd Configuration(const Eigen::VectorXd& x, int k) const;
  /// The plan the controllers consume, at x (τ at knot N repeats τ_{N−1}; forces at knot N are
  /// zero; posing_time = the time of knot N − a). With steps that differ by phase it is sampled
  /// at the smallest, linearly between the knots (as TrajectoryInterpolator reads it).
  JointPlan PlanFromSolution(const Eigen::VectorXd& x) const;
  /// The same with one column per knot (JointPlan::dt is then the base step only).
  JointPlan KnotPlan(const Eigen::VectorXd& x) const;
  /// The worst residual of (4) (its base rows as the momentum balance with kMomentumBalance) and
  /// of the integration step at x (its base position as the COM step with com_step), recomputed in
  /// double from the plan with the model's RNEA, FrameJacobian and CentroidalMomentum (independent
  /// of the transcription's functors).
  double MaxDynamicsResidual(const Eigen::VectorXd& x) const;

 private:
  void BuildSchedule(const FullBodyReference& reference);
  void AddVariables(const FullBodyReference& reference);
  /// FullBodyInitialGuess::kLegInverseKinematics: overwrites the guesses of all four sets (sizes
  /// as in AddVariables; the caller clamps q and v to their bounds).
  void LegInverseKinematicsGuess(const FullBodyReference& reference, Eigen::VectorXd& q_init,
                                 Eigen::VectorXd& v_init, Eigen::VectorXd& tau_init,
                                 Eigen::VectorXd& f_init) const;
  void AddDynamics();
  void AddStanceAndContact(const FullBodyReference& reference);
  void AddGeometry();
  void AddCosts();
  /// dt_k / dt: interval k's weight in the cost sums (full_body_costs.h).
  double TimeShare(int k) const { return interval_dt_[k] / options_.dt; }

  const multibody::Model& model_;
  JumpTask task_;
  FullBodyOptions options_;
  std::shared_ptr<FullBodyKnotData> data_;
  Program program_;
  std::vector<std::string> sets_;
  std::vector<int> foot_frames_;
  std::vector<int> phase_knots_;
  std::vector<int> interval_phase_;
  std::vector<double> phase_dt_;          // dt_i per phase
  std::vector<double> interval_dt_;       // dt_k per interval
  std::vector<double> plan_times_;        // the plan's time of each knot (k = 0..N)
  double output_dt_ = 0.0;                // the plan's sample step: the smallest dt_i
  std::vector<double> knot_times_;        // the reference time each knot reads (k = 0..N)
  std::vector<std::vector<int>> stance_;  // per phase
  std::vector<std::vector<int>> force_index_;
  int num_intervals_ = 0;
  int pre_landing_ = 0;
  int q_offset_ = 0, v_offset_ = 0, tau_offset_ = 0, force_offset_ = 0, num_forces_ = 0;
  Eigen::VectorXd initial_guess_;
};

}  // namespace caper::opt
