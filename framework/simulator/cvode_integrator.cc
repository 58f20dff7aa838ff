#include "framework/simulator/cvode_integrator.h"

#include <cvode/cvode.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "framework/simulator/sundials_support.h"

namespace caper {

CvodeIntegrator::CvodeIntegrator(IntegratorSettings settings, Method method)
    : Integrator(settings), method_(method) {
  if (settings_.fixed_step > 0) {
    throw std::invalid_argument(
        "CVODE: settings.fixed_step is not supported (its multistep methods choose their own "
        "steps); use ArkodeIntegrator or Rk4Integrator for a fixed step");
  }
}

CvodeIntegrator::~CvodeIntegrator() {
  if (memory_ != nullptr) CVodeFree(&memory_);
  if (nonlinear_solver_ != nullptr)
    SUNNonlinSolFree(static_cast<SUNNonlinearSolver>(nonlinear_solver_));
}

void CvodeIntegrator::DoInitialize(double t0, const Eigen::VectorXd& x0) {
  if (memory_ != nullptr) CVodeFree(&memory_);
  workspace_ = std::make_unique<internal::SundialsWorkspace>();
  internal::SundialsWorkspace& w = *workspace_;
  w.rhs = [this](double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                 Eigen::Ref<Eigen::VectorXd> xdot) { EvalDerivatives(t, x, xdot); };
  w.SetState(x0);
  memory_ = CVodeCreate(method_ == Method::kBdf ? CV_BDF : CV_ADAMS, w.context);
  if (memory_ == nullptr) throw std::runtime_error(name() + ": CVodeCreate failed");
  w.Check(CVodeInit(memory_, &internal::SundialsWorkspace::Trampoline, t0, w.y), name(),
          "CVodeInit", t0);
  w.Check(CVodeSetUserData(memory_, &w), name(), "CVodeSetUserData", t0);
  const IntegratorSettings& s = settings_;
  w.Check(CVodeSStolerances(memory_, s.relative_tolerance, s.absolute_tolerance), name(),
          "CVodeSStolerances", t0);
  w.Check(CVodeSetMaxNumSteps(memory_, s.max_steps_per_call), name(), "CVodeSetMaxNumSteps", t0);
  if (s.max_step > 0) w.Check(CVodeSetMaxStep(memory_, s.max_step), name(), "CVodeSetMaxStep", t0);
  if (method_ == Method::kBdf) {
    w.CreateDenseSolver();
    w.Check(CVodeSetLinearSolver(memory_, w.solver, w.matrix), name(), "CVodeSetLinearSolver", t0);
  } else {
    SUNNonlinearSolver nls = SUNNonlinSol_FixedPoint(w.y, 0, w.context);
    nonlinear_solver_ = nls;
    w.Check(CVodeSetNonlinearSolver(memory_, nls), name(), "CVodeSetNonlinearSolver", t0);
  }
  steps_before_reinit_ = 0;
}

long CvodeIntegrator::CurrentSteps() const {
  long steps = 0;
  if (memory_ != nullptr) CVodeGetNumSteps(memory_, &steps);
  return steps;
}

void CvodeIntegrator::DoReinitialize(double t, const Eigen::VectorXd& x) {
  internal::SundialsWorkspace& w = *workspace_;
  steps_before_reinit_ += CurrentSteps();
  w.SetState(x);
  w.Check(CVodeReInit(memory_, t, w.y), name(), "CVodeReInit", t);
}

void CvodeIntegrator::DoIntegrateTo(double t_stop, Eigen::VectorXd* x) {
  internal::SundialsWorkspace& w = *workspace_;
  double t_reached = time();
  w.Check(CVodeSetStopTime(memory_, t_stop), name(), "CVodeSetStopTime", t_reached);
  w.Check(CVode(memory_, t_stop, w.y, &t_reached, CV_NORMAL), name(), "CVode", t_reached);
  w.GetState(x);
}

long CvodeIntegrator::DoCountSteps() const { return steps_before_reinit_ + CurrentSteps(); }

}  // namespace caper
