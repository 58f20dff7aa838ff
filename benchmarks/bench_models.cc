// Multibody algorithms on the A1 (floating base, nq = 19, nv = 18) with random (q, v, tau); inputs
// are drawn outside the timed loop and cycled through.

#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "models/a1/a1_parameters.h"
#include "models/multibody/aba.h"
#include "models/multibody/composite_inertia.h"
#include "models/multibody/configuration.h"
#include "models/multibody/crba.h"
#include "models/multibody/derivatives.h"
#include "models/multibody/jacobian.h"
#include "models/multibody/kinematics.h"
#include "models/multibody/rnea.h"
#include "models/multibody/urdf_parser.h"

namespace {

using namespace caper::multibody;

// The A1 URDF: $CAPER_A1_URDF, else the one in caper's data folder.
std::string A1Path() {
  if (const char* path = std::getenv("CAPER_A1_URDF")) return path;
  return caper::a1::A1UrdfPath();
}

struct Inputs {
  Model model;
  std::vector<Eigen::VectorXd> q, v, tau;
  std::vector<int> feet;
  Inputs() : model(ModelFromUrdfFile(A1Path())) {
    std::mt19937 rng(42);
    for (int k = 0; k < 64; ++k) {
      q.push_back(RandomConfiguration(model, rng));
      v.push_back(Eigen::VectorXd::Random(model.nv));
      tau.push_back(Eigen::VectorXd::Random(model.nv) * 10);
    }
    for (const char* foot : {"FR_foot", "FL_foot", "RR_foot", "RL_foot"}) {
      feet.push_back(model.FrameIndex(foot));
    }
  }
};

const Inputs& Get() {
  static const Inputs inputs;
  return inputs;
}

void BM_ForwardKinematics(benchmark::State& state) {
  const Inputs& in = Get();
  Data data(in.model);
  std::size_t k = 0;
  for (auto _ : state) {
    ForwardKinematics(in.model, data, in.q[k], in.v[k], in.tau[k]);
    benchmark::DoNotOptimize(data.a.back());
    k = (k + 1) % in.q.size();
  }
}
BENCHMARK(BM_ForwardKinematics);

void BM_ForwardKinematicsPositions(benchmark::State& state) {
  const Inputs& in = Get();
  Data data(in.model);
  std::size_t k = 0;
  for (auto _ : state) {
    ForwardKinematics(in.model, data, in.q[k]);
    benchmark::DoNotOptimize(data.oMi.back());
    k = (k + 1) % in.q.size();
  }
}
BENCHMARK(BM_ForwardKinematicsPositions);

void BM_FourFootJacobians(benchmark::State& state) {
  // Kinematics (positions) plus the four world-aligned foot Jacobians.
  const Inputs& in = Get();
  Data data(in.model);
  std::vector<Matrix6X<double>> jacobians(4, Matrix6X<double>::Zero(6, in.model.nv));
  std::size_t k = 0;
  for (auto _ : state) {
    ForwardKinematics(in.model, data, in.q[k]);
    for (int f = 0; f < 4; ++f) {
      FrameJacobian(in.model, data, in.feet[f], ReferenceFrame::kLocalWorldAligned, jacobians[f]);
    }
    benchmark::DoNotOptimize(jacobians.back().data());
    k = (k + 1) % in.q.size();
  }
}
BENCHMARK(BM_FourFootJacobians);

void BM_Rnea(benchmark::State& state) {
  const Inputs& in = Get();
  Data data(in.model);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(Rnea(in.model, data, in.q[k], in.v[k], in.tau[k]).data());
    k = (k + 1) % in.q.size();
  }
}
BENCHMARK(BM_Rnea);

void BM_Crba(benchmark::State& state) {
  const Inputs& in = Get();
  Data data(in.model);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(Crba(in.model, data, in.q[k]).data());
    k = (k + 1) % in.q.size();
  }
}
BENCHMARK(BM_Crba);

void BM_Aba(benchmark::State& state) {
  const Inputs& in = Get();
  Data data(in.model);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(Aba(in.model, data, in.q[k], in.v[k], in.tau[k]).data());
    k = (k + 1) % in.q.size();
  }
}
BENCHMARK(BM_Aba);

void BM_RneaDerivatives(benchmark::State& state) {
  const Inputs& in = Get();
  DerivativeData dd(in.model);
  std::size_t k = 0;
  for (auto _ : state) {
    ComputeRneaDerivatives(in.model, dd, in.q[k], in.v[k], in.tau[k]);
    benchmark::DoNotOptimize(dd.dtau_dq.data());
    k = (k + 1) % in.q.size();
  }
}
BENCHMARK(BM_RneaDerivatives);

void BM_AbaDerivatives(benchmark::State& state) {
  const Inputs& in = Get();
  DerivativeData dd(in.model);
  std::size_t k = 0;
  for (auto _ : state) {
    ComputeAbaDerivatives(in.model, dd, in.q[k], in.v[k], in.tau[k]);
    benchmark::DoNotOptimize(dd.ddq_dq.data());
    k = (k + 1) % in.q.size();
  }
}
BENCHMARK(BM_AbaDerivatives);

void BM_RneaDerivativesAutoDiff(benchmark::State& state) {
  const Inputs& in = Get();
  DerivativeData dd(in.model);
  std::size_t k = 0;
  for (auto _ : state) {
    ComputeRneaDerivativesAutoDiff(in.model, dd, in.q[k], in.v[k], in.tau[k]);
    benchmark::DoNotOptimize(dd.dtau_dq.data());
    k = (k + 1) % in.q.size();
  }
}
BENCHMARK(BM_RneaDerivativesAutoDiff);

void BM_AbaDerivativesAutoDiff(benchmark::State& state) {
  const Inputs& in = Get();
  DerivativeData dd(in.model);
  std::size_t k = 0;
  for (auto _ : state) {
    ComputeAbaDerivativesAutoDiff(in.model, dd, in.q[k], in.v[k], in.tau[k]);
    benchmark::DoNotOptimize(dd.ddq_dq.data());
    k = (k + 1) % in.q.size();
  }
}
BENCHMARK(BM_AbaDerivativesAutoDiff);

void BM_CompositeInertia(benchmark::State& state) {
  const Inputs& in = Get();
  Data data(in.model);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(CompositeRigidBodyInertia(in.model, data, in.q[k]).inertia_about_com);
    k = (k + 1) % in.q.size();
  }
}
BENCHMARK(BM_CompositeInertia);

}  // namespace

BENCHMARK_MAIN();
