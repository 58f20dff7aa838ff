#include "framework/core/diagram.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphviz.hpp>
#include <sstream>
#include <stdexcept>

#include "framework/core/leaf_context.h"
#include "framework/core/leaf_system.h"

namespace caper {

std::unique_ptr<Context> Diagram::CreateDefaultContext() const {
  std::vector<std::unique_ptr<Context>> children;
  children.reserve(systems_.size());
  for (const auto& system : systems_) children.push_back(system->CreateDefaultContext());
  auto context = std::make_unique<DiagramContext>(this, std::move(children));
  std::vector<InputSink> sinks;
  for (const Connection& c : connections_) {
    LeafOutputRef source;
    systems_[c.output.system]->ResolveOutput(
        c.output.port, &context->mutable_subcontext(c.output.system), &source);
    sinks.clear();
    systems_[c.input.system]->ResolveInput(c.input.port,
                                           &context->mutable_subcontext(c.input.system), &sinks);
    for (const InputSink& sink : sinks) {
      sink.context->ConnectInput(sink.port, source.system, source.context, source.port);
    }
  }
  return context;
}

int Diagram::num_continuous_states() const {
  int n = 0;
  for (const auto& system : systems_) n += system->num_continuous_states();
  return n;
}

bool Diagram::HasDirectFeedthrough(int input, int output) const {
  get_input_port(input);
  get_output_port(output);
  return feedthrough_[input][output];
}

const System& Diagram::GetSubsystemByName(const std::string& name) const {
  for (const auto& system : systems_) {
    if (system->get_name() == name) return *system;
  }
  std::string names;
  for (const auto& system : systems_)
    names += (names.empty() ? "'" : ", '") + system->get_name() + "'";
  throw std::logic_error("Diagram '" + get_name() + "' has no subsystem named '" + name +
                         "' (its subsystems: " + names + ")");
}

bool Diagram::FindPath(const System& subsystem, std::vector<int>* path) const {
  auto it = index_of_.find(&subsystem);
  if (it != index_of_.end()) {
    path->push_back(it->second);
    return true;
  }
  for (int i = 0; i < num_subsystems(); ++i) {
    if (const auto* child = dynamic_cast<const Diagram*>(systems_[i].get())) {
      path->push_back(i);
      if (child->FindPath(subsystem, path)) return true;
      path->pop_back();
    }
  }
  return false;
}

const Context& Diagram::GetSubsystemContext(const System& subsystem, const Context& context) const {
  return GetMutableSubsystemContext(subsystem, const_cast<Context*>(&context));
}

Context& Diagram::GetMutableSubsystemContext(const System& subsystem, Context* context) const {
  ValidateContext(*context);
  std::vector<int> path;
  if (!FindPath(subsystem, &path)) {
    throw std::logic_error("System '" + subsystem.get_name() + "' is not a subsystem of diagram '" +
                           get_name() + "'");
  }
  Context* current = context;
  for (int index : path) current = &current->as_diagram().mutable_subcontext(index);
  return *current;
}

Eigen::VectorXd Diagram::GetContinuousState(const Context& context) const {
  ValidateContext(context);
  std::vector<LeafInstance> leaves;
  CollectLeaves(const_cast<Context*>(&context), &leaves);
  Eigen::VectorXd x(num_continuous_states());
  int offset = 0;
  for (const LeafInstance& leaf : leaves) {
    const Eigen::VectorXd& xc = leaf.context->get_continuous_state();
    x.segment(offset, xc.size()) = xc;
    offset += static_cast<int>(xc.size());
  }
  return x;
}

void Diagram::SetContinuousState(Context* context,
                                 const Eigen::Ref<const Eigen::VectorXd>& x) const {
  ValidateContext(*context);
  if (x.size() != num_continuous_states()) {
    throw std::invalid_argument("Diagram '" + get_name() + "': continuous state has size " +
                                std::to_string(num_continuous_states()) + ", not " +
                                std::to_string(x.size()));
  }
  std::vector<LeafInstance> leaves;
  CollectLeaves(context, &leaves);
  int offset = 0;
  for (const LeafInstance& leaf : leaves) {
    const int n = leaf.context->num_continuous_states();
    if (n > 0) leaf.context->SetContinuousState(x.segment(offset, n));
    offset += n;
  }
}

void Diagram::CalcTimeDerivatives(const Context& context,
                                  Eigen::Ref<Eigen::VectorXd> derivatives) const {
  ValidateContext(context);
  std::vector<LeafInstance> leaves;
  CollectLeaves(const_cast<Context*>(&context), &leaves);
  int offset = 0;
  for (const LeafInstance& leaf : leaves) {
    const int n = leaf.context->num_continuous_states();
    if (n > 0) leaf.system->CalcTimeDerivatives(*leaf.context, derivatives.segment(offset, n));
    offset += n;
  }
}

void Diagram::ResolveOutput(int port, Context* context, LeafOutputRef* out) const {
  const PortRef& ref = exported_outputs_[port];
  systems_[ref.system]->ResolveOutput(ref.port,
                                      &context->as_diagram().mutable_subcontext(ref.system), out);
}

void Diagram::ResolveInput(int port, Context* context, std::vector<InputSink>* sinks) const {
  for (const PortRef& ref : exported_inputs_[port]) {
    systems_[ref.system]->ResolveInput(
        ref.port, &context->as_diagram().mutable_subcontext(ref.system), sinks);
  }
}

void Diagram::CollectLeaves(Context* context, std::vector<LeafInstance>* leaves) const {
  DiagramContext& diagram_context = context->as_diagram();
  for (int i = 0; i < num_subsystems(); ++i) {
    systems_[i]->CollectLeaves(&diagram_context.mutable_subcontext(i), leaves);
  }
}

const AbstractValue& Diagram::DoEvalInput(const Context& context, int port) const {
  const DiagramContext& diagram_context = context.as_diagram();
  if (const FixedInputPortValue* fixed = diagram_context.fixed_input(port)) {
    return fixed->get_value();
  }
  // Every destination of an exported input reads the same source: ask the first.
  const PortRef& ref = exported_inputs_[port].front();
  const Context& sub = diagram_context.subcontext(ref.system);
  if (!systems_[ref.system]->HasInputValue(sub, ref.port)) {
    throw std::logic_error(get_input_port(port).GetFullDescription() +
                           " is neither connected nor fixed");
  }
  return systems_[ref.system]->EvalAbstractInput(sub, ref.port);
}

bool Diagram::DoHasInputValue(const Context& context, int port) const {
  const DiagramContext& diagram_context = context.as_diagram();
  if (diagram_context.fixed_input(port) != nullptr) return true;
  const PortRef& ref = exported_inputs_[port].front();
  return systems_[ref.system]->HasInputValue(diagram_context.subcontext(ref.system), ref.port);
}

const AbstractValue& Diagram::DoEvalOutput(const Context& context, int port) const {
  const PortRef& ref = exported_outputs_[port];
  return systems_[ref.system]->EvalAbstractOutput(context.as_diagram().subcontext(ref.system),
                                                  ref.port);
}

FixedInputPortValue& Diagram::DoFixInput(Context* context, int port,
                                         std::unique_ptr<AbstractValue> value) const {
  DiagramContext& diagram_context = context->as_diagram();
  if (const FixedInputPortValue* existing = diagram_context.fixed_input(port)) {
    auto* mutable_existing = const_cast<FixedInputPortValue*>(existing);
    mutable_existing->GetMutableAbstractValue().SetFrom(*value);
    return *mutable_existing;
  }
  std::vector<InputSink> sinks;
  ResolveInput(port, context, &sinks);
  for (const InputSink& sink : sinks) {
    const LeafContext::InputSource& source = sink.context->input_source(sink.port);
    if (source.system != nullptr) {
      throw std::logic_error("Cannot fix " + get_input_port(port).GetFullDescription() +
                             ": it is connected to " +
                             source.system->get_output_port(source.port).GetFullDescription());
    }
  }
  FixedInputPortValue& fixed = diagram_context.AdoptFixedValue(port, std::move(value));
  for (const InputSink& sink : sinks) sink.context->ConnectInputToFixedValue(sink.port, &fixed);
  return fixed;
}

// GCC 12 reports -Wmaybe-uninitialized in Boost 1.74's edge iterator, inlined below: a false
// positive (the boost::optional it names is read only when engaged).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace {

struct GraphvizVertex {
  std::string statement;  // the node's attributes, e.g. [shape=record, label="..."]
};
struct GraphvizEdge {
  std::string tail;
  std::string head;
};
using GraphvizGraph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, GraphvizVertex, GraphvizEdge>;

// System::GetGraphvizNode writes "id [attributes];\n"; keep the attributes.
std::string NodeAttributes(const System& system) {
  const std::string node = system.GetGraphvizNode("x");
  return node.substr(2, node.size() - 4);
}

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string Diagram::DoGetGraphvizString() const {
  GraphvizGraph graph;
  for (const auto& system : systems_) {
    boost::add_vertex(GraphvizVertex{NodeAttributes(*system)}, graph);
  }
  const int n = num_subsystems();
  for (int i = 0; i < num_input_ports(); ++i) {
    boost::add_vertex(
        GraphvizVertex{"[shape=plaintext, label=" + Quote(get_input_port(i).get_name()) + "]"},
        graph);
    for (const PortRef& ref : exported_inputs_[i]) {
      boost::add_edge(n + i, ref.system, GraphvizEdge{"", "u" + std::to_string(ref.port)}, graph);
    }
  }
  for (int i = 0; i < num_output_ports(); ++i) {
    boost::add_vertex(
        GraphvizVertex{"[shape=plaintext, label=" + Quote(get_output_port(i).get_name()) + "]"},
        graph);
    const PortRef& ref = exported_outputs_[i];
    boost::add_edge(ref.system, n + num_input_ports() + i,
                    GraphvizEdge{"y" + std::to_string(ref.port), ""}, graph);
  }
  for (const Connection& c : connections_) {
    boost::add_edge(
        c.output.system, c.input.system,
        GraphvizEdge{"y" + std::to_string(c.output.port), "u" + std::to_string(c.input.port)},
        graph);
  }
  std::ostringstream out;
  boost::write_graphviz(
      out, graph,
      [&graph](std::ostream& os, GraphvizGraph::vertex_descriptor v) { os << graph[v].statement; },
      [&graph](std::ostream& os, GraphvizGraph::edge_descriptor e) {
        const GraphvizEdge& edge = graph[e];
        os << "[";
        if (!edge.tail.empty()) os << "tailport=" << edge.tail << ", ";
        if (!edge.head.empty()) os << "headport=" << edge.head << ", ";
        os << "arrowsize=0.6]";
      },
      [this](std::ostream& os) { os << "rankdir=LR;\nlabel=" << Quote(get_name()) << ";\n"; });
  return out.str();
}

#pragma GCC diagnostic pop

}  // namespace caper
