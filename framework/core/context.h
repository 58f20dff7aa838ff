#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "framework/core/abstract_value.h"

namespace caper {

class System;
class LeafContext;
class DiagramContext;

/// Everything that varies while a System runs: time, state, parameters and fixed input values, plus
/// the cache of computed outputs. A LeafContext belongs to one LeafSystem; a DiagramContext is the
/// tree of its subsystems' contexts. The System itself is const while it runs.
class Context {
 public:
  virtual ~Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  double get_time() const { return time_; }
  /// Sets the time here and in every subcontext; invalidates what depends on time.
  virtual void SetTime(double time) = 0;

  /// The system this context belongs to.
  const System& get_system() const { return *system_; }
  virtual bool is_diagram_context() const = 0;

  /// Total size of the continuous state (of every leaf below, for a diagram).
  virtual int num_continuous_states() const = 0;

  /// Downcasts that throw std::logic_error naming the system when the context is of the other kind.
  const LeafContext& as_leaf() const;
  LeafContext& as_leaf();
  const DiagramContext& as_diagram() const;
  DiagramContext& as_diagram();

 protected:
  explicit Context(const System* system) : system_(system) {}
  double time_ = 0.0;

 private:
  const System* system_;
};

}  // namespace caper
