#include "framework/simulator/arkode_integrator.h"

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>

#include <sundials/sundials_config.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "framework/simulator/sundials_support.h"

namespace caper {
namespace {

// Whether ERKStep of this SUNDIALS mistakes a table for first-same-as-last (see the header).
bool MistakenForFsal(ARKodeButcherTable table) {
#if SUNDIALS_VERSION_MAJOR > 6 || (SUNDIALS_VERSION_MAJOR == 6 && SUNDIALS_VERSION_MINOR >= 6)
  (void)table;
  return false;
#else
  const int s = table->stages;
  if (std::abs(table->c[s - 1] - 1.0) > 1e-12) return false;
  for (int j = 0; j < s; ++j) {
    if (std::abs(table->A[s - 1][j] - table->b[j]) > 1e-12) return true;
  }
  return false;
#endif
}

// A table ARKODE does not ship, built from its coefficients (A row-major). `first_same_as_last`:
// give RK4 the fifth stage that lets ERKStep reuse it (see the header).
ARKodeButcherTable CustomTable(int id, bool first_same_as_last) {
  if (id == ArkodeIntegrator::kClassicalRk4) {
    // Kutta's RK4, c = (0, ½, ½, 1), b = (⅙, ⅓, ⅓, ⅙); the fifth stage, at the new solution (A's
    // last row = b, b_5 = 0), is the same method first-same-as-last: its evaluation is the next
    // step's first, and a step costs four evaluations.
    double c[5] = {0.0, 0.5, 0.5, 1.0, 1.0};
    double a[25] = {0.0,       0.0,       0.0,       0.0,       0.0,  //
                    0.5,       0.0,       0.0,       0.0,       0.0,  //
                    0.0,       0.5,       0.0,       0.0,       0.0,  //
                    0.0,       0.0,       1.0,       0.0,       0.0,  //
                    1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0, 0.0};
    double b[5] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0, 0.0};
    if (!first_same_as_last) {
      double a4[16] = {0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0,
                       0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0};
      return ARKodeButcherTable_Create(4, 4, 0, c, a4, b, nullptr);
    }
    return ARKodeButcherTable_Create(5, 4, 0, c, a, b, nullptr);
  }
  // Ralston: c = (0, ⅔), a21 = ⅔, b = (¼, ¾).
  double c[2] = {0.0, 2.0 / 3.0};
  double a[4] = {0.0, 0.0, 2.0 / 3.0, 0.0};
  double b[2] = {0.25, 0.75};
  return ARKodeButcherTable_Create(2, 2, 0, c, a, b, nullptr);
}

}  // namespace

ArkodeIntegrator::ArkodeIntegrator(IntegratorSettings settings, Method method, int butcher_table)
    : Integrator(settings),
      method_(method),
      butcher_table_(butcher_table),
      fresh_stages_(method == Method::kExplicit && settings.fixed_step > 0) {}

ArkodeIntegrator::~ArkodeIntegrator() { Free(); }

bool ArkodeIntegrator::uses_erkstep() const {
  return method_ == Method::kExplicit && !fresh_stages_;
}

void ArkodeIntegrator::Free() {
  if (memory_ == nullptr) return;
  if (uses_erkstep()) {
    ERKStepFree(&memory_);
  } else {
    ARKStepFree(&memory_);
  }
  memory_ = nullptr;
}

std::string ArkodeIntegrator::name() const {
  return method_ == Method::kExplicit ? "ARKODE ERK" : "ARKODE DIRK";
}

ARKodeButcherTable ArkodeIntegrator::ExplicitTable() const {
  ARKodeButcherTable table =
      butcher_table_ < -1
          ? CustomTable(butcher_table_, /*first_same_as_last=*/!fresh_stages_)
          : ARKodeButcherTable_LoadERK(static_cast<ARKODE_ERKTableID>(
                butcher_table_ >= 0 ? butcher_table_ : ARKODE_DORMAND_PRINCE_7_4_5));
  if (table == nullptr) {
    throw std::invalid_argument(name() + ": no explicit Butcher table " +
                                std::to_string(butcher_table_));
  }
  if (!fresh_stages_ && MistakenForFsal(table)) {
    ARKodeButcherTable_Free(table);
    throw std::invalid_argument(
        name() + ": explicit table " + std::to_string(butcher_table_) +
        " has c_s = 1 without being first-same-as-last, which SUNDIALS " SUNDIALS_VERSION
        " integrates wrongly with error control (LLNL/sundials issue 311); pick another table");
  }
  return table;
}

void ArkodeIntegrator::DoInitialize(double t0, const Eigen::VectorXd& x0) {
  Free();
  workspace_ = std::make_unique<internal::SundialsWorkspace>();
  internal::SundialsWorkspace& w = *workspace_;
  w.rhs = [this](double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                 Eigen::Ref<Eigen::VectorXd> xdot) { EvalDerivatives(t, x, xdot); };
  w.SetState(x0);
  const IntegratorSettings& s = settings_;
  if (uses_erkstep()) {
    memory_ = ERKStepCreate(&internal::SundialsWorkspace::Trampoline, t0, w.y, w.context);
    if (memory_ == nullptr) throw std::runtime_error(name() + ": ERKStepCreate failed");
    w.Check(ERKStepSetUserData(memory_, &w), name(), "ERKStepSetUserData", t0);
    w.Check(ERKStepSStolerances(memory_, s.relative_tolerance, s.absolute_tolerance), name(),
            "ERKStepSStolerances", t0);
    ARKodeButcherTable table = ExplicitTable();
    const int status = ERKStepSetTable(memory_, table);
    ARKodeButcherTable_Free(table);  // ERKStep keeps its own copy
    w.Check(status, name(), "ERKStepSetTable", t0);
    w.Check(ERKStepSetMaxNumSteps(memory_, s.max_steps_per_call), name(), "ERKStepSetMaxNumSteps",
            t0);
    if (s.max_step > 0) w.Check(ERKStepSetMaxStep(memory_, s.max_step), name(), "SetMaxStep", t0);
    return;
  }
  const bool implicit = method_ == Method::kDiagonallyImplicit;
  ARKRhsFn f = &internal::SundialsWorkspace::Trampoline;
  memory_ = implicit ? ARKStepCreate(nullptr, f, t0, w.y, w.context)
                     : ARKStepCreate(f, nullptr, t0, w.y, w.context);
  if (memory_ == nullptr) throw std::runtime_error(name() + ": ARKStepCreate failed");
  w.Check(ARKStepSetUserData(memory_, &w), name(), "ARKStepSetUserData", t0);
  w.Check(ARKStepSStolerances(memory_, s.relative_tolerance, s.absolute_tolerance), name(),
          "ARKStepSStolerances", t0);
  if (implicit) {
    w.CreateDenseSolver();
    w.Check(ARKStepSetLinearSolver(memory_, w.solver, w.matrix), name(), "ARKStepSetLinearSolver",
            t0);
    const int table = butcher_table_ >= 0 ? butcher_table_ : ARKODE_ARK436L2SA_DIRK_6_3_4;
    w.Check(ARKStepSetTableNum(memory_, static_cast<ARKODE_DIRKTableID>(table), ARKODE_ERK_NONE),
            name(), "ARKStepSetTableNum", t0);
  } else {
    // The Lagrange interpolant keeps past solutions only; the Hermite one would need f at the end
    // of every step, which is the evaluation a fresh-stage stepper exists to save.
    w.Check(ARKStepSetInterpolantType(memory_, ARK_INTERP_LAGRANGE), name(),
            "ARKStepSetInterpolantType", t0);
    ARKodeButcherTable table = ExplicitTable();
    const int status = ARKStepSetTables(memory_, table->q, table->p, nullptr, table);
    ARKodeButcherTable_Free(table);  // ARKStep keeps its own copy
    w.Check(status, name(), "ARKStepSetTables", t0);
  }
  w.Check(ARKStepSetMaxNumSteps(memory_, s.max_steps_per_call), name(), "ARKStepSetMaxNumSteps",
          t0);
  if (s.max_step > 0) w.Check(ARKStepSetMaxStep(memory_, s.max_step), name(), "SetMaxStep", t0);
  if (s.fixed_step > 0) {
    w.Check(ARKStepSetFixedStep(memory_, s.fixed_step), name(), "ARKStepSetFixedStep", t0);
  }
}

void ArkodeIntegrator::DoReinitialize(double t, const Eigen::VectorXd& x) {
  internal::SundialsWorkspace& w = *workspace_;
  // A fresh-stage stepper carries nothing from the last step but the solution: when an event
  // changed f and not x, there is nothing to discard.
  if (fresh_stages_ && w.HoldsState(x)) return;
  w.SetState(x);
  if (uses_erkstep()) {
    w.Check(ERKStepReset(memory_, t, w.y), name(), "ERKStepReset", t);
  } else {
    w.Check(ARKStepReset(memory_, t, w.y), name(), "ARKStepReset", t);
  }
}

void ArkodeIntegrator::DoIntegrateTo(double t_stop, Eigen::VectorXd* x) {
  internal::SundialsWorkspace& w = *workspace_;
  double t_reached = time();
  if (uses_erkstep()) {
    w.Check(ERKStepSetStopTime(memory_, t_stop), name(), "ERKStepSetStopTime", t_reached);
    w.Check(ERKStepEvolve(memory_, t_stop, w.y, &t_reached, ARK_NORMAL), name(), "ERKStepEvolve",
            t_reached);
  } else {
    w.Check(ARKStepSetStopTime(memory_, t_stop), name(), "ARKStepSetStopTime", t_reached);
    w.Check(ARKStepEvolve(memory_, t_stop, w.y, &t_reached, ARK_NORMAL), name(), "ARKStepEvolve",
            t_reached);
  }
  w.GetState(x);
}

long ArkodeIntegrator::DoCountSteps() const {
  long steps = 0;
  if (memory_ == nullptr) return 0;
  if (uses_erkstep()) {
    ERKStepGetNumSteps(memory_, &steps);
  } else {
    ARKStepGetNumSteps(memory_, &steps);
  }
  return steps;
}

}  // namespace caper
