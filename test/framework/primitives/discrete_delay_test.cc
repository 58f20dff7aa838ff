#include "framework/primitives/discrete_delay.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/diagram_builder.h"
#include "framework/primitives/vector_log_sink.h"
#include "framework/simulator/simulator.h"

namespace caper {
namespace {

// A staircase input: a counter of its own ticks, updated every `period` (as a 10 kHz controller's
// output is), so u(t) = floor(t / period) + 1 after the first tick.
class TickCounter final : public LeafSystem {
 public:
  explicit TickCounter(double period) {
    DeclareDiscreteState(1);
    DeclareVectorOutputPort(
        "y", 1, [](const Context& c, Eigen::VectorXd* y) { *y = c.as_leaf().get_discrete_state(0); },
        {DependencyTicket::DiscreteState()});
    DeclarePeriodicDiscreteUpdateEvent(period, 0.0, &TickCounter::Tick);
  }

 private:
  void Tick(const Context& context, DiscreteValues* next) const {
    (*next)[0][0] = context.as_leaf().get_discrete_state(0)[0] + 1.0;
  }
};

// The input's and the delay's output, sampled every period/2 over `duration`.
std::pair<VectorLog, VectorLog> RunDelay(int steps, double period, double duration) {
  DiagramBuilder builder("delay");
  auto* counter = builder.AddNamedSystem("counter", std::make_unique<TickCounter>(period));
  auto* delay =
      builder.AddNamedSystem("delay", std::make_unique<DiscreteDelay>(1, period, steps));
  auto* in = builder.AddNamedSystem("in", std::make_unique<VectorLogSink>(1, period / 2));
  auto* out = builder.AddNamedSystem("out", std::make_unique<VectorLogSink>(1, period / 2));
  builder.Connect(counter->GetOutputPort("y"), delay->GetInputPort("u"));
  builder.Connect(counter->GetOutputPort("y"), in->get_input_port(0));
  builder.Connect(delay->GetOutputPort("y"), out->get_input_port(0));
  const auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(duration);
  const Context& root = simulator.get_context();
  return {in->GetLog(diagram->GetSubsystemContext(*in, root)),
          out->GetLog(diagram->GetSubsystemContext(*out, root))};
}

TEST(DiscreteDelay, TheOutputIsTheInputExactlyTheDelayEarlier) {
  constexpr double kPeriod = 1e-4;
  for (const int steps : {0, 1, 3, 20}) {
    SCOPED_TRACE(steps);
    const auto [in, out] = RunDelay(steps, kPeriod, 0.01);
    ASSERT_EQ(in.num_samples(), out.num_samples());
    ASSERT_GT(in.num_samples(), 2 * steps + 10);
    // Samples are every half period: the delay is `steps` periods = 2·steps samples; before it,
    // the output is zero.
    for (int i = 0; i < in.num_samples(); ++i) {
      const double expected = i >= 2 * steps ? in.value(i - 2 * steps)[0] : 0.0;
      ASSERT_EQ(out.value(i)[0], expected) << "sample " << i << " at t = " << out.time(i);
    }
  }
}

TEST(DiscreteDelay, ReportsItsDelayAndRejectsBadSizes) {
  EXPECT_DOUBLE_EQ(DiscreteDelay(3, 1e-4, 15).delay(), 1.5e-3);
  EXPECT_THAT([] { DiscreteDelay(0, 1e-4, 1); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::HasSubstr("DiscreteDelay: need size >= 1 and steps >= 0")));
  EXPECT_THROW(DiscreteDelay(2, 1e-4, -1), std::invalid_argument);
}

}  // namespace
}  // namespace caper
