// The mass-spring-damper under the 1 kHz / 10 kHz PD cascade against its exact solution: between
// 10 kHz ticks the plant is linear with a constant force, so one tick is a matrix exponential.

#include <gtest/gtest.h>

#include <memory>
#include <unsupported/Eigen/MatrixFunctions>

#include "examples/mass_spring_damper/mass_spring_damper_diagram.h"
#include "framework/primitives/vector_log_sink.h"
#include "framework/simulator/arkode_integrator.h"
#include "framework/simulator/cvode_integrator.h"
#include "framework/simulator/rk4_integrator.h"
#include "framework/simulator/simulator.h"

namespace caper {
namespace {

using examples::MassSpringDamperSetup;

// x(t) at every millisecond from 0 to `duration` (inclusive of 0, exclusive of the end), computed
// by exact propagation: z+ = Phi z + Gamma f over each 0.1 ms hold.
std::vector<double> ExactPositions(const MassSpringDamperSetup& s, double duration) {
  const double h = s.inner_period;
  Eigen::Matrix3d augmented = Eigen::Matrix3d::Zero();
  augmented << 0, 1, 0, -s.stiffness / s.mass, -s.damping / s.mass, 1 / s.mass, 0, 0, 0;
  const Eigen::Matrix3d exp = (augmented * h).exp();
  const Eigen::Matrix2d phi = exp.topLeftCorner<2, 2>();
  const Eigen::Vector2d gamma = exp.topRightCorner<2, 1>();
  Eigen::Vector2d z = Eigen::Vector2d::Zero();
  double outer = 0, inner = 0;
  const int ticks = static_cast<int>(std::lround(duration / h));
  const int ratio = static_cast<int>(std::lround(s.outer_period / h));
  const int log_ratio = static_cast<int>(std::lround(s.log_period / h));
  std::vector<double> x;
  for (int k = 0; k < ticks; ++k) {
    // Both laws read the state (and each other) from before the tick, then apply together.
    const double new_inner = outer + s.inner_kp * (s.setpoint - z[0]) - s.inner_kd * z[1];
    if (k % ratio == 0) outer = s.outer_kp * (s.setpoint - z[0]) - s.outer_kd * z[1];
    inner = new_inner;
    if (k % log_ratio == 0) x.push_back(z[0]);  // the periodic log publishes after the updates
    z = phi * z + gamma * inner;
  }
  return x;
}

struct IntegratorCase {
  const char* name;
  std::function<std::unique_ptr<Integrator>()> make;
};

void PrintTo(const IntegratorCase& c, std::ostream* os) { *os << c.name; }

class MassSpringDamperExact : public ::testing::TestWithParam<IntegratorCase> {};

TEST_P(MassSpringDamperExact, MatchesMatrixExponentialTo1e8) {
  const MassSpringDamperSetup setup;
  auto diagram = examples::BuildMassSpringDamperDiagram(setup);
  Simulator simulator(*diagram);
  simulator.set_integrator(GetParam().make());
  simulator.AdvanceTo(2.0);

  const auto& sink = static_cast<const VectorLogSink&>(diagram->GetSubsystemByName("log"));
  const VectorLog& log = sink.GetLog(diagram->GetSubsystemContext(sink, simulator.get_context()));
  const std::vector<double> exact = ExactPositions(setup, 2.0);
  ASSERT_EQ(log.num_samples(), static_cast<int>(exact.size()));
  double scale = 0, worst = 0;
  for (size_t i = 0; i < exact.size(); ++i) {
    EXPECT_DOUBLE_EQ(log.time(static_cast<int>(i)), static_cast<double>(i) / 1000.0);
    scale = std::max(scale, std::abs(exact[i]));
    worst = std::max(worst, std::abs(log.value(static_cast<int>(i))[0] - exact[i]));
  }
  ASSERT_GT(scale, 0.04);  // the mass really moved
  EXPECT_LT(worst / scale, 1e-8) << GetParam().name;
}

TEST_P(MassSpringDamperExact, CountsExactly1000And10000UpdatesInOneSecond) {
  const MassSpringDamperSetup setup;
  auto diagram = examples::BuildMassSpringDamperDiagram(setup);
  Simulator simulator(*diagram);
  simulator.set_integrator(GetParam().make());
  simulator.AdvanceTo(1.0);
  // [0, 1): 1000 outer + 10000 inner updates; the log publishes 1000 times.
  EXPECT_EQ(simulator.statistics().discrete_updates, 11000);
  EXPECT_EQ(simulator.statistics().publishes, 1000);
  const auto& sink = static_cast<const VectorLogSink&>(diagram->GetSubsystemByName("log"));
  EXPECT_EQ(sink.GetLog(diagram->GetSubsystemContext(sink, simulator.get_context())).num_samples(),
            1000);
  // The events at exactly t = 1 fire at the start of the next call.
  simulator.AdvanceTo(1.0001);
  EXPECT_EQ(simulator.statistics().discrete_updates, 11002);
  // Every update reaches the plant, so every tick restarts the integrator.
  EXPECT_EQ(simulator.statistics().reinitializations, 10001);
}

IntegratorSettings Tight() {
  IntegratorSettings s;
  s.relative_tolerance = 1e-11;
  s.absolute_tolerance = 1e-13;
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    AllIntegrators, MassSpringDamperExact,
    ::testing::Values(IntegratorCase{"ArkodeExplicit",
                                     [] { return std::make_unique<ArkodeIntegrator>(Tight()); }},
                      IntegratorCase{"ArkodeImplicit",
                                     [] {
                                       return std::make_unique<ArkodeIntegrator>(
                                           Tight(), ArkodeIntegrator::Method::kDiagonallyImplicit);
                                     }},
                      IntegratorCase{"ArkodeFixedStep",
                                     [] {
                                       IntegratorSettings s;
                                       s.fixed_step = 2.5e-5;
                                       return std::make_unique<ArkodeIntegrator>(s);
                                     }},
                      // BDF restarts at order 1 at every 10 kHz tick, where its error estimate is
                      // the least sharp: it needs a tolerance ten times tighter for the same 1e-8.
                      IntegratorCase{"CvodeBdf",
                                     [] {
                                       IntegratorSettings s = Tight();
                                       s.relative_tolerance = 1e-12;
                                       s.absolute_tolerance = 1e-14;
                                       return std::make_unique<CvodeIntegrator>(s);
                                     }},
                      IntegratorCase{"CvodeAdams",
                                     [] {
                                       return std::make_unique<CvodeIntegrator>(
                                           Tight(), CvodeIntegrator::Method::kAdams);
                                     }},
                      IntegratorCase{"Rk4",
                                     [] {
                                       IntegratorSettings s;
                                       s.fixed_step = 2.5e-5;
                                       return std::make_unique<Rk4Integrator>(s);
                                     }}),
    [](const ::testing::TestParamInfo<IntegratorCase>& param) { return param.param.name; });

}  // namespace
}  // namespace caper
