#include "optimization/full_body/analytic_dynamics_hessian.h"

#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "framework/math/so3.h"
#include "optimization/full_body/analytic_dynamics_jacobian.h"
#include "test/optimization/full_body/full_body_test_references.h"

namespace caper::opt {
namespace {

constexpr int kU = AnalyticDynamicsHessian::kDirections;
constexpr int kKnotU = AnalyticDynamicsHessian::kKnotDirections;
constexpr int kForceRow = kU + kFbVelocitySize;  // the first foot's force rows

// The RNEA input of direction d of u = [δ; q_j; v_k; ω_{k+1}], and of Hessian row w (-1: u's
// ω_{k+1} rows, which stay zero; ω_{k+1}'s rows are its v_{k+1} rows).
int InputOfDirection(int d) {
  return d < 15 ? 3 + d : d < kKnotU ? 18 + (d - 15) : 39 + (d - kKnotU);
}
int InputOfRow(int w) { return w < kKnotU ? 3 + w : w < kU ? -1 : 36 + (w - kU); }

// λᵀ∂y/∂(input) of the residual RNEA [+ friction] − J_s(q)ᵀF for one stance foot, in the local
// order of the RNEA inputs [p (3); δ; q_j; v_k; v_{k+1} (18)] and then F (3).
Eigen::VectorXd ContractedGradient(const AnalyticDynamicsJacobian& jacobian, int foot_frame,
                                   const Eigen::Matrix<double, 54, 1>& in,
                                   const Eigen::Vector3d& force,
                                   const AnalyticDynamicsHessian::Multipliers& lambda) {
  AnalyticDynamicsJacobian::Residual y;
  AnalyticDynamicsJacobian::RneaJacobian rnea;
  AnalyticDynamicsJacobian::ContactJacobian contact;
  jacobian.Rnea(0, in, y, rnea);
  jacobian.Contact(foot_frame, force, y, contact);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(57);
  g.head<54>() = rnea.transpose() * lambda;
  g.head<18>() -= contact.leftCols<18>().transpose() * lambda;
  g.tail<3>() = -contact.rightCols<3>().transpose() * lambda;
  return g;
}

// The Hessian rows against central differences of the exact first derivatives (Jᵀλ) at random
// knots: a large reference rotation, δ up to 0.5 rad, jump-sized speeds, joint friction.
TEST(AnalyticDynamicsHessianTest, RowsMatchDifferencesOfTheAnalyticJacobian) {
  const multibody::Model model = testing::A1Model();
  auto data = std::make_shared<FullBodyKnotData>();
  data->model = &model;
  data->dt = 0.01;
  data->joint_damping = 0.01;
  data->joint_coulomb = 0.2;
  data->contact_depth = 0.02;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  data->reference_rotation.push_back(math::Exp(Eigen::Vector3d(1.2, -0.7, 2.1)));
  data->reference_quaternion.push_back(math::RotationToQuaternion(data->reference_rotation[0]));
  const AnalyticDynamicsJacobian jacobian(data);
  AnalyticDynamicsHessian hessian(data);
  const int foot = model.FrameIndex("RL_foot");
  const double h = 1e-6;
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::Matrix<double, 54, 1> in;
    for (int i = 0; i < 54; ++i) in[i] = u(rng);
    in.segment<3>(3) *= 0.5;
    in.segment<36>(18) *= 8.0;
    in.segment<18>(36) *= 0.01;  // joint speeds within the Coulomb smoothing's curvature
    const Eigen::Vector3d force(20.0 * u(rng), 20.0 * u(rng), 60.0 + 20.0 * u(rng));
    AnalyticDynamicsHessian::Multipliers lambda;
    for (int r = 0; r < 18; ++r) lambda[r] = u(rng);
    hessian.Rnea(0, in, lambda);
    hessian.AddContact(0, foot, force, lambda);
    const AnalyticDynamicsHessian::Rows& rows = hessian.rows();

    // Column d of the Hessian (direction u_d) and the rows of v_{k+1} and F against it.
    double worst = 0.0;
    for (int d = 0; d < kU; ++d) {
      const int input = InputOfDirection(d);
      Eigen::Matrix<double, 54, 1> plus = in, minus = in;
      plus[input] += h;
      minus[input] -= h;
      const Eigen::VectorXd fd = (ContractedGradient(jacobian, foot, plus, force, lambda) -
                                  ContractedGradient(jacobian, foot, minus, force, lambda)) /
                                 (2.0 * h);
      EXPECT_LT(fd.head<3>().cwiseAbs().maxCoeff(), 1e-5) << "p has a second derivative";
      for (int w = 0; w < kU + kFbVelocitySize; ++w) {
        const int i = InputOfRow(w);
        const double expected = i < 0 ? 0.0 : fd[i];
        worst = std::max(worst, std::abs(rows(w, d) - expected) / (1.0 + std::abs(expected)));
      }
      for (int c = 0; c < 3; ++c) {
        const double e = std::abs(rows(kForceRow + c, d) - fd[54 + c]);
        worst = std::max(worst, e / (1.0 + std::abs(fd[54 + c])));
      }
    }
    EXPECT_LT(worst, 1e-5) << "trial " << trial;
    // The u block of a Hessian is symmetric (rows and columns come from different passes).
    const Eigen::MatrixXd block = rows.topLeftCorner<kKnotU, kKnotU>();
    EXPECT_LT((block - block.transpose()).cwiseAbs().maxCoeff(), 1e-8);

    // The joint speeds of v_{k+1}: only the friction's diagonal (checked along each speed).
    for (int i = 0; i < kFbJoints; ++i) {
      Eigen::Matrix<double, 54, 1> plus = in, minus = in;
      plus[36 + 6 + i] += h;
      minus[36 + 6 + i] -= h;
      const Eigen::VectorXd fd = (ContractedGradient(jacobian, foot, plus, force, lambda) -
                                  ContractedGradient(jacobian, foot, minus, force, lambda)) /
                                 (2.0 * h);
      EXPECT_NEAR(hessian.friction_diagonal()[i], fd[36 + 6 + i],
                  1e-5 * (1.0 + std::abs(fd[36 + 6 + i])));
      EXPECT_NE(hessian.friction_diagonal()[i], 0.0);
    }
  }
}

TEST(AnalyticDynamicsHessianTest, MoreThanFourFeetThrow) {
  const multibody::Model model = testing::A1Model();
  auto data = std::make_shared<FullBodyKnotData>();
  data->model = &model;
  data->reference_quaternion.push_back(Eigen::Vector4d(0.0, 0.0, 0.0, 1.0));
  AnalyticDynamicsHessian hessian(data);
  const AnalyticDynamicsHessian::Multipliers lambda = AnalyticDynamicsHessian::Multipliers::Ones();
  hessian.Rnea(0, AnalyticDynamicsHessian::Input::Zero(), lambda);
  EXPECT_THROW(hessian.AddContact(4, model.FrameIndex("FR_foot"), Eigen::Vector3d::Zero(), lambda),
               std::invalid_argument);
}

}  // namespace
}  // namespace caper::opt
