#include "framework/core/diagram_builder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/leaf_context.h"
#include "framework/primitives/constant_vector_source.h"
#include "test/framework/core/test_systems.h"

namespace caper {
namespace {

using test::Accumulator;
using test::Gain;
using test::StringLength;
using test::StringSource;
using ::testing::HasSubstr;

// Runs `f` and returns the message of the std::logic_error it must throw.
template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const std::logic_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::logic_error thrown";
  return "";
}

TEST(DiagramBuilderErrors, SizeMismatchNamesBothPortsAndSizes) {
  DiagramBuilder builder;
  auto* a = builder.AddNamedSystem("a", std::make_unique<Gain>(2, 1.0));
  auto* b = builder.AddNamedSystem("b", std::make_unique<Gain>(3, 1.0));
  EXPECT_EQ(ErrorOf([&] { builder.Connect(a->get_output_port(0), b->get_input_port(0)); }),
            "DiagramBuilder::Connect: cannot connect output port 'y' of system 'a' (vector of "
            "size 2) to input port 'u' of system 'b' (vector of size 3): sizes differ");
}

TEST(DiagramBuilderErrors, VectorToAbstract) {
  DiagramBuilder builder;
  auto* a = builder.AddNamedSystem("a", std::make_unique<Gain>(1, 1.0));
  auto* b = builder.AddNamedSystem("b", std::make_unique<StringLength>());
  const std::string message =
      ErrorOf([&] { builder.Connect(a->get_output_port(0), b->get_input_port(0)); });
  EXPECT_THAT(message, HasSubstr("output port 'y' of system 'a' (vector of size 1)"));
  EXPECT_THAT(message, HasSubstr("input port 'text' of system 'b' (abstract of type std::"));
  EXPECT_THAT(message, HasSubstr("one is a vector port and the other abstract"));
}

TEST(DiagramBuilderErrors, AbstractTypeMismatchNamesBothTypes) {
  class IntSink final : public LeafSystem {
   public:
    IntSink() { DeclareAbstractInputPort<int>("n"); }
  };
  DiagramBuilder builder;
  auto* a = builder.AddNamedSystem("a", std::make_unique<StringSource>());
  auto* b = builder.AddNamedSystem("b", std::make_unique<IntSink>());
  const std::string message =
      ErrorOf([&] { builder.Connect(a->get_output_port(0), b->get_input_port(0)); });
  EXPECT_THAT(message, HasSubstr("(abstract of type std::__cxx11::basic_string"));
  EXPECT_THAT(message,
              HasSubstr("input port 'n' of system 'b' (abstract of type int): types differ"));
}

TEST(DiagramBuilderErrors, InputConnectedTwice) {
  DiagramBuilder builder;
  auto* a = builder.AddNamedSystem("a", std::make_unique<Gain>(1, 1.0));
  auto* b = builder.AddNamedSystem("b", std::make_unique<Gain>(1, 1.0));
  auto* c = builder.AddNamedSystem("c", std::make_unique<Gain>(1, 1.0));
  builder.Connect(a->get_output_port(0), c->get_input_port(0));
  EXPECT_EQ(ErrorOf([&] { builder.Connect(b->get_output_port(0), c->get_input_port(0)); }),
            "DiagramBuilder::Connect: input port 'u' of system 'c' is already connected to output "
            "port 'y' of system 'a'");
  EXPECT_EQ(ErrorOf([&] { builder.ExportInput(c->get_input_port(0)); }),
            "DiagramBuilder::ExportInput: input port 'u' of system 'c' is already connected to "
            "output port 'y' of system 'a'");
}

TEST(DiagramBuilderErrors, SystemNotAdded) {
  DiagramBuilder builder;
  Gain stranger(1, 1.0);
  stranger.set_name("stranger");
  auto* a = builder.AddNamedSystem("a", std::make_unique<Gain>(1, 1.0));
  EXPECT_EQ(ErrorOf([&] { builder.Connect(stranger.get_output_port(0), a->get_input_port(0)); }),
            "DiagramBuilder::Connect: system 'stranger' (output port 'y' of system 'stranger') has "
            "not been added to builder 'diagram'");
}

TEST(DiagramBuilderErrors, DuplicateNames) {
  DiagramBuilder builder("robot");
  builder.AddNamedSystem("pd", std::make_unique<Gain>(1, 1.0));
  EXPECT_EQ(ErrorOf([&] { builder.AddNamedSystem("pd", std::make_unique<Gain>(1, 2.0)); }),
            "DiagramBuilder::AddSystem: builder 'robot' already has a system named 'pd'; names "
            "must be unique within a diagram");
}

TEST(DiagramBuilderErrors, AlgebraicLoopPrintsTheWholeCycle) {
  DiagramBuilder builder("loop");
  auto* a = builder.AddNamedSystem("a", std::make_unique<Gain>(1, 1.0));
  auto* b = builder.AddNamedSystem("b", std::make_unique<Gain>(1, 1.0));
  auto* c = builder.AddNamedSystem("c", std::make_unique<Gain>(1, 1.0));
  builder.Connect(a->get_output_port(0), b->get_input_port(0));
  builder.Connect(b->get_output_port(0), c->get_input_port(0));
  builder.Connect(c->get_output_port(0), a->get_input_port(0));
  const std::string message = ErrorOf([&] { builder.Build(); });
  EXPECT_THAT(message, HasSubstr("DiagramBuilder::Build: builder 'loop' has an algebraic loop: "));
  for (const char* system : {"'a'", "'b'", "'c'"}) {
    EXPECT_THAT(message, HasSubstr(std::string("input port 'u' of system ") + system));
    EXPECT_THAT(message, HasSubstr(std::string("output port 'y' of system ") + system));
  }
  // A cycle: it starts and ends at the same port.
  const std::string first = message.substr(message.find("loop: ") + 6);
  const std::string head = first.substr(0, first.find(" -> "));
  EXPECT_EQ(first.substr(first.size() - head.size()), head);
}

TEST(DiagramBuilderErrors, NoLoopThroughAStatefulSystem) {
  DiagramBuilder builder;
  auto* gain = builder.AddNamedSystem("gain", std::make_unique<Gain>(1, 1.0));
  auto* acc = builder.AddNamedSystem("acc", std::make_unique<Accumulator>(1, 0.1));
  builder.Connect(gain->get_output_port(0), acc->get_input_port(0));
  builder.Connect(acc->get_output_port(0), gain->get_input_port(0));
  EXPECT_NO_THROW(builder.Build());
}

TEST(DiagramBuilderErrors, UnconnectedInputThrowsWhenEvaluated) {
  DiagramBuilder builder;
  auto* a = builder.AddNamedSystem("a", std::make_unique<Gain>(1, 1.0));
  builder.ExportOutput(a->get_output_port(0));
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  EXPECT_EQ(ErrorOf([&] { diagram->get_output_port(0).EvalVector(*context); }),
            "input port 'u' of system 'a' is neither connected nor fixed");
}

TEST(DiagramBuilderErrors, BuilderUsedAfterBuild) {
  DiagramBuilder builder("once");
  auto* a = builder.AddNamedSystem("a", std::make_unique<Gain>(1, 1.0));
  auto* b = builder.AddNamedSystem("b", std::make_unique<Gain>(1, 1.0));
  const auto diagram = builder.Build();  // owns a and b, which the Connect below names
  EXPECT_EQ(ErrorOf([&] { builder.Build(); }),
            "DiagramBuilder::Build: builder 'once' has already built its diagram; use a new "
            "DiagramBuilder");
  EXPECT_THAT(ErrorOf([&] { builder.Connect(a->get_output_port(0), b->get_input_port(0)); }),
              HasSubstr("DiagramBuilder::Connect: builder 'once' has already built"));
  EXPECT_THAT(ErrorOf([&] { builder.AddSystem<Gain>(1, 1.0); }),
              HasSubstr("DiagramBuilder::AddSystem: builder 'once' has already built"));
}

TEST(DiagramBuilderErrors, UnknownPortNameListsThePorts) {
  Gain gain(1, 1.0);
  gain.set_name("g");
  EXPECT_EQ(ErrorOf([&] { gain.GetInputPort("x"); }),
            "System 'g' has no input port 'x' (its input ports: 'u')");
}

TEST(DiagramBuilderErrors, FixedValueOfTheWrongSize) {
  Gain gain(2, 1.0);
  gain.set_name("g");
  auto context = gain.CreateDefaultContext();
  EXPECT_EQ(ErrorOf([&] { gain.get_input_port(0).FixValue(context.get(), Eigen::VectorXd(3)); }),
            "Cannot fix input port 'u' of system 'g' (vector of size 2) to a vector of size 3");
}

TEST(Diagram, ExportedPortsAndNesting) {
  // inner: u -> gain 2 -> gain 3 -> y ; outer: u -> inner -> gain 5 -> y.
  DiagramBuilder inner_builder("inner");
  auto* g2 = inner_builder.AddNamedSystem("g2", std::make_unique<Gain>(2, 2.0));
  auto* g3 = inner_builder.AddNamedSystem("g3", std::make_unique<Gain>(2, 3.0));
  inner_builder.Connect(g2->get_output_port(0), g3->get_input_port(0));
  inner_builder.ExportInput(g2->get_input_port(0), "in");
  inner_builder.ExportOutput(g3->get_output_port(0), "out");
  auto inner = inner_builder.Build();
  EXPECT_TRUE(inner->HasDirectFeedthrough(0, 0));

  DiagramBuilder outer_builder("outer");
  auto* inner_ptr = outer_builder.AddSystem(std::move(inner));
  auto* g5 = outer_builder.AddNamedSystem("g5", std::make_unique<Gain>(2, 5.0));
  outer_builder.Connect(inner_ptr->GetOutputPort("out"), g5->get_input_port(0));
  outer_builder.ExportInput(inner_ptr->GetInputPort("in"), "u");
  outer_builder.ExportOutput(g5->get_output_port(0), "y");
  auto outer = outer_builder.Build();

  auto context = outer->CreateDefaultContext();
  outer->get_input_port(0).FixValue(context.get(), Eigen::Vector2d(1.0, -2.0));
  EXPECT_TRUE(outer->get_output_port(0).EvalVector(*context).isApprox(Eigen::Vector2d(30, -60)));
  // The nested leaf's context is reachable from the outer diagram.
  const Context& g3_context = outer->GetSubsystemContext(*g3, *context);
  EXPECT_TRUE(g3->get_output_port(0).EvalVector(g3_context).isApprox(Eigen::Vector2d(6, -12)));
  // The outer diagram's input reads what was fixed.
  EXPECT_TRUE(outer->get_input_port(0).EvalVector(*context).isApprox(Eigen::Vector2d(1, -2)));
  EXPECT_TRUE(outer->HasDirectFeedthrough(0, 0));
}

TEST(Diagram, OneExportedInputFeedsSeveralSubsystems) {
  DiagramBuilder builder;
  auto* a = builder.AddNamedSystem("a", std::make_unique<Gain>(1, 2.0));
  auto* b = builder.AddNamedSystem("b", std::make_unique<Gain>(1, -1.0));
  const int u = builder.ExportInput(a->get_input_port(0), "u");
  builder.ConnectInput(u, b->get_input_port(0));
  builder.ExportOutput(a->get_output_port(0), "ya");
  builder.ExportOutput(b->get_output_port(0), "yb");
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  diagram->get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Constant(1, 4.0));
  EXPECT_EQ(diagram->get_output_port(0).EvalVector(*context)[0], 8.0);
  EXPECT_EQ(diagram->get_output_port(1).EvalVector(*context)[0], -4.0);
}

TEST(Diagram, OutputsAreComputedOncePerChange) {
  DiagramBuilder builder;
  auto* source = builder.AddNamedSystem(
      "source", std::make_unique<ConstantVectorSource>(Eigen::VectorXd::Constant(1, 2.0)));
  auto* gain = builder.AddNamedSystem("gain", std::make_unique<Gain>(1, 3.0));
  auto* text = builder.AddNamedSystem("text", std::make_unique<StringSource>());
  auto* length = builder.AddNamedSystem("length", std::make_unique<StringLength>());
  builder.Connect(source->get_output_port(0), gain->get_input_port(0));
  builder.Connect(text->get_output_port(0), length->get_input_port(0));
  builder.ExportOutput(gain->get_output_port(0), "y");
  builder.ExportOutput(length->get_output_port(0), "n");
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  const LeafContext& gain_context = diagram->GetSubsystemContext(*gain, *context).as_leaf();
  const LeafContext& length_context = diagram->GetSubsystemContext(*length, *context).as_leaf();

  for (int i = 0; i < 3; ++i) EXPECT_EQ(diagram->get_output_port(0).EvalVector(*context)[0], 6.0);
  EXPECT_EQ(gain_context.output_compute_count(0), 1);

  // Time changes: the time-dependent string and its length are recomputed, the gain is not.
  diagram->get_output_port(1).EvalVector(*context);
  context->SetTime(0.5);
  diagram->get_output_port(0).EvalVector(*context);
  diagram->get_output_port(1).EvalVector(*context);
  diagram->get_output_port(1).EvalVector(*context);
  EXPECT_EQ(gain_context.output_compute_count(0), 1);
  EXPECT_EQ(length_context.output_compute_count(0), 2);

  // A parameter upstream changes: the gain's output is invalidated through the wiring.
  LeafContext& source_context =
      diagram->GetMutableSubsystemContext(*source, context.get()).as_leaf();
  source_context.get_mutable_numeric_parameter(0)[0] = -1.0;
  EXPECT_EQ(diagram->get_output_port(0).EvalVector(*context)[0], -3.0);
  EXPECT_EQ(gain_context.output_compute_count(0), 2);
  EXPECT_EQ(length_context.output_compute_count(0), 2);
}

TEST(Diagram, FixedInputChangeInvalidatesDownstream) {
  Gain gain(1, 2.0);
  auto context = gain.CreateDefaultContext();
  FixedInputPortValue& fixed =
      gain.get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Constant(1, 1.0));
  EXPECT_EQ(gain.get_output_port(0).EvalVector(*context)[0], 2.0);
  fixed.GetMutableValue<Eigen::VectorXd>()[0] = 5.0;
  EXPECT_EQ(gain.get_output_port(0).EvalVector(*context)[0], 10.0);
  EXPECT_EQ(context->as_leaf().output_compute_count(0), 2);
}

TEST(Diagram, GraphvizShowsEverySubsystemAndConnection) {
  DiagramBuilder builder("chain");
  auto* a = builder.AddNamedSystem("first", std::make_unique<Gain>(1, 1.0));
  auto* b = builder.AddNamedSystem("second", std::make_unique<Accumulator>(1, 0.01));
  builder.Connect(a->get_output_port(0), b->get_input_port(0));
  builder.ExportInput(a->get_input_port(0), "command");
  builder.ExportOutput(b->get_output_port(0), "total");
  const std::string dot = builder.Build()->GetGraphvizString();
  EXPECT_THAT(dot, HasSubstr("digraph"));
  EXPECT_THAT(dot, HasSubstr("label=\"chain\""));
  EXPECT_THAT(dot, HasSubstr("{{<u0> u}|first|{<y0> y}}"));
  EXPECT_THAT(dot, HasSubstr("{{<u0> u}|second|{<y0> y}}"));
  EXPECT_THAT(dot, HasSubstr("0->1 [tailport=y0, headport=u0"));
  EXPECT_THAT(dot, HasSubstr("label=\"command\""));
  EXPECT_THAT(dot, HasSubstr("label=\"total\""));
}

TEST(Diagram, UnnamedSystemsGetTypeNames) {
  DiagramBuilder builder;
  auto* a = builder.AddSystem<Gain>(1, 1.0);
  auto* b = builder.AddSystem<Gain>(1, 1.0);
  EXPECT_EQ(a->get_name(), "Gain_0");
  EXPECT_EQ(b->get_name(), "Gain_1");
}

}  // namespace
}  // namespace caper
