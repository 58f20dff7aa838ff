#pragma once

// Internal: what ArkodeIntegrator and CvodeIntegrator share. Not part of the public API.

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Core>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>

namespace caper::internal {

/// Owns a SUNContext, an N_Vector of the state and, when a method needs one, a dense matrix and
/// linear solver. Holds the derivative callback and the exception it may have thrown (SUNDIALS is
/// C: an exception must not unwind through it, so the trampoline catches it and returns -1, and
/// the integrator rethrows once the solver has returned).
class SundialsWorkspace {
 public:
  SundialsWorkspace() {
    if (SUNContext_Create(nullptr, &context) != 0) {
      throw std::runtime_error("SUNDIALS: SUNContext_Create failed");
    }
  }
  ~SundialsWorkspace() {
    if (solver != nullptr) SUNLinSolFree(solver);
    if (matrix != nullptr) SUNMatDestroy(matrix);
    if (y != nullptr) N_VDestroy(y);
    SUNContext_Free(&context);
  }
  SundialsWorkspace(const SundialsWorkspace&) = delete;
  SundialsWorkspace& operator=(const SundialsWorkspace&) = delete;

  void SetState(const Eigen::VectorXd& x) {
    if (y == nullptr || N_VGetLength_Serial(y) != x.size()) {
      if (y != nullptr) N_VDestroy(y);
      y = N_VNew_Serial(x.size(), context);
    }
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y), x.size()) = x;
  }
  /// Whether the solver's state vector holds exactly x.
  bool HoldsState(const Eigen::VectorXd& x) const {
    return y != nullptr && N_VGetLength_Serial(y) == x.size() &&
           Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), x.size()) == x;
  }
  void GetState(Eigen::VectorXd* x) const {
    *x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), N_VGetLength_Serial(y));
  }
  void CreateDenseSolver() {
    const auto n = N_VGetLength_Serial(y);
    matrix = SUNDenseMatrix(n, n, context);
    solver = SUNLinSol_Dense(y, matrix, context);
  }

  /// The C callback: f(t, y) -> ydot, through `rhs`.
  static int Trampoline(double t, N_Vector y, N_Vector ydot, void* user_data) {
    auto* self = static_cast<SundialsWorkspace*>(user_data);
    try {
      const auto n = N_VGetLength_Serial(y);
      Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(y), n);
      Eigen::Map<Eigen::VectorXd> xdot(N_VGetArrayPointer(ydot), n);
      self->rhs(t, x, xdot);
      return 0;
    } catch (...) {
      self->error = std::current_exception();
      return -1;
    }
  }

  /// Rethrows a stored callback exception, else throws on a negative flag.
  void Check(int flag, const std::string& integrator, const char* call, double t) {
    if (error) {
      std::exception_ptr e = error;
      error = nullptr;
      std::rethrow_exception(e);
    }
    if (flag < 0) {
      throw std::runtime_error(integrator + ": " + call + " failed at t = " + std::to_string(t) +
                               " s with flag " + std::to_string(flag));
    }
  }

  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  std::function<void(double, const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd>)>
      rhs;
  std::exception_ptr error;
};

}  // namespace caper::internal
