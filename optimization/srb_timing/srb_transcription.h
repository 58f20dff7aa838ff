#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/contact/terrain.h"
#include "optimization/jump_task/jump_task.h"
#include "optimization/nlp/program.h"
#include "optimization/srb_timing/srb_knot_trajectory.h"
#include "optimization/srb_timing/srb_timing_options.h"

namespace caper::opt {

/// Problem (2) of the paper as a Program: contact-timing and trajectory optimization of the single
/// rigid body (1a)-(1c) over a fixed contact schedule.
///
/// Knots k = 0..N (N = Σ N_i intervals); interval k lies in phase i(k) and lasts dt_k = T_i / N_i.
/// Variables (each kind one variable set, in this order):
///   p_k, v_k (COM, world), R_k (9, column-major, body to world), Ω_k (body), L_k = R_k I_b Ω_k
///   (world angular momentum, an auxiliary); per interval the rotation increment θ_k of (2f)
///   (an auxiliary), F_k = Σ f, A_k = Σ p_f × f (auxiliaries,
///   zero in flight); per interval and stance foot the force f (scaled by the weight m|g|; none
///   for swing feet); per foot and stance *run* (consecutive phases in contact) one foot position;
///   per phase T_i.
/// Constraints: (2a) p_0, R_0, v_0 = 0, Ω_0 = 0 and the stance feet of runs starting at k = 0
/// (at p_0 + R_0 c̄, on the surface) fixed by bounds; (2b) p_N fixed, R_N by FinalRotation; (2c)
/// FootSphere for stance feet at every knot of their run; (2d) friction cone, f_z in [f_min,
/// f_max], swing clearance, COM height above the terrain (under the initial guess) +
/// min_body_clearance; (2e) TranslationDefect (exact under held forces), MomentumDefect (exact),
/// MomentumDefinition, WrenchSumConstraint; (2f) RotationIncrement and RotationStep; (2g) Σ T_i in
/// [T_min, T_max]. Cost: Σ_{k>=1} ε_Ω |Ω_k|² + ε_R |log(R_ref,kᵀR_k)^∨|² + Σ ε_f |f|² dt_k (per
/// second, see IntervalForceCost; per knot as printed in (2) with !force_cost_per_second), R_ref,k
/// = R_0 Exp(s_k φ). s_k spreads φ over the push and the flight at the initial durations: 0 until
/// the last stance phase before the final flight, quadratic over that phase (spin-up), linear in
/// the flight (the paper interpolates linearly over all knots, which makes the body turn while all
/// feet stand). Stance feet are on a horizontal surface: their height is fixed at the terrain
/// height (at the guessed position) + the foot radius; later runs keep x, y free. Swing feet are
/// not variables.
///
/// Initial guess: with a final flight, the COM still over the start stance, a short push over the
/// last stance phase and the ballistic arc from lift-off to the target (otherwise linear from start
/// to target plus a ballistic arc over each flight phase); R_k = R_ref,k, Ω_k = φ ṡ_k, weight
/// shared among stance feet, T_i = initial durations. The terrain under the guess sets the COM
/// clearance and swing-clearance heights, so the guess must not cross a platform.
class SrbTranscription {
 public:
  /// Throws std::invalid_argument on an inconsistent task (no phases, a phase with no knots or bad
  /// durations, an unknown stance foot, a foot without workspace, bad total-time bounds).
  SrbTranscription(const JumpTask& task, const SrbTimingOptions& options);
  SrbTranscription(const SrbTranscription&) = delete;
  SrbTranscription& operator=(const SrbTranscription&) = delete;

  Program& program() { return program_; }
  int num_intervals() const { return static_cast<int>(interval_phase_.size()); }
  const std::vector<int>& phase_knots() const { return phase_knots_; }
  bool taylor() const { return taylor_; }

  /// The knot trajectory of x (forces unscaled, N).
  SrbKnotTrajectory Extract(const Eigen::VectorXd& x) const;
  /// Per interval, θ_k = dt_k |ω̄_k|: the rotation angle of each (2f) step at x.
  std::vector<double> StepAngles(const Eigen::VectorXd& x) const;
  /// T_i at x.
  std::vector<double> Durations(const Eigen::VectorXd& x) const;

 private:
  struct StanceRun {
    int foot = 0;
    int first_knot = 0;  // inclusive
    int last_knot = 0;   // inclusive (the lift-off knot)
    int index = 0;       // first variable index of its position
  };

  int P(int k) const { return off_p_ + 3 * k; }
  int V(int k) const { return off_v_ + 3 * k; }
  int R(int k) const { return off_R_ + 9 * k; }
  int W(int k) const { return off_w_ + 3 * k; }
  int L(int k) const { return off_L_ + 3 * k; }
  int Theta(int k) const { return off_theta_ + 3 * k; }
  int F(int k) const { return off_F_ + 3 * k; }
  int A(int k) const { return off_A_ + 3 * k; }
  int Tv(int phase) const { return off_T_ + phase; }
  bool Stance(int phase, int foot) const { return stance_[phase][foot] != 0; }
  void BuildGuess(const JumpTask& task);
  void AddVariables(const JumpTask& task);
  void AddConstraints(const JumpTask& task);
  void AddCosts(const JumpTask& task);

  SrbTimingOptions options_;
  bool taylor_ = false;
  std::vector<std::string> feet_;
  std::vector<FootWorkspace> workspaces_;  // per foot, in feet_ order
  std::vector<std::vector<char>> stance_;  // [phase][foot]
  std::vector<int> phase_knots_;           // N_i (scaled)
  std::vector<int> interval_phase_;
  contact::Terrain terrain_;
  double force_scale_ = 1.0;
  Eigen::Matrix3d start_rotation_;
  Eigen::Vector3d rotation_vector_;  // φ

  // Initial guess per knot.
  std::vector<double> guess_times_;
  Eigen::Matrix3Xd guess_p_, guess_v_, guess_w_;
  std::vector<Eigen::Matrix3d> guess_R_;
  std::vector<Eigen::Matrix3d> reference_R_;

  std::vector<StanceRun> runs_;
  std::vector<std::vector<int>> force_index_;  // [interval][foot], -1 for swing
  std::vector<std::vector<int>> run_of_;       // [interval][foot], -1 for swing

  std::vector<std::string> set_names_;
  int off_p_ = 0, off_v_ = 0, off_R_ = 0, off_w_ = 0, off_L_ = 0, off_theta_ = 0, off_F_ = 0,
      off_A_ = 0, off_f_ = 0, off_foot_ = 0, off_T_ = 0, num_variables_ = 0;
  Program program_;
};

}  // namespace caper::opt
