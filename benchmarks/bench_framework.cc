// The framework's overhead: (a) a chain of 8 trivial leaf systems, each with a 10 kHz discrete
// update, simulated for 1 s; (b) the same arithmetic as a plain loop. Both report the time per
// system update (8 × 10000 updates per run) as the counter ns_per_update (Google Benchmark prints
// it with an "s" suffix: the number is nanoseconds). Their ratio is the framework's overhead.

#include <benchmark/benchmark.h>

#include <array>

#include "framework/core/diagram_builder.h"
#include "framework/primitives/constant_vector_source.h"
#include "framework/simulator/simulator.h"

namespace caper {
namespace {

constexpr int kStages = 8;
constexpr int kTicks = 10000;

// x ← 0.5·x + 0.25·u + 1 at 10 kHz; y = x.
class Stage final : public LeafSystem {
 public:
  Stage() {
    DeclareVectorInputPort("u", 1);
    DeclareDiscreteState(1);
    DeclareVectorOutputPort(
        "y", 1, [](const Context& c, Eigen::VectorXd* y) { *y = c.as_leaf().get_discrete_state(); },
        {DependencyTicket::DiscreteState()});
    DeclarePeriodicDiscreteUpdateEvent(1e-4, 0.0, &Stage::Update);
  }

 private:
  void Update(const Context& c, DiscreteValues* next) const {
    (*next)[0][0] = 0.5 * c.as_leaf().get_discrete_state()[0] +
                    0.25 * get_input_port(0).EvalVector(c)[0] + 1.0;
  }
};

std::unique_ptr<Diagram> BuildChain() {
  DiagramBuilder builder("chain");
  const System* previous = builder.AddSystem<ConstantVectorSource>(Eigen::VectorXd::Ones(1));
  for (int i = 0; i < kStages; ++i) {
    auto* stage = builder.AddSystem<Stage>();
    builder.Connect(previous->get_output_port(0), stage->get_input_port(0));
    previous = stage;
  }
  builder.ExportOutput(previous->get_output_port(0), "y");
  return builder.Build();
}

void BM_DiagramChain(benchmark::State& state) {
  auto diagram = BuildChain();
  double last = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Simulator simulator(*diagram);
    simulator.Initialize();
    state.ResumeTiming();
    simulator.AdvanceTo(1.0);
    last = diagram->get_output_port(0).EvalVector(simulator.get_context())[0];
  }
  benchmark::DoNotOptimize(last);
  state.counters["ns_per_update"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kStages * kTicks * 1e-9,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_DiagramChain)->Unit(benchmark::kMillisecond);

void BM_PlainLoop(benchmark::State& state) {
  double last = 0;
  for (auto _ : state) {
    std::array<double, kStages + 1> x{};
    x[0] = 1.0;
    benchmark::DoNotOptimize(x.data());
    for (int k = 0; k < kTicks; ++k) {
      // All stages read the values from before the tick, as the simulator's updates do.
      const std::array<double, kStages + 1> before = x;
      for (int i = 1; i <= kStages; ++i) x[i] = 0.5 * before[i] + 0.25 * before[i - 1] + 1.0;
      benchmark::ClobberMemory();
    }
    last = x[kStages];
  }
  benchmark::DoNotOptimize(last);
  state.counters["ns_per_update"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kStages * kTicks * 1e-9,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PlainLoop)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace caper

BENCHMARK_MAIN();
