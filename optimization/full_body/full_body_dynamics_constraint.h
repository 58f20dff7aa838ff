#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "optimization/full_body/analytic_dynamics_hessian.h"
#include "optimization/full_body/analytic_dynamics_jacobian.h"
#include "optimization/full_body/dynamics_residual.h"
#include "optimization/nlp/autodiff_function.h"
#include "optimization/nlp/constraint_set.h"

namespace caper::opt {

/// The dynamics (4) per interval k (see dynamics_residual.h):
///   RNEA(q_k, v_k, a_k) [+ friction] − S τ_k − Σ_s J_s(q_k)ᵀ F_s,k = 0,
/// all 18 rows, or (Rows::kJoints) only the 12 joint rows, when CentroidalMomentumConstraint
/// stands for the base rows;
/// with exact first derivatives: by hand (analytic_dynamics_jacobian.h, the default) or, as the
/// reference, the RNEA part by AutoDiff over its 54 inputs and each foot's contact term by AutoDiff
/// over its 21; −S τ_k exactly. With exact_hessian, also the Hessian of λᵀg per interval
/// (AnalyticDynamicsHessian; per knot the pairs within [δ_k; q_j,k; v_k], those of v_{k+1} and of
/// each force with [δ_k; q_j,k], and the joint speeds' diagonal of v_{k+1}). x_local is the
/// full-body x (all four variable sets, so local indices are global).
class FullBodyDynamicsConstraint final : public ConstraintSet {
 public:
  enum class JacobianMethod { kAnalytic, kAutoDiff };
  enum class Rows { kAll, kJoints };

  struct Knot {
    int interval = 0;
    int q = 0, v = 0, v_next = 0, tau = 0;  // first indices of x_k, v_k, v_{k+1}, τ_k
    std::vector<int> foot_frames;           // stance feet
    std::vector<int> forces;                // first index of each foot's F
  };

  FullBodyDynamicsConstraint(std::string name, std::vector<std::string> variable_sets,
                             std::shared_ptr<const FullBodyKnotData> data, std::vector<Knot> knots,
                             JacobianMethod method = JacobianMethod::kAnalytic,
                             bool exact_hessian = false, Rows rows = Rows::kAll);

  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                Eigen::Ref<Eigen::VectorXd> g) const override;
  SparsityPattern JacobianPattern() const override;
  void EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                        Eigen::Ref<Eigen::VectorXd> values) const override;
  bool HasHessian() const override { return exact_hessian_; }
  SparsityPattern HessianPattern() const override;
  void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                       const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       Eigen::Ref<Eigen::VectorXd> values) const override;

 private:
  using Rnea = AutoDiffFunction<InverseDynamicsResidual, 54, 18>;
  using Contact = AutoDiffFunction<ContactGeneralizedForce, 21, 18>;
  void GatherRnea(const Eigen::Ref<const Eigen::VectorXd>& x, const Knot& knot) const;
  void GatherContact(const Eigen::Ref<const Eigen::VectorXd>& x, const Knot& knot, int s) const;

  void WriteJacobian(const Knot& knot, int j, bool analytic,
                     const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Index& v,
                     Eigen::Ref<Eigen::VectorXd> values) const;

  std::vector<Knot> knots_;
  JacobianMethod method_;
  int first_row_;                   // 0, or 6 with Rows::kJoints
  int rows_;                        // rows per interval, 18 − first_row_
  std::vector<int> contact_entry_;  // first ContactGeneralizedForce entry of each knot
  Rnea rnea_;
  Contact contact_;
  AnalyticDynamicsJacobian analytic_;
  bool exact_hessian_;
  std::unique_ptr<AnalyticDynamicsHessian> hessian_;  // with exact_hessian
  mutable Rnea::Input rnea_in_;
  mutable Contact::Input contact_in_;
  mutable Rnea::Output out_, contact_out_;
  std::unique_ptr<Rnea::Jacobian> rnea_jac_ = std::make_unique<Rnea::Jacobian>();
  std::unique_ptr<Contact::Jacobian> contact_jac_ = std::make_unique<Contact::Jacobian>();
};

}  // namespace caper::opt
