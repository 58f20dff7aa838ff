#include "framework/simulator/simulator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/diagram_builder.h"
#include "framework/simulator/rk4_integrator.h"

namespace caper {
namespace {

// At 1 kHz: counts its updates (group 0: [count, mismatches]) and checks that the 10 kHz reader's
// tick count it sees is the one from before the instant.
class SlowCounter final : public LeafSystem {
 public:
  SlowCounter() {
    DeclareVectorInputPort("reader_ticks", 1);
    DeclareDiscreteState(2);
    DeclareVectorOutputPort(
        "count", 1,
        [](const Context& c, Eigen::VectorXd* y) { (*y)[0] = c.as_leaf().get_discrete_state()[0]; },
        {DependencyTicket::DiscreteState()});
    DeclarePeriodicDiscreteUpdateEvent(1e-3, 0.0, &SlowCounter::Update);
  }

 private:
  void Update(const Context& c, DiscreteValues* next) const {
    const double count = c.as_leaf().get_discrete_state()[0];
    // Before the j-th update (at t = j ms) the reader has ticked 10 j times.
    if (get_input_port(0).EvalVector(c)[0] != 10 * count) (*next)[0][1] += 1;
    if (c.get_time() != NanosecondsToSeconds(static_cast<TimeNs>(count) * 1'000'000)) {
      (*next)[0][1] += 1;
    }
    (*next)[0][0] = count + 1;
  }
};

// At 10 kHz: group 0 = [ticks, mismatches]; at tick k it must read ceil(k / 10) slow updates.
class FastReader final : public LeafSystem {
 public:
  FastReader() {
    DeclareVectorInputPort("count", 1);
    DeclareDiscreteState(2);
    DeclareVectorOutputPort(
        "ticks", 1,
        [](const Context& c, Eigen::VectorXd* y) { (*y)[0] = c.as_leaf().get_discrete_state()[0]; },
        {DependencyTicket::DiscreteState()});
    DeclarePeriodicDiscreteUpdateEvent(1e-4, 0.0, &FastReader::Update);
  }

 private:
  void Update(const Context& c, DiscreteValues* next) const {
    const long ticks = static_cast<long>(c.as_leaf().get_discrete_state()[0]);
    const double expected = static_cast<double>((ticks + 9) / 10);
    if (get_input_port(0).EvalVector(c)[0] != expected) (*next)[0][1] += 1;
    if (c.get_time() != NanosecondsToSeconds(static_cast<TimeNs>(ticks) * 100'000)) {
      (*next)[0][1] += 1;
    }
    (*next)[0][0] = static_cast<double>(ticks + 1);
  }
};

TEST(Simulator, CoincidingTicksAreSimultaneousForTenSeconds) {
  DiagramBuilder builder;
  auto* slow = builder.AddNamedSystem("slow", std::make_unique<SlowCounter>());
  auto* fast = builder.AddNamedSystem("fast", std::make_unique<FastReader>());
  builder.Connect(slow->get_output_port(0), fast->get_input_port(0));
  builder.Connect(fast->get_output_port(0), slow->get_input_port(0));
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(10.0);
  const auto& slow_state =
      diagram->GetSubsystemContext(*slow, simulator.get_context()).as_leaf().get_discrete_state();
  const auto& fast_state =
      diagram->GetSubsystemContext(*fast, simulator.get_context()).as_leaf().get_discrete_state();
  EXPECT_EQ(slow_state[0], 10000);
  EXPECT_EQ(fast_state[0], 100000);
  EXPECT_EQ(slow_state[1], 0) << "mismatches seen by the 1 kHz system";
  EXPECT_EQ(fast_state[1], 0) << "mismatches seen by the 10 kHz system";
  EXPECT_EQ(simulator.time_ns(), 10'000'000'000);
  EXPECT_EQ(simulator.get_context().get_time(), 10.0);
}

// A falling point mass with an initialization event that sets its height and a counter of
// publishes.
class FallingMass final : public LeafSystem {
 public:
  FallingMass() {
    DeclareContinuousState(2);
    DeclareDiscreteState(1);
    LeafEvent init;
    init.kind = LeafEvent::Kind::kUnrestrictedUpdate;
    init.unrestricted_update = [](const Context&, LeafState* next) {
      next->continuous << 10.0, 0.0;
      next->discrete[0][0] = 1.0;
    };
    DeclareInitializationEvent(std::move(init));
    // A 10 ms publish gives the monitor a step every 10 ms.
    LeafEvent tick;
    tick.publish = [](const Context&) {};
    DeclarePeriodicEvent(0.01, 0.0, std::move(tick));
    DeclareVectorOutputPort("height", 1,
                            [](const Context& c, Eigen::VectorXd* y) {
                              (*y)[0] = c.as_leaf().get_continuous_state()[0];
                            },
                            {DependencyTicket::ContinuousState()});
  }

 private:
  void DoCalcTimeDerivatives(const Context& context,
                             Eigen::Ref<Eigen::VectorXd> xdot) const override {
    xdot << context.as_leaf().get_continuous_state()[1], -9.81;
  }
};

TEST(Simulator, InitializationEventsRepeatedAdvanceAndMonitorStop) {
  FallingMass mass;
  Simulator simulator(mass);
  IntegratorSettings settings;
  settings.fixed_step = 1e-3;
  simulator.set_integrator(std::make_unique<Rk4Integrator>(settings));
  simulator.Initialize();
  EXPECT_EQ(simulator.get_context().as_leaf().get_discrete_state()[0], 1.0);
  simulator.AdvanceTo(0.5);
  simulator.AdvanceTo(1.0);
  // RK4 is exact on a quadratic.
  EXPECT_NEAR(simulator.get_context().as_leaf().get_continuous_state()[0], 10.0 - 0.5 * 9.81, 1e-9);

  simulator.set_monitor([&mass](const Context& c) {
    return mass.get_output_port(0).EvalVector(c)[0] < 0.0 ? MonitorResult::Stop("hit the ground")
                                                          : MonitorResult::Continue();
  });
  const SimulatorStatus status = simulator.AdvanceTo(5.0);
  EXPECT_FALSE(status.reached_final_time);
  EXPECT_EQ(status.stop_reason, "hit the ground");
  // sqrt(2·10/9.81) = 1.4278 s; the monitor runs after each 10 ms step.
  EXPECT_NEAR(status.time, 1.43, 1e-12);
  EXPECT_LE(simulator.get_context().as_leaf().get_continuous_state()[0], 0.0);
}

TEST(Simulator, RejectsBadTimes) {
  FallingMass mass;
  Simulator simulator(mass);
  simulator.AdvanceTo(0.1);
  EXPECT_THAT([&] { simulator.AdvanceTo(0.05); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(
                  "Simulator::AdvanceTo: the final time 0.050000 s is before the current time")));
  EXPECT_THAT([&] { simulator.AdvanceTo(0.2 + 1e-11); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("is not a whole number of nanoseconds")));
}

TEST(Simulator, PeriodMustBeWholeNanoseconds) {
  class Bad final : public LeafSystem {
   public:
    Bad() {
      set_name("bad");
      LeafEvent e;
      e.publish = [](const Context&) {};
      DeclarePeriodicEvent(1e-10, 0.0, std::move(e));
    }
  };
  EXPECT_THAT([] { Bad bad; },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(
                  "System 'bad': periodic event period: 0.000000 s is not a whole number")));
}

}  // namespace
}  // namespace caper
