#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "framework/core/diagram.h"

namespace caper {

/// Wires systems into a Diagram. Every wiring mistake throws std::logic_error at once, with a
/// message that names both systems, both ports and the sizes or types involved:
/// - connecting ports of different sizes, a vector port to an abstract one, or abstract ports of
///   different C++ types;
/// - connecting (or exporting) an input that is already connected or exported;
/// - using a system that was not added to this builder, or adding two systems with one name;
/// - an algebraic loop (a cycle of direct feedthrough), found by Build, with the whole cycle
/// printed;
/// - using the builder after Build.
/// A system added without a name gets one from its type and its index.
class DiagramBuilder {
 public:
  explicit DiagramBuilder(std::string name = "diagram") : name_(std::move(name)) {}

  template <class S>
  S* AddSystem(std::unique_ptr<S> system) {
    S* raw = system.get();
    AddSystemImpl(std::unique_ptr<System>(std::move(system)));
    return raw;
  }
  template <class S, typename... Args>
  S* AddSystem(Args&&... args) {
    return AddSystem(std::make_unique<S>(std::forward<Args>(args)...));
  }
  template <class S>
  S* AddNamedSystem(std::string name, std::unique_ptr<S> system) {
    system->set_name(std::move(name));
    return AddSystem(std::move(system));
  }

  void Connect(const OutputPort& source, const InputPort& destination);
  /// Makes `input` an input port of the diagram (named `name`, default the port's name); returns
  /// its index.
  int ExportInput(const InputPort& input, std::string name = "");
  /// Feeds one more subsystem input from the already exported diagram input `diagram_input`.
  void ConnectInput(int diagram_input, const InputPort& input);
  int ExportOutput(const OutputPort& output, std::string name = "");

  /// Checks for algebraic loops and returns the diagram. The builder cannot be used afterwards.
  std::unique_ptr<Diagram> Build();

  const std::vector<const System*> GetSystems() const;

 private:
  void ThrowIfBuilt(const char* method) const;
  void ThrowIfNotAdded(const System& system, const char* method, const std::string& what) const;
  void ThrowIfInputTaken(const InputPort& input, const char* method) const;
  void CheckAlgebraicLoops() const;
  void AddSystemImpl(std::unique_ptr<System> system);
  int IndexOf(const System& system) const { return index_of_.at(&system); }

  struct ExportedInput {
    std::string name;
    const InputPort* model;
    std::vector<const InputPort*> destinations;
  };

  std::string name_;
  bool built_ = false;
  std::vector<std::unique_ptr<System>> systems_;
  std::map<const System*, int> index_of_;
  std::set<std::string> names_;
  std::vector<std::pair<const OutputPort*, const InputPort*>> connections_;
  std::map<const InputPort*, std::string> input_taken_by_;  // input -> what feeds it
  std::vector<ExportedInput> exported_inputs_;
  std::vector<std::pair<std::string, const OutputPort*>> exported_outputs_;
};

}  // namespace caper
