#include "optimization/nlp/program.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include <sched.h>

namespace caper::opt {
namespace {

// The cores this process may run on: its affinity mask (a cpuset container's cores, not the
// host's).
int UsableCores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace

VariableSet& Program::AddVariableSet(VariableSet set) {
  for (const auto& v : variables_) {
    if (v->name() == set.name()) {
      throw std::invalid_argument("program: variable set '" + set.name() + "' already exists");
    }
  }
  variables_.push_back(std::make_unique<VariableSet>(std::move(set)));
  built_ = false;
  return *variables_.back();
}

void Program::AddConstraintSetImpl(std::unique_ptr<ConstraintSet> set) {
  if (!set) throw std::invalid_argument("program: null constraint set");
  for (const auto& c : constraints_) {
    if (c->name() == set->name()) {
      throw std::invalid_argument("program: constraint set '" + set->name() + "' already exists");
    }
  }
  constraints_.push_back(std::move(set));
  built_ = false;
}

void Program::AddCostTermImpl(std::unique_ptr<CostTerm> term) {
  if (!term) throw std::invalid_argument("program: null cost term");
  for (const auto& c : costs_) {
    if (c->name() == term->name()) {
      throw std::invalid_argument("program: cost term '" + term->name() + "' already exists");
    }
  }
  costs_.push_back(std::move(term));
  built_ = false;
}

void Program::SetEvaluationThreads(int n) {
  if (n < 0) {
    throw std::invalid_argument("program: evaluation threads must be >= 0 (0: one per core), got " +
                                std::to_string(n));
  }
  requested_threads_ = n;
  built_ = false;
}

VariableSet& Program::variable_set(const std::string& name) {
  for (auto& v : variables_) {
    if (v->name() == name) return *v;
  }
  throw std::invalid_argument("program: no variable set named '" + name + "'");
}

const VariableSet& Program::variable_set(const std::string& name) const {
  return const_cast<Program*>(this)->variable_set(name);
}

Program::Layout Program::MakeLayout(const std::string& block,
                                    const std::vector<std::string>& sets) const {
  Layout layout;
  bool contiguous = true;
  int expected_next = -1;
  for (const std::string& name : sets) {
    int index = -1;
    for (size_t i = 0; i < variables_.size(); ++i) {
      if (variables_[i]->name() == name) index = static_cast<int>(i);
    }
    if (index < 0) {
      throw std::invalid_argument("program: " + block + " reads unknown variable set '" + name +
                                  "'");
    }
    const int offset = variable_offsets_[index];
    const int size = variables_[index]->size();
    if (expected_next >= 0 && offset != expected_next) contiguous = false;
    expected_next = offset + size;
    for (int i = 0; i < size; ++i) layout.to_global.push_back(offset + i);
  }
  if (contiguous) {
    layout.contiguous_offset = layout.to_global.empty() ? 0 : layout.to_global.front();
  }
  return layout;
}

namespace {

// Appends a block's local Hessian pattern to the program's, as global lower-triangle entries.
void AppendHessianPattern(const std::string& what, const SparsityPattern& local,
                          const std::vector<int>& to_global, SparsityPattern* hessian) {
  const int local_size = static_cast<int>(to_global.size());
  for (const Nonzero& nz : local) {
    if (nz.row < 0 || nz.row >= local_size || nz.col < 0 || nz.col >= local_size) {
      throw std::invalid_argument("program: " + what + " declares Hessian entry (" +
                                  std::to_string(nz.row) + ", " + std::to_string(nz.col) +
                                  ") outside its " + std::to_string(local_size) + " variables");
    }
    const int r = to_global[nz.row];
    const int c = to_global[nz.col];
    hessian->push_back({std::max(r, c), std::min(r, c)});
  }
}

}  // namespace

void Program::Build() {
  built_ = false;
  variable_offsets_.clear();
  num_variables_ = 0;
  for (const auto& v : variables_) {
    variable_offsets_.push_back(num_variables_);
    num_variables_ += v->size();
  }
  x_lower_.resize(num_variables_);
  x_upper_.resize(num_variables_);
  for (size_t i = 0; i < variables_.size(); ++i) {
    x_lower_.segment(variable_offsets_[i], variables_[i]->size()) = variables_[i]->lower();
    x_upper_.segment(variable_offsets_[i], variables_[i]->size()) = variables_[i]->upper();
  }

  size_t max_local = 0;
  has_exact_hessian_ = true;
  constraint_blocks_.clear();
  jacobian_pattern_.clear();
  SparsityPattern hessian;
  num_constraints_ = 0;
  for (const auto& set : constraints_) {
    const std::string what = "constraint set '" + set->name() + "'";
    ConstraintBlock block;
    block.layout = MakeLayout(what, set->variable_sets());
    const int local_size = static_cast<int>(block.layout.to_global.size());
    max_local = std::max(max_local, block.layout.to_global.size());
    block.row_offset = num_constraints_;
    const SparsityPattern pattern = set->JacobianPattern();
    block.jacobian_offset = static_cast<int>(jacobian_pattern_.size());
    block.jacobian_count = static_cast<int>(pattern.size());
    for (const Nonzero& nz : pattern) {
      if (nz.row < 0 || nz.row >= set->size() || nz.col < 0 || nz.col >= local_size) {
        throw std::invalid_argument("program: " + what + " declares Jacobian entry (" +
                                    std::to_string(nz.row) + ", " + std::to_string(nz.col) +
                                    ") outside its " + std::to_string(set->size()) + " x " +
                                    std::to_string(local_size) + " block");
      }
      jacobian_pattern_.push_back({block.row_offset + nz.row, block.layout.to_global[nz.col]});
    }
    if (set->size() > 0 && !set->HasHessian()) has_exact_hessian_ = false;
    if (has_exact_hessian_ && set->HasHessian()) {
      const SparsityPattern h = set->HessianPattern();
      block.hessian_offset = static_cast<int>(hessian.size());
      block.hessian_count = static_cast<int>(h.size());
      AppendHessianPattern(what, h, block.layout.to_global, &hessian);
    }
    num_constraints_ += set->size();
    constraint_blocks_.push_back(std::move(block));
  }
  g_lower_.resize(num_constraints_);
  g_upper_.resize(num_constraints_);
  for (size_t i = 0; i < constraints_.size(); ++i) {
    g_lower_.segment(constraint_blocks_[i].row_offset, constraints_[i]->size()) =
        constraints_[i]->lower();
    g_upper_.segment(constraint_blocks_[i].row_offset, constraints_[i]->size()) =
        constraints_[i]->upper();
  }

  cost_blocks_.clear();
  for (const auto& term : costs_) {
    const std::string what = "cost term '" + term->name() + "'";
    CostBlock block;
    block.layout = MakeLayout(what, term->variable_sets());
    max_local = std::max(max_local, block.layout.to_global.size());
    if (!term->HasHessian()) has_exact_hessian_ = false;
    if (has_exact_hessian_) {
      const SparsityPattern h = term->HessianPattern();
      block.hessian_offset = static_cast<int>(hessian.size());
      block.hessian_count = static_cast<int>(h.size());
      AppendHessianPattern(what, h, block.layout.to_global, &hessian);
    }
    cost_blocks_.push_back(std::move(block));
  }
  hessian_pattern_ = has_exact_hessian_ ? std::move(hessian) : SparsityPattern{};
  for (size_t i = 0; i < costs_.size(); ++i) {
    cost_blocks_[i].local_gradient.resize(
        static_cast<Eigen::Index>(cost_blocks_[i].layout.to_global.size()));
  }
  const int max_blocks = std::max(1, static_cast<int>(constraints_.size() + costs_.size()));
  threads_ = std::min(requested_threads_ > 0 ? requested_threads_ : UsableCores(), max_blocks);
  if (threads_ > 1 && (!team_ || team_->size() != threads_)) {
    team_ = std::make_unique<ThreadTeam>(threads_);
  }
  local_x_.assign(static_cast<size_t>(threads_),
                  Eigen::VectorXd(static_cast<Eigen::Index>(max_local)));
  const int num_sets = static_cast<int>(constraints_.size());
  const int num_terms = static_cast<int>(costs_.size());
  value_schedule_.Reset(num_sets);
  cost_schedule_.Reset(num_terms);
  jacobian_schedule_.Reset(num_sets);
  gradient_schedule_.Reset(num_terms);
  hessian_schedule_.Reset(num_sets + num_terms);
  stats_ = EvaluationStats{};
  built_ = true;
}

void Program::RequireBuilt(const char* what) const {
  if (!built_) throw std::logic_error(std::string("program: ") + what + " before Build()");
}

void Program::RequireSize(const char* what, Eigen::Index size, Eigen::Index expected) const {
  if (size != expected) {
    throw std::invalid_argument(std::string("program: ") + what + " has size " +
                                std::to_string(size) + ", expected " + std::to_string(expected));
  }
}

int Program::VariableOffset(const std::string& name) const {
  RequireBuilt("VariableOffset");
  for (size_t i = 0; i < variables_.size(); ++i) {
    if (variables_[i]->name() == name) return variable_offsets_[i];
  }
  throw std::invalid_argument("program: no variable set named '" + name + "'");
}

int Program::ConstraintOffset(const std::string& name) const {
  RequireBuilt("ConstraintOffset");
  for (size_t i = 0; i < constraints_.size(); ++i) {
    if (constraints_[i]->name() == name) return constraint_blocks_[i].row_offset;
  }
  throw std::invalid_argument("program: no constraint set named '" + name + "'");
}

Eigen::VectorXd Program::Stacked(const Eigen::VectorXd& (VariableSet::*field)() const) const {
  Eigen::Index n = 0;
  for (const auto& v : variables_) n += v->size();
  Eigen::VectorXd x(n);
  n = 0;
  for (const auto& v : variables_) {
    x.segment(n, v->size()) = ((*v).*field)();
    n += v->size();
  }
  return x;
}

Eigen::VectorXd Program::InitialValues() const { return Stacked(&VariableSet::initial); }

Eigen::VectorXd Program::VariableScales() const { return Stacked(&VariableSet::scale); }

void Program::SetInitialValues(const Eigen::VectorXd& x) {
  Eigen::Index n = 0;
  for (const auto& v : variables_) n += v->size();
  RequireSize("initial values", x.size(), n);
  n = 0;
  for (auto& v : variables_) {
    v->SetInitial(x.segment(n, v->size()));
    n += v->size();
  }
}

Eigen::VectorXd Program::Values(const Eigen::VectorXd& x, const std::string& name) const {
  RequireSize("x", x.size(), num_variables_);
  return x.segment(VariableOffset(name), variable_set(name).size());
}

Eigen::Ref<const Eigen::VectorXd> Program::Local(const Layout& layout,
                                                 const Eigen::Ref<const Eigen::VectorXd>& x,
                                                 int thread) {
  const Eigen::Index size = static_cast<Eigen::Index>(layout.to_global.size());
  if (layout.contiguous_offset >= 0) return x.segment(layout.contiguous_offset, size);
  Eigen::VectorXd& buffer = local_x_[static_cast<size_t>(thread)];
  for (Eigen::Index i = 0; i < size; ++i) buffer[i] = x[layout.to_global[i]];
  return buffer.head(size);
}

void Program::Schedule::Reset(int blocks) {
  order.resize(static_cast<size_t>(blocks));
  for (int i = 0; i < blocks; ++i) order[static_cast<size_t>(i)] = i;
  seconds.assign(static_cast<size_t>(blocks), 0.0);
}

namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Adds the wall time of a scope to a figure of EvaluationStats, and counts the call.
class ScopedTime {
 public:
  ScopedTime(double& seconds, int& calls)
      : seconds_(seconds), start_(std::chrono::steady_clock::now()) {
    ++calls;
  }
  ~ScopedTime() { seconds_ += SecondsSince(start_); }
  ScopedTime(const ScopedTime&) = delete;
  ScopedTime& operator=(const ScopedTime&) = delete;

 private:
  double& seconds_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

template <class Task>
void Program::RunBlocks(Schedule& schedule, const Task& task) {
  const int n = static_cast<int>(schedule.order.size());
  if (threads_ <= 1 || n <= 1) {
    for (int i = 0; i < n; ++i) task(i, 0);
    return;
  }
  // The slowest blocks first (a handful of blocks: insertion sort, no allocation), so that
  // dynamic scheduling fills the threads evenly.
  std::vector<int>& order = schedule.order;
  for (int a = 1; a < n; ++a) {
    for (int b = a; b > 0 && schedule.seconds[order[b]] > schedule.seconds[order[b - 1]]; --b) {
      std::swap(order[b], order[b - 1]);
    }
  }
  team_->ForEach(n, [&](int j, int thread) {
    const int block = order[j];
    const auto start = std::chrono::steady_clock::now();
    task(block, thread);
    schedule.seconds[block] = SecondsSince(start);
  });
}

double Program::EvaluateCost(const Eigen::Ref<const Eigen::VectorXd>& x) {
  RequireBuilt("EvaluateCost");
  RequireSize("x", x.size(), num_variables_);
  ScopedTime time(stats_.value_s, stats_.value_calls);
  RunBlocks(cost_schedule_, [&](int i, int thread) {
    cost_blocks_[i].value = costs_[i]->Evaluate(Local(cost_blocks_[i].layout, x, thread));
  });
  double f = 0.0;
  for (const CostBlock& block : cost_blocks_) f += block.value;
  return f;
}

void Program::EvaluateCostGradient(const Eigen::Ref<const Eigen::VectorXd>& x,
                                   Eigen::Ref<Eigen::VectorXd> gradient) {
  RequireBuilt("EvaluateCostGradient");
  RequireSize("x", x.size(), num_variables_);
  RequireSize("gradient", gradient.size(), num_variables_);
  ScopedTime time(stats_.derivative_s, stats_.derivative_calls);
  RunBlocks(gradient_schedule_, [&](int i, int thread) {
    CostBlock& block = cost_blocks_[i];
    costs_[i]->EvaluateGradient(Local(block.layout, x, thread), block.local_gradient);
  });
  gradient.setZero();
  for (const CostBlock& block : cost_blocks_) {
    const std::vector<int>& to_global = block.layout.to_global;
    for (size_t j = 0; j < to_global.size(); ++j) {
      gradient[to_global[j]] += block.local_gradient[static_cast<Eigen::Index>(j)];
    }
  }
}

void Program::EvaluateConstraints(const Eigen::Ref<const Eigen::VectorXd>& x,
                                  Eigen::Ref<Eigen::VectorXd> g) {
  RequireBuilt("EvaluateConstraints");
  RequireSize("x", x.size(), num_variables_);
  RequireSize("g", g.size(), num_constraints_);
  ScopedTime time(stats_.value_s, stats_.value_calls);
  RunBlocks(value_schedule_, [&](int i, int thread) {
    const ConstraintBlock& block = constraint_blocks_[i];
    constraints_[i]->Evaluate(Local(block.layout, x, thread),
                              g.segment(block.row_offset, constraints_[i]->size()));
  });
}

void Program::EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x,
                               Eigen::Ref<Eigen::VectorXd> values) {
  RequireBuilt("EvaluateJacobian");
  RequireSize("x", x.size(), num_variables_);
  RequireSize("Jacobian values", values.size(),
              static_cast<Eigen::Index>(jacobian_pattern_.size()));
  ScopedTime time(stats_.derivative_s, stats_.derivative_calls);
  RunBlocks(jacobian_schedule_, [&](int i, int thread) {
    const ConstraintBlock& block = constraint_blocks_[i];
    constraints_[i]->EvaluateJacobian(Local(block.layout, x, thread),
                                      values.segment(block.jacobian_offset, block.jacobian_count));
  });
}

void Program::EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x, double obj_factor,
                              const Eigen::Ref<const Eigen::VectorXd>& lambda,
                              Eigen::Ref<Eigen::VectorXd> values) {
  RequireBuilt("EvaluateHessian");
  if (!has_exact_hessian_) {
    throw std::logic_error("program: EvaluateHessian called but not every block has a Hessian");
  }
  RequireSize("x", x.size(), num_variables_);
  RequireSize("lambda", lambda.size(), num_constraints_);
  RequireSize("Hessian values", values.size(), static_cast<Eigen::Index>(hessian_pattern_.size()));
  ScopedTime time(stats_.hessian_s, stats_.hessian_calls);
  const int num_sets = static_cast<int>(constraints_.size());
  RunBlocks(hessian_schedule_, [&](int i, int thread) {
    if (i < num_sets) {
      const ConstraintBlock& block = constraint_blocks_[i];
      if (block.hessian_count == 0 && !constraints_[i]->HasHessian()) return;
      constraints_[i]->EvaluateHessian(Local(block.layout, x, thread),
                                       lambda.segment(block.row_offset, constraints_[i]->size()),
                                       values.segment(block.hessian_offset, block.hessian_count));
    } else {
      const CostBlock& block = cost_blocks_[i - num_sets];
      costs_[i - num_sets]->EvaluateHessian(
          Local(block.layout, x, thread), obj_factor,
          values.segment(block.hessian_offset, block.hessian_count));
    }
  });
}

double Program::MaxConstraintViolation(const Eigen::Ref<const Eigen::VectorXd>& x,
                                       const Eigen::Ref<const Eigen::VectorXd>& g) const {
  RequireBuilt("MaxConstraintViolation");
  RequireSize("x", x.size(), num_variables_);
  RequireSize("g", g.size(), num_constraints_);
  double worst = 0.0;
  for (int i = 0; i < num_variables_; ++i) {
    worst = std::max({worst, x_lower_[i] - x[i], x[i] - x_upper_[i]});
  }
  for (int i = 0; i < num_constraints_; ++i) {
    worst = std::max({worst, g_lower_[i] - g[i], g[i] - g_upper_[i]});
    if (std::isnan(g[i])) return std::numeric_limits<double>::infinity();
  }
  return worst;
}

double Program::MaxConstraintViolation(const Eigen::Ref<const Eigen::VectorXd>& x) {
  Eigen::VectorXd g(num_constraints_);
  EvaluateConstraints(x, g);
  return MaxConstraintViolation(x, g);
}

Eigen::VectorXd Program::LocalValues(const ConstraintSet& set, const Eigen::VectorXd& x) const {
  RequireBuilt("LocalValues");
  RequireSize("x", x.size(), num_variables_);
  for (size_t i = 0; i < constraints_.size(); ++i) {
    if (constraints_[i].get() == &set) {
      const auto& map = constraint_blocks_[i].layout.to_global;
      Eigen::VectorXd local(static_cast<Eigen::Index>(map.size()));
      for (size_t j = 0; j < map.size(); ++j) local[j] = x[map[j]];
      return local;
    }
  }
  throw std::invalid_argument("program: constraint set '" + set.name() + "' is not in the program");
}

Eigen::VectorXd Program::LocalValues(const CostTerm& term, const Eigen::VectorXd& x) const {
  RequireBuilt("LocalValues");
  RequireSize("x", x.size(), num_variables_);
  for (size_t i = 0; i < costs_.size(); ++i) {
    if (costs_[i].get() == &term) {
      const auto& map = cost_blocks_[i].layout.to_global;
      Eigen::VectorXd local(static_cast<Eigen::Index>(map.size()));
      for (size_t j = 0; j < map.size(); ++j) local[j] = x[map[j]];
      return local;
    }
  }
  throw std::invalid_argument("program: cost term '" + term.name() + "' is not in the program");
}

}  // namespace caper::opt
