#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "framework/core/diagram_builder.h"
#include "framework/primitives/constant_vector_source.h"
#include "framework/primitives/demultiplexer.h"
#include "framework/primitives/multiplexer.h"
#include "framework/primitives/port_switch.h"
#include "framework/primitives/trajectory_source.h"
#include "framework/primitives/vector_log_sink.h"
#include "framework/primitives/zero_order_hold.h"
#include "framework/simulator/simulator.h"

namespace caper {
namespace {

using ::testing::HasSubstr;

TEST(Primitives, MuxDemuxRoundTrip) {
  DiagramBuilder builder;
  auto* a = builder.AddSystem<ConstantVectorSource>(Eigen::Vector2d(1, 2));
  auto* b = builder.AddSystem<ConstantVectorSource>(Eigen::Vector3d(3, 4, 5));
  auto* mux = builder.AddSystem<Multiplexer>(std::vector<int>{2, 3});
  auto* demux = builder.AddSystem<Demultiplexer>(std::vector<int>{1, 4});
  builder.Connect(a->get_output_port(0), mux->get_input_port(0));
  builder.Connect(b->get_output_port(0), mux->get_input_port(1));
  builder.Connect(mux->get_output_port(0), demux->get_input_port(0));
  builder.ExportOutput(mux->get_output_port(0), "all");
  builder.ExportOutput(demux->get_output_port(0), "head");
  builder.ExportOutput(demux->get_output_port(1), "tail");
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  Eigen::VectorXd all(5);
  all << 1, 2, 3, 4, 5;
  EXPECT_EQ(diagram->GetOutputPort("all").EvalVector(*context), all);
  EXPECT_EQ(diagram->GetOutputPort("head").EvalVector(*context), all.head(1));
  EXPECT_EQ(diagram->GetOutputPort("tail").EvalVector(*context), all.tail(4));
  EXPECT_TRUE(mux->HasDirectFeedthrough(1, 0));
}

TEST(Primitives, SwitchPicksTheInputTheModeNames) {
  PortSwitch sw(2, {"jumping", "landing"});
  sw.set_name("switch");
  auto context = sw.CreateDefaultContext();
  sw.GetInputPort("jumping").FixValue(context.get(), Eigen::Vector2d(1, 1));
  sw.GetInputPort("landing").FixValue(context.get(), Eigen::Vector2d(-1, -1));
  FixedInputPortValue& mode =
      sw.get_mode_input_port().FixValue(context.get(), Eigen::VectorXd::Zero(1));
  EXPECT_EQ(sw.get_output_port(0).EvalVector(*context), Eigen::Vector2d(1, 1));
  mode.GetMutableValue<Eigen::VectorXd>()[0] = 1.0;
  EXPECT_EQ(sw.get_output_port(0).EvalVector(*context), Eigen::Vector2d(-1, -1));
  mode.GetMutableValue<Eigen::VectorXd>()[0] = 2.0;
  EXPECT_THAT([&] { sw.get_output_port(0).EvalVector(*context); },
              ::testing::ThrowsMessage<std::logic_error>(
                  "PortSwitch 'switch': mode 2.000000 does not select one of its 2 inputs"));
}

TEST(Primitives, ZeroOrderHoldSamplesATrajectory) {
  // A ramp y = t sampled at 10 Hz and logged at 100 Hz: the log shows the staircase.
  DiagramBuilder builder;
  auto* ramp = builder.AddSystem<TrajectorySource>(
      math::PiecewiseLinearTrajectory({0.0, 1.0}, Eigen::RowVector2d(0.0, 1.0)));
  auto* hold = builder.AddSystem<ZeroOrderHold>(0.1, 1);
  auto* log = builder.AddSystem<VectorLogSink>(1, 0.01);
  builder.Connect(ramp->GetOutputPort("y"), hold->get_input_port(0));
  builder.Connect(hold->get_output_port(0), log->get_input_port(0));
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(0.5);
  const VectorLog& samples =
      log->GetLog(diagram->GetSubsystemContext(*log, simulator.get_context()));
  ASSERT_EQ(samples.num_samples(), 50);
  for (int i = 0; i < 50; ++i) {
    // At t = 0.1 k the hold has just sampled (publishes run after updates).
    EXPECT_NEAR(samples.value(i)[0], 0.1 * (i / 10), 1e-12) << "sample " << i;
  }
}

TEST(Primitives, LogSinkWritesCsv) {
  VectorLog log(2);
  log.Append(0.0, Eigen::Vector2d(1.5, -2));
  log.Append(0.25, Eigen::Vector2d(3, 4));
  const auto path = std::filesystem::temp_directory_path() / "caper_log_test.csv";
  log.WriteCsv(path.string(), {"x", "v"});
  std::ifstream in(path);
  std::string header, first, second;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(header, "t,x,v");
  EXPECT_EQ(first, "0,1.5,-2");
  EXPECT_EQ(second, "0.25,3,4");
  EXPECT_THAT([&] { log.WriteCsv("/nonexistent/dir/log.csv"); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("/nonexistent/dir/log.csv: cannot be written")));
  EXPECT_THAT([&] { log.WriteCsv(path.string(), {"x"}); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("1 column names for a log of size 2")));
}

TEST(Primitives, PerStepLogRecordsEveryStep) {
  DiagramBuilder builder;
  auto* source = builder.AddSystem<ConstantVectorSource>(Eigen::VectorXd::Ones(1));
  auto* hold = builder.AddSystem<ZeroOrderHold>(0.25, 1);
  auto* log = builder.AddSystem<VectorLogSink>(1);
  builder.Connect(source->get_output_port(0), hold->get_input_port(0));
  builder.Connect(hold->get_output_port(0), log->get_input_port(0));
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(1.0);
  const VectorLog& samples =
      log->GetLog(diagram->GetSubsystemContext(*log, simulator.get_context()));
  // At initialization, then after each of the 4 steps (0.25, 0.5, 0.75, 1.0).
  ASSERT_EQ(samples.num_samples(), 5);
  EXPECT_EQ(samples.time(4), 1.0);
  EXPECT_EQ(samples.value(0)[0], 0.0);  // before the first sample
  EXPECT_EQ(samples.value(1)[0], 1.0);
}

}  // namespace
}  // namespace caper
