#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>

namespace caper {

/// Counters kept by every integrator, cumulative since construction.
struct IntegratorStatistics {
  long steps = 0;                   // accepted internal steps
  long derivative_evaluations = 0;  // calls of the derivative function (incl. for Jacobians)
  long reinitializations = 0;       // restarts after a discontinuity
};

/// Settings shared by the integrators; each says which it honours.
struct IntegratorSettings {
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-8;
  /// Largest internal step (0: no limit).
  double max_step = 0.0;
  /// When positive, take steps of exactly this size (shortened only to land on a stop time).
  double fixed_step = 0.0;
  /// Internal steps allowed in one IntegrateTo call before it fails.
  long max_steps_per_call = 1'000'000;
};

/// Integrates dx/dt = f(t, x) between the simulator's events. The simulator calls Initialize once,
/// IntegrateTo for each interval between events, and Reinitialize whenever an event changed f or x
/// discontinuously (a one-step method then only discards what it carried over from the last step;
/// a multistep method restarts at order 1).
///
/// Throws: std::invalid_argument on invalid settings; std::runtime_error naming the integrator,
/// the time and the solver's own flag when a step fails; any exception f throws is rethrown.
class Integrator {
 public:
  using Derivatives = std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                                         Eigen::Ref<Eigen::VectorXd> xdot)>;

  virtual ~Integrator() = default;
  virtual std::string name() const = 0;

  void Initialize(Derivatives f, double t0, const Eigen::VectorXd& x0);
  void Reinitialize(double t, const Eigen::VectorXd& x);
  /// Advances from the current time to exactly `t_stop` (>= the current time) and writes x(t_stop).
  void IntegrateTo(double t_stop, Eigen::VectorXd* x);

  double time() const { return t_; }
  const IntegratorStatistics& statistics() const;
  const IntegratorSettings& settings() const { return settings_; }

 protected:
  explicit Integrator(IntegratorSettings settings);
  /// Calls f and counts the call.
  void EvalDerivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                       Eigen::Ref<Eigen::VectorXd> xdot) {
    ++statistics_.derivative_evaluations;
    f_(t, x, xdot);
  }
  virtual void DoInitialize(double t0, const Eigen::VectorXd& x0) = 0;
  virtual void DoReinitialize(double t, const Eigen::VectorXd& x) = 0;
  virtual void DoIntegrateTo(double t_stop, Eigen::VectorXd* x) = 0;
  /// Steps taken, as the back end counts them (cumulative).
  virtual long DoCountSteps() const = 0;

  IntegratorSettings settings_;

 private:
  Derivatives f_;
  double t_ = 0.0;
  bool initialized_ = false;
  mutable IntegratorStatistics statistics_;
};

}  // namespace caper
