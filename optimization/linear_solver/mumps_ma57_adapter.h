#pragma once

#include <string>

namespace caper::opt {

/// MUMPS (sequential, Debian's libdmumps_seq) behind MA57's four Fortran entry points, so that
/// Ipopt 3.11 solves its KKT systems with MUMPS through its MA57 interface.
///
/// Why: Ipopt 3.11's own MUMPS interface hands MUMPS one right-hand side per call
/// (MumpsSolverInterface::Solve loops), and with the L-BFGS Hessian every factorization is
/// followed by up to 12 solves for the low-rank update's columns. On the full-body KKT systems
/// (n ≈ 15 000, ~2 700 fronts of a few pivots each) MUMPS's cost per call is mostly per front,
/// so 12 single solves took 4x as long as one 12-column solve. Ipopt's MA57 interface passes
/// every column of a multi-solve in one call. Debian's Ipopt is built with the HSL loader: on
/// `linear_solver ma57` it dlopens `libhsl.so` and looks up ma57id_/ma57ad_/ma57bd_/ma57cd_.
/// This library is built as libhsl.so (SONAME libhsl.so) and linked into every caper program,
/// so that dlopen finds it already loaded. (A real HSL library on the system is not used by
/// caper's programs.)
///
/// The entry points follow MA57's documented calling sequence as Ipopt uses it:
/// - ma57id_: default controls (CNTL(1), the pivot threshold, 0.01).
/// - ma57ad_(n, ne, irn, jcn, ...): 1-based triplets of one triangle, duplicates summed. Makes
///   a MUMPS instance (SYM = 2) in the calling thread's current session and stores its handle in
///   KEEP(1..2); asks for LFACT = 1, LIFACT = 2. The analysis waits for the first values.
/// - ma57bd_: numerical factorization with MUMPS CNTL(1) = CNTL(1). INFO(24) = negative
///   eigenvalues (MUMPS INFOG(12)); a singular matrix (MUMPS INFO(1) = -10) is MA57's warning
///   INFO(1) = 4 (rank deficient, INFO(25) the pivots MUMPS eliminated), which Ipopt treats as
///   singular. MUMPS asking for more workspace (-8, -9) is retried with ICNTL(14) doubled (at
///   most 10 times a factorization, and to at most 100 000 %).
/// - ma57cd_: solves all NRHS columns (leading dimension LRHS) in one MUMPS call.
/// - ma57ed_ is never needed (the sizes asked for always suffice) and reports an error.
/// Failures set INFO(1) = -1 and the session keeps the first one's text (first_error()): any
/// other MUMPS error, a call with no session, a handle from another session. Ipopt treats a
/// failed factorization as a bad step (it tries its restoration phase) and does not check a
/// solve's INFO, so a failed solve returns NaN columns, and IpoptSolver reports any recorded
/// error as a failed solve. No exception leaves an entry point.
///
/// Instances live until their session ends (Ipopt has no call that frees MA57's state); each
/// start of Ipopt's restoration phase makes one more.
///
/// Not done: with a real HSL libhsl.so earlier on LD_LIBRARY_PATH, the loader takes that one
/// for this, and caper's programs do not start (undefined symbol MumpsMa57Session).
///
/// Settings: by default those of Ipopt's MUMPS interface, except the workspace: its 1000 % made
/// every factorization map and fault in ten times the memory it used (0.8 s of system time in a
/// 15 s forward-jump solve); too little is retried (above).
struct MumpsMa57Settings {
  int ordering = 7;           // MUMPS ICNTL(7): 0 AMD, 2 AMF, 3 SCOTCH, 4 PORD, 5 METIS, 7 auto
  int scaling = 77;           // ICNTL(8): 77 automatic
  int permuting_scaling = 7;  // ICNTL(6): 7 automatic
  int memory_percent = 50;    // ICNTL(14): workspace beyond the analysis' estimate, in %
};

/// The calling thread's scope for MA57 calls: instances made while it is the innermost session
/// belong to it and are freed with it. A scope object: sessions nest, end in reverse order on
/// the thread that made them, and the previous one is current again after.
class MumpsMa57Session {
 public:
  explicit MumpsMa57Session(const MumpsMa57Settings& settings = {});
  ~MumpsMa57Session();
  MumpsMa57Session(const MumpsMa57Session&) = delete;
  MumpsMa57Session& operator=(const MumpsMa57Session&) = delete;

  /// Completed factorizations and solve calls (and columns solved) so far, over all instances.
  long factorizations() const;
  long solve_calls() const;
  long solved_columns() const;
  /// Empty, or the first error, e.g. "MUMPS factorization: INFO(1) = -13, INFO(2) = 120".
  const std::string& first_error() const;

  struct State;  // the instances and counters (mumps_ma57_adapter.cc)

 private:
  State* state_;
  State* previous_;
};

}  // namespace caper::opt
