#include "framework/core/diagram_builder.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/depth_first_search.hpp>
#include <stdexcept>

namespace caper {

namespace {

// "output port 'y' of system 'a' (vector of size 2)".
std::string Describe(const PortBase& port) {
  return port.GetFullDescription() + " (" + port.GetDataDescription() + ")";
}

// The short name of a C++ type for default system names: "caper::ZeroOrderHold" -> "ZeroOrderHold".
std::string ShortTypeName(const System& system) {
  std::string name = NiceTypeName(typeid(system));
  const auto template_start = name.find('<');
  if (template_start != std::string::npos) name = name.substr(0, template_start);
  const auto colon = name.rfind("::");
  return colon == std::string::npos ? name : name.substr(colon + 2);
}

}  // namespace

void DiagramBuilder::ThrowIfBuilt(const char* method) const {
  if (built_) {
    throw std::logic_error(std::string("DiagramBuilder::") + method + ": builder '" + name_ +
                           "' has already built its diagram; use a new DiagramBuilder");
  }
}

void DiagramBuilder::ThrowIfNotAdded(const System& system, const char* method,
                                     const std::string& what) const {
  if (index_of_.count(&system) == 0) {
    throw std::logic_error(std::string("DiagramBuilder::") + method + ": system '" +
                           system.get_name() + "' (" + what + ") has not been added to builder '" +
                           name_ + "'");
  }
}

void DiagramBuilder::ThrowIfInputTaken(const InputPort& input, const char* method) const {
  auto it = input_taken_by_.find(&input);
  if (it != input_taken_by_.end()) {
    throw std::logic_error(std::string("DiagramBuilder::") + method + ": " +
                           input.GetFullDescription() + " is already connected to " + it->second);
  }
}

void DiagramBuilder::AddSystemImpl(std::unique_ptr<System> system) {
  ThrowIfBuilt("AddSystem");
  if (system == nullptr) throw std::logic_error("DiagramBuilder::AddSystem: system is null");
  if (system->get_name().empty()) {
    system->set_name(ShortTypeName(*system) + "_" + std::to_string(systems_.size()));
  }
  if (names_.count(system->get_name()) != 0) {
    throw std::logic_error("DiagramBuilder::AddSystem: builder '" + name_ +
                           "' already has a system named '" + system->get_name() +
                           "'; names must be unique within a diagram");
  }
  names_.insert(system->get_name());
  index_of_[system.get()] = static_cast<int>(systems_.size());
  systems_.push_back(std::move(system));
}

void DiagramBuilder::Connect(const OutputPort& source, const InputPort& destination) {
  ThrowIfBuilt("Connect");
  ThrowIfNotAdded(source.get_system(), "Connect", source.GetFullDescription());
  ThrowIfNotAdded(destination.get_system(), "Connect", destination.GetFullDescription());
  const std::string both = Describe(source) + " to " + Describe(destination);
  if (source.get_data_type() != destination.get_data_type()) {
    throw std::logic_error("DiagramBuilder::Connect: cannot connect " + both +
                           ": one is a vector port and the other abstract");
  }
  if (source.is_vector() && source.size() != destination.size()) {
    throw std::logic_error("DiagramBuilder::Connect: cannot connect " + both + ": sizes differ");
  }
  if (!source.is_vector() && source.value_type() != destination.value_type()) {
    throw std::logic_error("DiagramBuilder::Connect: cannot connect " + both + ": types differ");
  }
  ThrowIfInputTaken(destination, "Connect");
  input_taken_by_[&destination] = source.GetFullDescription();
  connections_.emplace_back(&source, &destination);
}

int DiagramBuilder::ExportInput(const InputPort& input, std::string name) {
  ThrowIfBuilt("ExportInput");
  ThrowIfNotAdded(input.get_system(), "ExportInput", input.GetFullDescription());
  if (name.empty()) name = input.get_name();
  for (const ExportedInput& e : exported_inputs_) {
    if (e.name == name) {
      throw std::logic_error("DiagramBuilder::ExportInput: builder '" + name_ +
                             "' already exports an input named '" + name + "'");
    }
  }
  ThrowIfInputTaken(input, "ExportInput");
  input_taken_by_[&input] = "input port '" + name + "' of diagram '" + name_ + "'";
  exported_inputs_.push_back(ExportedInput{name, &input, {&input}});
  return static_cast<int>(exported_inputs_.size()) - 1;
}

void DiagramBuilder::ConnectInput(int diagram_input, const InputPort& input) {
  ThrowIfBuilt("ConnectInput");
  ThrowIfNotAdded(input.get_system(), "ConnectInput", input.GetFullDescription());
  if (diagram_input < 0 || diagram_input >= static_cast<int>(exported_inputs_.size())) {
    throw std::logic_error("DiagramBuilder::ConnectInput: builder '" + name_ +
                           "' has no exported input " + std::to_string(diagram_input));
  }
  ExportedInput& exported = exported_inputs_[diagram_input];
  const InputPort& model = *exported.model;
  const std::string both = "diagram input '" + exported.name + "' (" + model.GetDataDescription() +
                           ") to " + Describe(input);
  if (model.get_data_type() != input.get_data_type()) {
    throw std::logic_error("DiagramBuilder::ConnectInput: cannot connect " + both +
                           ": one is a vector port and the other abstract");
  }
  if (model.is_vector() && model.size() != input.size()) {
    throw std::logic_error("DiagramBuilder::ConnectInput: cannot connect " + both +
                           ": sizes differ");
  }
  if (!model.is_vector() && model.value_type() != input.value_type()) {
    throw std::logic_error("DiagramBuilder::ConnectInput: cannot connect " + both +
                           ": types differ");
  }
  ThrowIfInputTaken(input, "ConnectInput");
  input_taken_by_[&input] = "input port '" + exported.name + "' of diagram '" + name_ + "'";
  exported.destinations.push_back(&input);
}

int DiagramBuilder::ExportOutput(const OutputPort& output, std::string name) {
  ThrowIfBuilt("ExportOutput");
  ThrowIfNotAdded(output.get_system(), "ExportOutput", output.GetFullDescription());
  if (name.empty()) name = output.get_name();
  for (const auto& e : exported_outputs_) {
    if (e.first == name) {
      throw std::logic_error("DiagramBuilder::ExportOutput: builder '" + name_ +
                             "' already exports an output named '" + name + "'");
    }
  }
  exported_outputs_.emplace_back(name, &output);
  return static_cast<int>(exported_outputs_.size()) - 1;
}

const std::vector<const System*> DiagramBuilder::GetSystems() const {
  std::vector<const System*> out;
  for (const auto& s : systems_) out.push_back(s.get());
  return out;
}

namespace {

// The port graph: one vertex per port; an edge from each output to the inputs it feeds and from
// each input to the outputs of the same system that it feeds through to.
using PortGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;

struct FoundCycle {
  PortGraph::edge_descriptor back_edge;
};

class CycleVisitor : public boost::default_dfs_visitor {
 public:
  explicit CycleVisitor(std::vector<int>* parent) : parent_(parent) {}
  void tree_edge(PortGraph::edge_descriptor e, const PortGraph& g) {
    (*parent_)[boost::target(e, g)] = static_cast<int>(boost::source(e, g));
  }
  void back_edge(PortGraph::edge_descriptor e, const PortGraph&) { throw FoundCycle{e}; }

 private:
  std::vector<int>* parent_;
};

}  // namespace

void DiagramBuilder::CheckAlgebraicLoops() const {
  // Vertex numbering: inputs of system i at in_base[i] + p, outputs at out_base[i] + p.
  std::vector<int> in_base, out_base;
  std::vector<const PortBase*> port_of_vertex;
  for (const auto& s : systems_) {
    in_base.push_back(static_cast<int>(port_of_vertex.size()));
    for (int p = 0; p < s->num_input_ports(); ++p) port_of_vertex.push_back(&s->get_input_port(p));
    out_base.push_back(static_cast<int>(port_of_vertex.size()));
    for (int p = 0; p < s->num_output_ports(); ++p) {
      port_of_vertex.push_back(&s->get_output_port(p));
    }
  }
  PortGraph graph(port_of_vertex.size());
  for (size_t i = 0; i < systems_.size(); ++i) {
    const System& s = *systems_[i];
    for (int u = 0; u < s.num_input_ports(); ++u) {
      for (int y = 0; y < s.num_output_ports(); ++y) {
        if (s.HasDirectFeedthrough(u, y)) boost::add_edge(in_base[i] + u, out_base[i] + y, graph);
      }
    }
  }
  for (const auto& [source, destination] : connections_) {
    boost::add_edge(out_base[IndexOf(source->get_system())] + source->get_index(),
                    in_base[IndexOf(destination->get_system())] + destination->get_index(), graph);
  }
  std::vector<int> parent(port_of_vertex.size(), -1);
  try {
    boost::depth_first_search(graph, boost::visitor(CycleVisitor(&parent)));
  } catch (const FoundCycle& found) {
    // The back edge closes a path of the DFS tree: walk it back from its source to its target.
    const int head = static_cast<int>(boost::target(found.back_edge, graph));
    std::vector<int> cycle{static_cast<int>(boost::source(found.back_edge, graph))};
    while (cycle.back() != head) cycle.push_back(parent[cycle.back()]);
    std::string text;
    for (auto it = cycle.rbegin(); it != cycle.rend(); ++it) {
      text += port_of_vertex[*it]->GetFullDescription() + " -> ";
    }
    text += port_of_vertex[head]->GetFullDescription();
    throw std::logic_error("DiagramBuilder::Build: builder '" + name_ +
                           "' has an algebraic loop: " + text);
  }
}

std::unique_ptr<Diagram> DiagramBuilder::Build() {
  ThrowIfBuilt("Build");
  CheckAlgebraicLoops();
  built_ = true;

  auto diagram = std::unique_ptr<Diagram>(new Diagram(name_));
  auto ref = [this](const PortBase& port) {
    return Diagram::PortRef{IndexOf(port.get_system()), port.get_index()};
  };
  for (const auto& [source, destination] : connections_) {
    diagram->connections_.push_back(Diagram::Connection{ref(*source), ref(*destination)});
  }
  for (const ExportedInput& e : exported_inputs_) {
    diagram->AddInputPort(e.name, e.model->get_data_type(), e.model->size(), e.model->value_type());
    std::vector<Diagram::PortRef> destinations;
    for (const InputPort* d : e.destinations) destinations.push_back(ref(*d));
    diagram->exported_inputs_.push_back(std::move(destinations));
  }
  for (const auto& [name, output] : exported_outputs_) {
    diagram->AddOutputPort(name, output->get_data_type(), output->size(), output->value_type());
    diagram->exported_outputs_.push_back(ref(*output));
  }

  // Diagram feedthrough: input i reaches output j through the port graph. Small graphs: a
  // depth-first walk per input is plenty.
  const int num_in = static_cast<int>(exported_inputs_.size());
  const int num_out = static_cast<int>(exported_outputs_.size());
  diagram->feedthrough_.assign(num_in, std::vector<bool>(num_out, false));
  for (int i = 0; i < num_in; ++i) {
    std::set<std::pair<int, int>> seen_inputs;  // (system, input port)
    std::vector<std::pair<int, int>> stack;
    for (const InputPort* d : exported_inputs_[i].destinations) {
      stack.emplace_back(IndexOf(d->get_system()), d->get_index());
    }
    while (!stack.empty()) {
      auto [system, port] = stack.back();
      stack.pop_back();
      if (!seen_inputs.insert({system, port}).second) continue;
      const System& s = *systems_[system];
      for (int y = 0; y < s.num_output_ports(); ++y) {
        if (!s.HasDirectFeedthrough(port, y)) continue;
        for (int j = 0; j < num_out; ++j) {
          const OutputPort* out = exported_outputs_[j].second;
          if (&out->get_system() == &s && out->get_index() == y) diagram->feedthrough_[i][j] = true;
        }
        for (const auto& [source, destination] : connections_) {
          if (&source->get_system() == &s && source->get_index() == y) {
            stack.emplace_back(IndexOf(destination->get_system()), destination->get_index());
          }
        }
      }
    }
  }

  for (auto& system : systems_) {
    diagram->index_of_[system.get()] = static_cast<int>(diagram->systems_.size());
    diagram->systems_.push_back(std::move(system));
  }
  systems_.clear();
  index_of_.clear();
  return diagram;
}

}  // namespace caper
