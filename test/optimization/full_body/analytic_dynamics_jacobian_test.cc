#include "optimization/full_body/analytic_dynamics_jacobian.h"

#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "framework/math/so3.h"
#include "models/a1/a1_parameters.h"
#include "optimization/full_body/full_body_dynamics_constraint.h"
#include "optimization/nlp/autodiff_function.h"
#include "test/optimization/full_body/full_body_test_references.h"

namespace caper::opt {
namespace {

// Random knots: a large base rotation in the reference, δ up to 0.5 rad (series and closed form
// of J_r), joints and velocities of a jump's size.
struct Fixture {
  explicit Fixture(double damping, double coulomb) : model(testing::A1Model()) {
    auto d = std::make_shared<FullBodyKnotData>();
    d->model = &model;
    d->dt = 0.01;
    d->joint_damping = damping;
    d->joint_coulomb = coulomb;
    d->contact_depth = 0.02;  // the contact point below the foot centre, as in the transcription
    std::mt19937 rng(11);
    std::normal_distribution<double> n(0.0, 1.0);
    for (int k = 0; k < kKnots; ++k) {
      const Eigen::Vector3d w(2.0 * n(rng), 2.0 * n(rng), 2.0 * n(rng));
      d->reference_rotation.push_back(math::Exp(w));
      d->reference_quaternion.push_back(math::RotationToQuaternion(d->reference_rotation.back()));
    }
    data = d;
  }

  Eigen::Matrix<double, 54, 1> RandomInput(std::mt19937& rng, int k) const {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::Matrix<double, 54, 1> in;
    for (int i = 0; i < 54; ++i) in[i] = u(rng);
    in.segment<3>(0) *= 0.5;
    in.segment<3>(3) *= (k == 0 ? 1e-4 : 0.5);  // the series branch of J_r at knot 0
    in.segment<36>(18) *= 8.0;
    return in;
  }

  static constexpr int kKnots = 6;
  multibody::Model model;
  std::shared_ptr<const FullBodyKnotData> data;
};

double MaxRelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return ((a - b).array().abs() / (1.0 + b.array().abs())).maxCoeff();
}

TEST(AnalyticDynamicsJacobianTest, RneaMatchesAutoDiffOnRandomKnots) {
  for (const double friction : {0.0, 0.3}) {
    const Fixture fx(friction, friction);
    InverseDynamicsResidual f;
    f.data = fx.data;
    for (int k = 0; k < Fixture::kKnots; ++k) f.knots.push_back(k);
    const AutoDiffFunction<InverseDynamicsResidual, 54, 18> reference(f);
    const AnalyticDynamicsJacobian analytic(fx.data);
    std::mt19937 rng(3);
    for (int k = 0; k < Fixture::kKnots; ++k) {
      const Eigen::Matrix<double, 54, 1> in = fx.RandomInput(rng, k);
      Eigen::Matrix<double, 18, 1> y_ad, y;
      Eigen::Matrix<double, 18, 54> jac_ad, jac;
      reference.ValueAndJacobian(k, in, y_ad, jac_ad);
      analytic.Rnea(k, in, y, jac);
      EXPECT_LT(MaxRelativeError(y, y_ad), 1e-10) << "knot " << k;
      EXPECT_LT(MaxRelativeError(jac, jac_ad), 1e-8)
          << "knot " << k << ", friction " << friction << "\n"
          << (jac - jac_ad);
    }
  }
}

TEST(AnalyticDynamicsJacobianTest, ContactMatchesAutoDiffOnRandomKnotsForEveryFoot) {
  const Fixture fx(0.0, 0.0);
  const a1::A1Parameters a1;
  ContactGeneralizedForce f;
  f.data = fx.data;
  std::vector<int> frames;
  for (int k = 0; k < Fixture::kKnots; ++k) {
    for (const auto name : a1.foot_frames) {
      f.knots.push_back(k);
      f.foot_frames.push_back(fx.model.FrameIndex(std::string(name)));
    }
  }
  const AutoDiffFunction<ContactGeneralizedForce, 21, 18> reference(f);
  const AnalyticDynamicsJacobian analytic(fx.data);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int entry = 0;
  for (int k = 0; k < Fixture::kKnots; ++k) {
    const Eigen::Matrix<double, 54, 1> in = fx.RandomInput(rng, k);
    Eigen::Matrix<double, 18, 1> y_rnea;
    Eigen::Matrix<double, 18, 54> jac_rnea;
    analytic.Rnea(k, in, y_rnea, jac_rnea);  // sets the placements of x_k
    for (std::size_t foot = 0; foot < a1.foot_frames.size(); ++foot, ++entry) {
      Eigen::Matrix<double, 21, 1> cin;
      cin.head<18>() = in.head<18>();
      cin.tail<3>() << 40.0 * u(rng), 40.0 * u(rng), 100.0 * (1.0 + u(rng));
      Eigen::Matrix<double, 18, 1> y_ad, y;
      Eigen::Matrix<double, 18, 21> jac_ad, jac;
      reference.ValueAndJacobian(entry, cin, y_ad, jac_ad);
      analytic.Contact(f.foot_frames[entry], cin.tail<3>(), y, jac);
      EXPECT_LT(MaxRelativeError(y, y_ad), 1e-10) << "knot " << k << " foot " << foot;
      EXPECT_LT(MaxRelativeError(jac, jac_ad), 1e-8) << "knot " << k << " foot " << foot << "\n"
                                                     << (jac - jac_ad);
    }
  }
}

// The whole constraint block: analytic and AutoDiff Jacobian values agree entry by entry.
TEST(AnalyticDynamicsJacobianTest, ConstraintSetJacobianMatchesAutoDiffPath) {
  const Fixture fx(0.1, 0.2);
  const a1::A1Parameters a1;
  // Variables: x_k (18) for k = 0..2, v_k (18) for k = 0..2, τ_k (12) for k = 0, 1, forces.
  std::vector<FullBodyDynamicsConstraint::Knot> knots(2);
  for (int k = 0; k < 2; ++k) {
    knots[k].interval = k;
    knots[k].q = 18 * k;
    knots[k].v = 54 + 18 * k;
    knots[k].v_next = 54 + 18 * (k + 1);
    knots[k].tau = 108 + 12 * k;
  }
  for (int s = 0; s < 3; ++s) {  // three stance feet at knot 1
    knots[1].foot_frames.push_back(fx.model.FrameIndex(std::string(a1.foot_frames[s])));
    knots[1].forces.push_back(132 + 3 * s);
  }
  using Method = FullBodyDynamicsConstraint::JacobianMethod;
  const FullBodyDynamicsConstraint analytic("a", {"x"}, fx.data, knots, Method::kAnalytic);
  const FullBodyDynamicsConstraint autodiff("b", {"x"}, fx.data, knots, Method::kAutoDiff);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd x(141);
  for (int i = 0; i < x.size(); ++i) x[i] = u(rng);
  x.segment<54>(54) *= 5.0;
  x.tail<9>() *= 80.0;
  const auto nnz = static_cast<Eigen::Index>(analytic.JacobianPattern().size());
  Eigen::VectorXd a(nnz), b(nnz);
  analytic.EvaluateJacobian(x, a);
  autodiff.EvaluateJacobian(x, b);
  EXPECT_LT(MaxRelativeError(a, b), 1e-8);
}

}  // namespace
}  // namespace caper::opt
