#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/multibody/data.h"
#include "optimization/full_body/centroidal_momentum_residual.h"
#include "optimization/nlp/autodiff_function.h"
#include "optimization/nlp/constraint_set.h"

namespace caper::opt {

/// The centroidal momentum balance per interval k, 6 rows (centroidal_momentum_residual.h):
///   (h_{k+1} − h_k)/dt − [m g; 0] − Σ_s [F_s; (p_s − c_k) × F_s] = 0,
/// the base rows of the dynamics (4) when FullBodyDynamicsConstraint keeps only its joint rows;
/// with com_step 3 more, the COM's trapezoid step
///   c_{k+1} − c_k − dt (l_k + l_{k+1}) / (2m) = 0,
/// for the configuration update's base-position rows (IntegrationResidual::base_position off).
/// Rows per interval: the balance's 6, then the step's 3.
/// Exact first derivatives: ∂[h; c]/∂x_k by AutoDiff over the knot's 18 coordinates,
/// ∂h/∂v_k = A_g(q_k) (each knot's once, shared by its two intervals), each stance foot's wrench
/// in closed form (ContactWrench::ValueAndJacobian). x_local is the full-body x (local indices are
/// global).
class CentroidalMomentumConstraint final : public ConstraintSet {
 public:
  struct Knot {
    int interval = 0;
    int q = 0, v = 0, q_next = 0, v_next = 0;  // first indices of x_k, v_k, x_{k+1}, v_{k+1}
    std::vector<int> foot_frames;              // stance feet
    std::vector<int> forces;                   // first index of each foot's F
  };

  CentroidalMomentumConstraint(std::string name, std::vector<std::string> variable_sets,
                               std::shared_ptr<const FullBodyKnotData> data,
                               std::vector<Knot> knots, bool com_step = false);

  int rows_per_interval() const { return rows_; }

  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                Eigen::Ref<Eigen::VectorXd> g) const override;
  SparsityPattern JacobianPattern() const override;
  void EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                        Eigen::Ref<Eigen::VectorXd> values) const override;

 private:
  using Momentum = AutoDiffFunction<KnotMomentum, 18, 9>;
  using Wrench = AutoDiffFunction<ContactWrench, 21, 6>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  using Vector9 = Eigen::Matrix<double, 9, 1>;
  using Jacobian6 = Eigen::Matrix<double, 6, 18>;
  using Jacobian9 = Eigen::Matrix<double, 9, 18>;
  /// [h; c], ∂[h; c]/∂x, ∂h/∂v at transcription knot k with coordinates at x[q], velocity at
  /// x[v]; the derivatives only if jx is not null.
  void KnotTerms(const Eigen::Ref<const Eigen::VectorXd>& x, int k, int q, int v, Vector9& hc,
                 Jacobian9* jx, Jacobian6* jv) const;
  void GatherWrench(const Eigen::Ref<const Eigen::VectorXd>& x, const Knot& knot, int s) const;

  std::shared_ptr<const FullBodyKnotData> data_;
  std::vector<Knot> knots_;
  int rows_ = 6;
  std::vector<int> wrench_entry_;  // first ContactWrench entry of each knot
  Momentum momentum_;
  Wrench wrench_;
  mutable Eigen::Matrix<double, 18, 1> velocity_;  // KnotMomentum reads it
  mutable Momentum::Input x_in_;
  mutable Wrench::Input wrench_in_;
  mutable Vector9 h0_, h1_;
  mutable Vector6 out_, wrench_out_;
  mutable Jacobian9 jx0_, jx1_;
  mutable Jacobian6 jv0_, jv1_;
  mutable multibody::Data work_;  // A_g in double
  std::unique_ptr<Wrench::Jacobian> wrench_jac_ = std::make_unique<Wrench::Jacobian>();
};

}  // namespace caper::opt
