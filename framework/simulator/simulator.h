#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/clock.h"
#include "framework/core/leaf_system.h"
#include "framework/core/system.h"
#include "framework/simulator/integrator.h"

namespace caper {

/// What a monitor says after each step.
struct MonitorResult {
  bool stop = false;
  std::string reason;
  static MonitorResult Continue() { return {}; }
  static MonitorResult Stop(std::string why) { return {true, std::move(why)}; }
};

/// How an AdvanceTo call ended.
struct SimulatorStatus {
  double time = 0.0;
  bool reached_final_time = false;
  std::string stop_reason;  // the monitor's reason when it stopped the run
};

/// Counters since Initialize.
struct SimulatorStatistics {
  long steps = 0;  // intervals between consecutive event times (or the final time)
  long discrete_updates = 0;
  long unrestricted_updates = 0;
  long publishes = 0;
  long reinitializations = 0;  // integrator restarts caused by events
};

/// Advances a system (usually a Diagram) through time.
///
/// Events live on an integer nanosecond clock: a periodic event with period P and offset O fires at
/// O + kP exactly, so a 1 kHz and a 10 kHz update that coincide are simultaneous. At each event
/// time, every update due (discrete and unrestricted, of every leaf) reads the state from before
/// that instant; then all are applied together; then the publish events due run, reading the new
/// state. AdvanceTo(t) handles the events in [now, t): events due exactly at t fire at the start of
/// the next AdvanceTo, so 1 s of a 1 kHz update from t = 0 is exactly 1000 updates.
///
/// Between events, the continuous state of all leaves (concatenated) is integrated by the
/// Integrator (default: ArkodeIntegrator, explicit, rtol 1e-6, atol 1e-8). After the updates at an
/// instant, the integrator is re-initialized only if they changed something the time derivatives
/// of some leaf depend on (see LeafSystem::DeclareTimeDerivativesPrerequisites).
///
/// A monitor, called after every step, can stop the run with a reason.
/// Throws: std::invalid_argument for a final time before the current time or not a whole
/// nanosecond; whatever a block or the integrator throws propagates (the time is in the message).
class Simulator {
 public:
  explicit Simulator(const System& system, std::unique_ptr<Context> context = nullptr);
  ~Simulator();

  const System& get_system() const { return system_; }
  Context& get_mutable_context() { return *context_; }
  const Context& get_context() const { return *context_; }

  /// Replaces the integrator (before Initialize, or between AdvanceTo calls: it then restarts from
  /// the current state).
  void set_integrator(std::unique_ptr<Integrator> integrator);
  Integrator& get_integrator() { return *integrator_; }
  const Integrator& get_integrator() const { return *integrator_; }

  void set_monitor(std::function<MonitorResult(const Context&)> monitor) {
    monitor_ = std::move(monitor);
  }

  /// Runs the initialization events and prepares the integrator. Called by the first AdvanceTo if
  /// not called before. The context's time must be a whole number of nanoseconds.
  void Initialize();
  SimulatorStatus AdvanceTo(double final_time);

  const SimulatorStatistics& statistics() const { return statistics_; }
  /// The current time on the integer clock.
  TimeNs time_ns() const { return now_ns_; }

 private:
  struct Leaf {
    const LeafSystem* system;
    LeafContext* context;
    int xc_offset;
    int xc_size;
    DiscreteValues discrete_scratch;
    LeafState state_scratch;
    bool scratch_loaded = false;
    bool discrete_pending = false;
    bool unrestricted_pending = false;
  };
  struct Scheduled {
    int leaf;
    const LeafEvent* event;
    TimeNs period_ns;
    TimeNs next_ns;
  };

  void HandleEventsDueNow();
  void RunUpdates(const std::vector<std::pair<int, const LeafEvent*>>& updates);
  void LoadScratch(Leaf* leaf, bool unrestricted);
  void GatherState(Eigen::VectorXd* x) const;
  void ScatterState(const Eigen::Ref<const Eigen::VectorXd>& x);
  void EvalDerivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                       Eigen::Ref<Eigen::VectorXd> xdot);
  void MarkDerivativesFresh();
  bool DerivativesInvalidated() const;
  void RunPerStepPublishes();

  const System& system_;
  std::unique_ptr<Context> context_;
  std::unique_ptr<Integrator> integrator_;
  std::function<MonitorResult(const Context&)> monitor_;
  bool initialized_ = false;
  TimeNs now_ns_ = 0;
  std::vector<Leaf> leaves_;
  std::vector<int> continuous_leaves_;
  std::vector<Scheduled> scheduled_;
  std::vector<std::pair<int, const LeafEvent*>> due_updates_;
  std::vector<std::pair<int, const LeafEvent*>> due_publishes_;
  Eigen::VectorXd x_;
  SimulatorStatistics statistics_;
};

}  // namespace caper
