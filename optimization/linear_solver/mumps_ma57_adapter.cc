#include "optimization/linear_solver/mumps_ma57_adapter.h"

#include <dmumps_c.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <memory>
#include <vector>

namespace caper::opt {
namespace {

constexpr int kUseCommWorld = -987654;  // MUMPS's sequential "communicator"
constexpr int kMaxWorkspaceRetries = 10;
constexpr int kMaxWorkspacePercent = 100000;

// One MA57 "factor": a MUMPS instance with its own copy of the pattern (MUMPS reads irn/jcn at
// every factorization).
struct Instance {
  DMUMPS_STRUC_C mumps{};
  std::vector<int> irn, jcn;
  bool initialized = false, analysed = false;

  Instance() = default;
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;
  ~Instance() {
    if (!initialized) return;
    mumps.job = -2;  // free MUMPS's memory
    dmumps_c(&mumps);
  }
};

std::atomic<long> next_session_serial{1};

}  // namespace

struct MumpsMa57Session::State {
  MumpsMa57Settings settings;
  long serial = 0;
  std::vector<std::unique_ptr<Instance>> instances;
  long factorizations = 0, solve_calls = 0, solved_columns = 0;
  std::string first_error;

  void Fail(const std::string& what) {
    if (first_error.empty()) first_error = what;
  }

  // Handle = (serial, index + 1) in two ints of KEEP or IFACT.
  void Store(int* where, int index) const {
    where[0] = static_cast<int>(serial);
    where[1] = index + 1;
  }
  Instance* Find(const int* where, const char* caller) {
    const int index = where[1] - 1;
    if (where[0] != static_cast<int>(serial) || index < 0 ||
        index >= static_cast<int>(instances.size())) {
      Fail(std::string(caller) + ": a factor handle from another session");
      return nullptr;
    }
    return instances[static_cast<size_t>(index)].get();
  }
};

namespace {
thread_local MumpsMa57Session::State* current_state = nullptr;
}  // namespace

MumpsMa57Session::MumpsMa57Session(const MumpsMa57Settings& settings)
    : state_(new State), previous_(current_state) {
  state_->settings = settings;
  state_->serial = next_session_serial.fetch_add(1, std::memory_order_relaxed);
  current_state = state_;
}

MumpsMa57Session::~MumpsMa57Session() {
  delete state_;
  current_state = previous_;
}

long MumpsMa57Session::factorizations() const { return state_->factorizations; }
long MumpsMa57Session::solve_calls() const { return state_->solve_calls; }
long MumpsMa57Session::solved_columns() const { return state_->solved_columns; }
const std::string& MumpsMa57Session::first_error() const { return state_->first_error; }

namespace {

void SetError(MumpsMa57Session::State* state, int* info, const std::string& what) {
  info[0] = -1;
  if (state != nullptr) state->Fail(what);
}

// Runs an entry point's body; an exception (std::bad_alloc) must not cross Ipopt's Fortran-style
// call, so it becomes INFO(1) = -1.
template <class Body>
void Guarded(int* info, const char* caller, Body body) {
  try {
    body();
  } catch (const std::exception& e) {
    SetError(current_state, info, std::string(caller) + ": " + e.what());
  }
}

std::string MumpsError(const char* phase, const DMUMPS_STRUC_C& m) {
  return std::string("MUMPS ") + phase + ": INFO(1) = " + std::to_string(m.info[0]) +
         ", INFO(2) = " + std::to_string(m.info[1]);
}

}  // namespace
}  // namespace caper::opt

using caper::opt::Instance;
using caper::opt::MumpsMa57Session;

// MA57's entry points, with Ipopt 3.11's prototypes (IpMa57TSolverInterface.cpp). Arguments this
// implementation does not need are unnamed.
extern "C" {

void ma57id_(double* cntl, int* icntl) {
  std::fill(cntl, cntl + 5, 0.0);
  std::fill(icntl, icntl + 20, 0);
  cntl[0] = 0.01;
}

void ma57ad_(int* n, int* ne, const int* irn, const int* jcn, int* /*lkeep*/, int* keep,
             int* /*iwork*/, int* /*icntl*/, int* info, double* /*rinfo*/) {
  std::fill(info, info + 40, 0);
  keep[0] = keep[1] = 0;
  MumpsMa57Session::State* state = caper::opt::current_state;
  if (state == nullptr) {
    info[0] = -1;  // no session to own the instance
    return;
  }
  caper::opt::Guarded(info, "ma57ad", [&] {
    auto owned = std::make_unique<Instance>();
    Instance& instance = *owned;
    instance.irn.assign(irn, irn + *ne);
    instance.jcn.assign(jcn, jcn + *ne);
    DMUMPS_STRUC_C& m = instance.mumps;
    m.comm_fortran = caper::opt::kUseCommWorld;
    m.par = 1;
    m.sym = 2;  // general symmetric: LDLᵀ with pivoting, inertia in INFOG(12)
    m.job = -1;
    dmumps_c(&m);
    if (m.info[0] < 0) {
      caper::opt::SetError(state, info, caper::opt::MumpsError("initialization", m));
      return;
    }
    instance.initialized = true;
    const caper::opt::MumpsMa57Settings& s = state->settings;
    m.icntl[0] = m.icntl[1] = m.icntl[2] = -1;  // no output
    m.icntl[3] = 0;
    m.icntl[5] = s.permuting_scaling;  // ICNTL(6)
    m.icntl[6] = s.ordering;           // ICNTL(7)
    m.icntl[7] = s.scaling;            // ICNTL(8)
    m.icntl[9] = 0;                    // ICNTL(10): no iterative refinement (Ipopt refines)
    m.icntl[12] = 1;                   // ICNTL(13): no ScaLAPACK root, so INFOG(12) is exact
    m.icntl[13] = s.memory_percent;    // ICNTL(14)
    m.n = *n;
    m.nz = *ne;
    m.irn = instance.irn.data();
    m.jcn = instance.jcn.data();
    state->instances.push_back(std::move(owned));
    state->Store(keep, static_cast<int>(state->instances.size()) - 1);
    info[8] = 1;  // INFO(9): LFACT
    info[9] = 2;  // INFO(10): LIFACT, room for the handle
  });
}

void ma57bd_(int* n, int* /*ne*/, double* a, double* /*fact*/, int* /*lfact*/, int* ifact,
             int* /*lifact*/, int* /*lkeep*/, int* keep, int* /*iwork*/, int* /*icntl*/,
             double* cntl, int* info, double* /*rinfo*/) {
  std::fill(info, info + 40, 0);
  MumpsMa57Session::State* state = caper::opt::current_state;
  Instance* instance = state == nullptr ? nullptr : state->Find(keep, "ma57bd");
  if (instance == nullptr) {
    info[0] = -1;
    return;
  }
  ifact[0] = keep[0];  // ma57cd_ sees only FACT and IFACT
  ifact[1] = keep[1];
  DMUMPS_STRUC_C& m = instance->mumps;
  m.a = a;
  m.cntl[0] = cntl[0];
  if (!instance->analysed) {  // with the values: ICNTL(6) = 7 may use them
    m.job = 1;
    dmumps_c(&m);
    if (m.info[0] < 0) {
      caper::opt::SetError(state, info, caper::opt::MumpsError("analysis", m));
      return;
    }
    instance->analysed = true;
  }
  m.job = 2;
  dmumps_c(&m);
  for (int retry = 0;
       (m.info[0] == -8 || m.info[0] == -9) && retry < caper::opt::kMaxWorkspaceRetries &&
       m.icntl[13] < caper::opt::kMaxWorkspacePercent;
       ++retry) {
    m.icntl[13] = std::min(2 * std::max(m.icntl[13], 10), caper::opt::kMaxWorkspacePercent);
    dmumps_c(&m);
  }
  if (m.info[0] == -10) {  // numerically singular: INFO(2) pivots were eliminated
    info[0] = 4;
    info[24] = std::min(m.info[1], *n - 1);  // INFO(25): the rank
    return;
  }
  if (m.info[0] < 0) {
    caper::opt::SetError(state, info, caper::opt::MumpsError("factorization", m));
    return;
  }
  ++state->factorizations;
  info[23] = m.infog[11];  // INFO(24): negative eigenvalues
  info[24] = *n;           // INFO(25): rank
}

void ma57cd_(int* /*job*/, int* n, double* /*fact*/, int* /*lfact*/, int* ifact, int* /*lifact*/,
             int* nrhs, double* rhs, int* lrhs, double* /*work*/, int* /*lwork*/, int* /*iwork*/,
             int* /*icntl*/, int* info) {
  std::fill(info, info + 40, 0);
  MumpsMa57Session::State* state = caper::opt::current_state;
  Instance* instance = state == nullptr ? nullptr : state->Find(ifact, "ma57cd");
  // Ipopt does not look at a solve's INFO: a failure returns NaN, which its step checks reject.
  const auto fail = [&](const std::string& what) {
    caper::opt::SetError(state, info, what);
    for (int c = 0; c < *nrhs; ++c) {
      std::fill(rhs + static_cast<long>(c) * *lrhs, rhs + static_cast<long>(c) * *lrhs + *n,
                std::numeric_limits<double>::quiet_NaN());
    }
  };
  if (instance == nullptr) return fail("ma57cd: no factor (no session, or another session's)");
  if (*lrhs < *n) return fail("ma57cd: LRHS below N");
  DMUMPS_STRUC_C& m = instance->mumps;
  m.rhs = rhs;
  m.nrhs = *nrhs;
  m.lrhs = *lrhs;
  m.job = 3;
  dmumps_c(&m);
  if (m.info[0] < 0) return fail(caper::opt::MumpsError("solve", m));
  ++state->solve_calls;
  state->solved_columns += *nrhs;
}

void ma57ed_(int* /*n*/, int* /*ic*/, int* /*keep*/, double* /*fact*/, int* /*lfact*/,
             double* /*newfac*/, int* /*lnew*/, int* /*ifact*/, int* /*lifact*/, int* /*newifc*/,
             int* /*linew*/, int* info) {
  info[0] = -1;  // never asked for: ma57bd_ never reports too little space
}

}  // extern "C"
