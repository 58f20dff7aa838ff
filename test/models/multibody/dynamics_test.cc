// RNEA, CRBA, ABA: consistency with each other, with energy, with a closed-form double pendulum,
// and under fixed-joint merging.

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "models/multibody/aba.h"
#include "models/multibody/configuration.h"
#include "models/multibody/crba.h"
#include "models/multibody/kinematics.h"
#include "models/multibody/rnea.h"
#include "test/models/multibody/test_models.h"

namespace caper::multibody {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

TEST(Dynamics, MassMatrixSymmetricPositiveDefinite) {
  std::mt19937 rng(1);
  for (const Model& model : testing::TestModels()) {
    Data data(model);
    for (int trial = 0; trial < 5; ++trial) {
      const MatrixXd m = Crba(model, data, RandomConfiguration(model, rng));
      EXPECT_LT((m - m.transpose()).norm(), 1e-14 * m.norm());
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(m).eigenvalues().minCoeff(), 0.0);
    }
  }
}

TEST(Dynamics, RneaInvertsAba) {
  std::mt19937 rng(2);
  for (const Model& model : testing::TestModels()) {
    Data data(model);
    for (int trial = 0; trial < 5; ++trial) {
      const VectorXd q = RandomConfiguration(model, rng);
      const VectorXd v = VectorXd::Random(model.nv) * 2;
      const VectorXd tau = VectorXd::Random(model.nv) * 10;
      const VectorXd qdd = Aba(model, data, q, v, tau);
      const VectorXd tau_back = Rnea(model, data, q, v, qdd);
      EXPECT_LT((tau_back - tau).lpNorm<Eigen::Infinity>(), 1e-9);
    }
  }
}

TEST(Dynamics, AbaFromKinematicsIsAbaBitForBit) {
  std::mt19937 rng(7);
  for (const Model& model : testing::TestModels()) {
    Data data(model), from_kinematics(model);
    for (int trial = 0; trial < 5; ++trial) {
      const VectorXd q = RandomConfiguration(model, rng);
      const VectorXd v = VectorXd::Random(model.nv) * 2;
      const VectorXd tau = VectorXd::Random(model.nv) * 10;
      std::vector<Vector6<double>> fext(model.njoints);
      for (auto& f : fext) f = Vector6<double>::Random() * 5;
      const VectorXd expected = Aba(model, data, q, v, tau, fext);
      ForwardKinematics(model, from_kinematics, q, v);
      EXPECT_EQ(AbaFromKinematics(model, from_kinematics, v, tau, fext), expected);
    }
  }
}

TEST(Dynamics, CrbaIsTheJacobianOfRneaInAcceleration) {
  // RNEA is affine in a: column k of M is RNEA(q, v, e_k) - RNEA(q, v, 0).
  std::mt19937 rng(3);
  for (const Model& model : testing::TestModels()) {
    Data data(model);
    const VectorXd q = RandomConfiguration(model, rng);
    const VectorXd v = VectorXd::Random(model.nv);
    const VectorXd bias = Rnea(model, data, q, v, VectorXd::Zero(model.nv));
    MatrixXd columns(model.nv, model.nv);
    for (int k = 0; k < model.nv; ++k) {
      columns.col(k) = Rnea(model, data, q, v, VectorXd::Unit(model.nv, k)) - bias;
    }
    const MatrixXd m = Crba(model, data, q);
    EXPECT_LT((columns - m).lpNorm<Eigen::Infinity>(), 1e-10);
    EXPECT_LT((NonLinearEffects(model, data, q, v) - bias).lpNorm<Eigen::Infinity>(), 1e-12);
  }
}

TEST(Dynamics, AbaSolvesTheMassMatrix) {
  std::mt19937 rng(4);
  for (const Model& model : testing::TestModels()) {
    Data data(model);
    const VectorXd q = RandomConfiguration(model, rng);
    const VectorXd v = VectorXd::Random(model.nv);
    const VectorXd tau = VectorXd::Random(model.nv);
    const VectorXd bias = NonLinearEffects(model, data, q, v);
    const MatrixXd m = Crba(model, data, q);
    const VectorXd expected = m.ldlt().solve(tau - bias);
    EXPECT_LT((Aba(model, data, q, v, tau) - expected).lpNorm<Eigen::Infinity>(), 1e-9);
  }
}

TEST(Dynamics, KineticEnergyIsTheSumOverBodies) {
  // Each body: 1/2 m |v_c|^2 + 1/2 w^T I_c w with v_c the CoM velocity from the body twist.
  std::mt19937 rng(5);
  for (const Model& model : testing::TestModels()) {
    Data data(model);
    const VectorXd q = RandomConfiguration(model, rng);
    const VectorXd v = VectorXd::Random(model.nv);
    ForwardKinematics(model, data, q, v);
    double energy = 0;
    for (int i = 1; i < model.njoints; ++i) {
      const SpatialInertia& inertia = model.inertia[i];
      const Eigen::Vector3d w = data.v[i].tail<3>();
      const Eigen::Vector3d vc = data.v[i].head<3>() + w.cross(inertia.com());
      energy +=
          0.5 * inertia.mass() * vc.squaredNorm() + 0.5 * w.dot(inertia.InertiaAboutCom() * w);
    }
    const MatrixXd m = Crba(model, data, q);
    EXPECT_NEAR(0.5 * v.dot(m * v), energy, 1e-12 * (1 + energy));
  }
}

TEST(Dynamics, GravityIsTheGradientOfPotentialEnergy) {
  // g(q) = dV/dq with V = -sum m_i g . c_i (world CoM of each body), checked by central
  // differences.
  std::mt19937 rng(6);
  for (const Model& model : testing::TestModels()) {
    Data data(model);
    auto potential = [&](const VectorXd& q) {
      ForwardKinematics(model, data, q);
      double energy = 0;
      for (int i = 1; i < model.njoints; ++i) {
        energy -= model.inertia[i].mass() *
                  model.gravity.dot(data.oMi[i].ActPoint(model.inertia[i].com()));
      }
      return energy;
    };
    const VectorXd q = RandomConfiguration(model, rng);
    const VectorXd g = ComputeGeneralizedGravity(model, data, q);
    const double h = 1e-6;
    for (int k = 0; k < model.nv; ++k) {
      const VectorXd dq = VectorXd::Unit(model.nv, k) * h;
      const double fd =
          (potential(Integrate(model, q, dq)) - potential(Integrate(model, q, -dq))) / (2 * h);
      EXPECT_NEAR(g[k], fd, 1e-6 * (1 + std::abs(fd)));
    }
    EXPECT_LT((ComputeGeneralizedGravity(model, data, q) -
               Rnea(model, data, q, VectorXd::Zero(model.nv), VectorXd::Zero(model.nv)))
                  .norm(),
              1e-12);
  }
}

TEST(Dynamics, DoublePendulumMatchesClosedForm) {
  // Two links swinging about y, hanging along -z; angles from the downward vertical.
  const double m1 = 1.3, m2 = 0.7, l1 = 0.9, lc1 = 0.4, lc2 = 0.35, i1 = 0.05, i2 = 0.02;
  const std::string xml = R"(<robot name="pendulum"><link name="world"/>
    <link name="l1"><inertial><origin xyz="0 0 -0.4"/><mass value="1.3"/>
      <inertia ixx="0.07" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.03"/></inertial></link>
    <link name="l2"><inertial><origin xyz="0 0 -0.35"/><mass value="0.7"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial></link>
    <joint name="j1" type="continuous"><parent link="world"/><child link="l1"/><axis xyz="0 1 0"/></joint>
    <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0 0 -0.9"/>
      <axis xyz="0 1 0"/></joint></robot>)";
  UrdfOptions options;
  options.floating_base = false;
  const Model model = ModelFromUrdfString(xml, options);
  Data data(model);
  const double g = 9.81;
  std::mt19937 rng(7);
  for (int trial = 0; trial < 10; ++trial) {
    const VectorXd q = RandomConfiguration(model, rng);
    const VectorXd v = VectorXd::Random(2) * 3;
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    Eigen::Matrix2d m;
    m(0, 0) = i1 + i2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2);
    m(0, 1) = m(1, 0) = i2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
    m(1, 1) = i2 + m2 * lc2 * lc2;
    const double h = m2 * l1 * lc2 * s2;
    const Eigen::Vector2d coriolis(-h * (2 * v[0] * v[1] + v[1] * v[1]), h * v[0] * v[0]);
    const Eigen::Vector2d gravity(
        (m1 * lc1 + m2 * l1) * g * std::sin(q[0]) + m2 * lc2 * g * std::sin(q[0] + q[1]),
        m2 * lc2 * g * std::sin(q[0] + q[1]));
    EXPECT_LT((Crba(model, data, q) - m).norm(), 1e-13);
    EXPECT_LT((ComputeGeneralizedGravity(model, data, q) - gravity).norm(), 1e-12);
    EXPECT_LT((NonLinearEffects(model, data, q, v) - coriolis - gravity).norm(), 1e-12);
    const Eigen::Vector2d tau = Eigen::Vector2d::Random();
    const Eigen::Vector2d qdd = m.inverse() * (tau - coriolis - gravity);
    EXPECT_LT((Aba(model, data, q, v, VectorXd(tau)) - qdd).norm(), 1e-11);
  }
}

TEST(Dynamics, FixedJointMergingLeavesMassMatrixAndGravityUnchanged) {
  // A tree with fixed joints versus the same tree with each fixed joint replaced by a prismatic
  // joint held at q = 0: M and g of the merged model are the rows/columns of the unmerged one.
  for (unsigned seed = 20; seed < 30; ++seed) {
    testing::RandomTreeOptions options;
    options.links = 7;
    std::string merged_xml = testing::RandomTreeUrdf(seed, options);
    std::string expanded_xml = merged_xml;
    for (std::size_t at = 0;
         (at = expanded_xml.find("type=\"fixed\">", at)) != std::string::npos;) {
      expanded_xml.replace(
          at, 13,
          "type=\"prismatic\"><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>");
    }
    UrdfOptions urdf;
    urdf.floating_base = seed % 2 == 1;
    const Model merged = ModelFromUrdfString(merged_xml, urdf);
    const Model expanded = ModelFromUrdfString(expanded_xml, urdf);
    if (merged.nv == expanded.nv) continue;  // no fixed joint drawn
    // Map merged coordinates to expanded ones by joint name.
    std::vector<int> index_v;
    std::vector<int> index_q;
    for (int i = 1; i < merged.njoints; ++i) {
      const int e = expanded.JointIndex(merged.joint_name[i]);
      for (int k = 0; k < merged.nv_joint[i]; ++k) index_v.push_back(expanded.idx_v[e] + k);
      for (int k = 0; k < merged.nq_joint[i]; ++k) index_q.push_back(expanded.idx_q[e] + k);
    }
    std::mt19937 rng(seed);
    const VectorXd q = RandomConfiguration(merged, rng);
    VectorXd q_expanded = Neutral(expanded);
    for (int k = 0; k < merged.nq; ++k) q_expanded[index_q[k]] = q[k];
    Data merged_data(merged), expanded_data(expanded);
    const MatrixXd m = Crba(merged, merged_data, q);
    const MatrixXd m_expanded = Crba(expanded, expanded_data, q_expanded);
    const VectorXd g = ComputeGeneralizedGravity(merged, merged_data, q);
    const VectorXd g_expanded = ComputeGeneralizedGravity(expanded, expanded_data, q_expanded);
    for (int r = 0; r < merged.nv; ++r) {
      EXPECT_NEAR(g[r], g_expanded[index_v[r]], 1e-11);
      for (int c = 0; c < merged.nv; ++c) {
        EXPECT_NEAR(m(r, c), m_expanded(index_v[r], index_v[c]), 1e-11);
      }
    }
    EXPECT_NEAR(merged.TotalMass(), expanded.TotalMass(), 1e-12);
  }
}

}  // namespace
}  // namespace caper::multibody
