#include "framework/simulator/simulator.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "framework/simulator/arkode_integrator.h"

namespace caper {

Simulator::Simulator(const System& system, std::unique_ptr<Context> context)
    : system_(system),
      context_(context ? std::move(context) : system.CreateDefaultContext()),
      integrator_(std::make_unique<ArkodeIntegrator>()) {
  system_.ValidateContext(*context_);
}

Simulator::~Simulator() = default;

void Simulator::set_integrator(std::unique_ptr<Integrator> integrator) {
  if (integrator == nullptr) throw std::invalid_argument("Simulator: the integrator is null");
  integrator_ = std::move(integrator);
  if (initialized_ && !continuous_leaves_.empty()) {
    GatherState(&x_);
    integrator_->Initialize(
        [this](double t, const Eigen::Ref<const Eigen::VectorXd>& x,
               Eigen::Ref<Eigen::VectorXd> xdot) { EvalDerivatives(t, x, xdot); },
        NanosecondsToSeconds(now_ns_), x_);
  }
}

void Simulator::Initialize() {
  now_ns_ = SecondsToNanoseconds(context_->get_time(), "Simulator: the context's start time");
  context_->SetTime(NanosecondsToSeconds(now_ns_));
  std::vector<System::LeafInstance> instances;
  system_.CollectLeaves(context_.get(), &instances);
  leaves_.clear();
  continuous_leaves_.clear();
  scheduled_.clear();
  int offset = 0;
  for (const auto& instance : instances) {
    Leaf leaf{instance.system,
              instance.context,
              offset,
              instance.context->num_continuous_states(),
              instance.context->get_discrete_values(),
              LeafState{}};
    for (int i = 0; i < instance.context->num_abstract_states(); ++i) {
      leaf.state_scratch.abstract.push_back(instance.context->get_abstract_state(i).Clone());
    }
    if (leaf.xc_size > 0) continuous_leaves_.push_back(static_cast<int>(leaves_.size()));
    offset += leaf.xc_size;
    for (const PeriodicEvent& e : instance.system->periodic_events()) {
      // The first tick at or after now.
      TimeNs next = e.offset_ns;
      if (next < now_ns_) next += ((now_ns_ - next + e.period_ns - 1) / e.period_ns) * e.period_ns;
      scheduled_.push_back(
          Scheduled{static_cast<int>(leaves_.size()), &e.event, e.period_ns, next});
    }
    leaves_.push_back(std::move(leaf));
  }
  due_updates_.reserve(scheduled_.size());
  due_publishes_.reserve(scheduled_.size());
  x_.resize(offset);
  statistics_ = SimulatorStatistics{};

  // Initialization events: updates from the initial state, applied together, then publishes.
  std::vector<std::pair<int, const LeafEvent*>> updates, publishes;
  for (int i = 0; i < static_cast<int>(leaves_.size()); ++i) {
    for (const LeafEvent& e : leaves_[i].system->initialization_events()) {
      (e.kind == LeafEvent::Kind::kPublish ? publishes : updates).emplace_back(i, &e);
    }
  }
  RunUpdates(updates);
  for (const auto& [leaf, event] : publishes) {
    event->publish(*leaves_[leaf].context);
    ++statistics_.publishes;
  }

  if (!continuous_leaves_.empty()) {
    GatherState(&x_);
    integrator_->Initialize(
        [this](double t, const Eigen::Ref<const Eigen::VectorXd>& x,
               Eigen::Ref<Eigen::VectorXd> xdot) { EvalDerivatives(t, x, xdot); },
        NanosecondsToSeconds(now_ns_), x_);
  }
  initialized_ = true;
  RunPerStepPublishes();
}

void Simulator::GatherState(Eigen::VectorXd* x) const {
  for (int i : continuous_leaves_) {
    const Leaf& leaf = leaves_[i];
    x->segment(leaf.xc_offset, leaf.xc_size) = leaf.context->get_continuous_state();
  }
}

void Simulator::ScatterState(const Eigen::Ref<const Eigen::VectorXd>& x) {
  for (int i : continuous_leaves_) {
    const Leaf& leaf = leaves_[i];
    leaf.context->SetContinuousState(x.segment(leaf.xc_offset, leaf.xc_size));
  }
}

void Simulator::EvalDerivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                                Eigen::Ref<Eigen::VectorXd> xdot) {
  context_->SetTime(t);
  ScatterState(x);
  for (int i : continuous_leaves_) {
    const Leaf& leaf = leaves_[i];
    leaf.system->CalcTimeDerivatives(*leaf.context, xdot.segment(leaf.xc_offset, leaf.xc_size));
  }
}

// Makes every continuous leaf's derivatives entry valid, after making its inputs valid (the cache
// invariant: a valid entry has valid prerequisites, so that later changes propagate to it).
void Simulator::MarkDerivativesFresh() {
  for (int i : continuous_leaves_) {
    const Leaf& leaf = leaves_[i];
    for (int p = 0; p < leaf.system->num_input_ports(); ++p) {
      if (leaf.system->HasInputValue(*leaf.context, p)) {
        leaf.system->EvalAbstractInput(*leaf.context, p);
      }
    }
    leaf.context->cache_entry(leaf.context->derivatives_entry()).valid = true;
  }
}

bool Simulator::DerivativesInvalidated() const {
  for (int i : continuous_leaves_) {
    const Leaf& leaf = leaves_[i];
    if (!leaf.context->cache_entry(leaf.context->derivatives_entry()).valid) return true;
  }
  return false;
}

void Simulator::LoadScratch(Leaf* leaf, bool unrestricted) {
  if (leaf->scratch_loaded) return;
  leaf->scratch_loaded = true;
  const LeafContext& c = *leaf->context;
  if (unrestricted) {
    leaf->state_scratch.continuous = c.get_continuous_state();
    leaf->state_scratch.discrete = c.get_discrete_values();
    for (int i = 0; i < c.num_abstract_states(); ++i) {
      leaf->state_scratch.abstract[i]->SetFrom(c.get_abstract_state(i));
    }
  } else {
    for (int g = 0; g < c.num_discrete_state_groups(); ++g) {
      leaf->discrete_scratch[g] = c.get_discrete_state(g);
    }
  }
}

void Simulator::RunUpdates(const std::vector<std::pair<int, const LeafEvent*>>& updates) {
  if (updates.empty()) return;
  if (initialized_) MarkDerivativesFresh();
  // Compute every next state from the state before this instant...
  for (const auto& [index, event] : updates) {
    Leaf& leaf = leaves_[index];
    if (event->kind == LeafEvent::Kind::kDiscreteUpdate) {
      if (leaf.unrestricted_pending) {
        event->discrete_update(*leaf.context, &leaf.state_scratch.discrete);
      } else {
        LoadScratch(&leaf, false);
        event->discrete_update(*leaf.context, &leaf.discrete_scratch);
        leaf.discrete_pending = true;
      }
      ++statistics_.discrete_updates;
    } else {
      if (leaf.discrete_pending) {
        throw std::logic_error("Simulator: system '" + leaf.system->get_name() +
                               "' has a discrete and an unrestricted update at t = " +
                               std::to_string(NanosecondsToSeconds(now_ns_)) +
                               " s; declare the unrestricted update first or merge them");
      }
      LoadScratch(&leaf, true);
      event->unrestricted_update(*leaf.context, &leaf.state_scratch);
      leaf.unrestricted_pending = true;
      ++statistics_.unrestricted_updates;
    }
  }
  // ...then apply them all together.
  for (const auto& [index, event] : updates) {
    Leaf& leaf = leaves_[index];
    if (leaf.discrete_pending) {
      leaf.context->SwapDiscreteValues(&leaf.discrete_scratch);
      leaf.discrete_pending = false;
    } else if (leaf.unrestricted_pending) {
      LeafContext& c = *leaf.context;
      if (c.num_continuous_states() > 0) c.SetContinuousState(leaf.state_scratch.continuous);
      c.SwapDiscreteValues(&leaf.state_scratch.discrete);
      for (int i = 0; i < c.num_abstract_states(); ++i) {
        c.get_mutable_abstract_state(i).SetFrom(*leaf.state_scratch.abstract[i]);
      }
      leaf.unrestricted_pending = false;
    }
    leaf.scratch_loaded = false;
  }
  if (initialized_ && DerivativesInvalidated()) {
    GatherState(&x_);
    integrator_->Reinitialize(NanosecondsToSeconds(now_ns_), x_);
    ++statistics_.reinitializations;
  }
}

void Simulator::HandleEventsDueNow() {
  due_updates_.clear();
  due_publishes_.clear();
  for (Scheduled& s : scheduled_) {
    if (s.next_ns != now_ns_) continue;
    (s.event->kind == LeafEvent::Kind::kPublish ? due_publishes_ : due_updates_)
        .emplace_back(s.leaf, s.event);
    s.next_ns += s.period_ns;
  }
  RunUpdates(due_updates_);
  for (const auto& [leaf, event] : due_publishes_) {
    event->publish(*leaves_[leaf].context);
    ++statistics_.publishes;
  }
}

void Simulator::RunPerStepPublishes() {
  for (const Leaf& leaf : leaves_) {
    for (const LeafEvent& e : leaf.system->per_step_events()) {
      e.publish(*leaf.context);
      ++statistics_.publishes;
    }
  }
}

SimulatorStatus Simulator::AdvanceTo(double final_time) {
  if (!initialized_) Initialize();
  const TimeNs final_ns = SecondsToNanoseconds(final_time, "Simulator::AdvanceTo: the final time");
  if (final_ns < now_ns_) {
    throw std::invalid_argument("Simulator::AdvanceTo: the final time " +
                                std::to_string(final_time) + " s is before the current time " +
                                std::to_string(NanosecondsToSeconds(now_ns_)) + " s");
  }
  while (now_ns_ < final_ns) {
    HandleEventsDueNow();
    TimeNs next_ns = final_ns;
    for (const Scheduled& s : scheduled_) next_ns = std::min(next_ns, s.next_ns);
    const double t_next = NanosecondsToSeconds(next_ns);
    if (!continuous_leaves_.empty()) {
      integrator_->IntegrateTo(t_next, &x_);
      context_->SetTime(t_next);
      ScatterState(x_);
    } else {
      context_->SetTime(t_next);
    }
    now_ns_ = next_ns;
    ++statistics_.steps;
    RunPerStepPublishes();
    if (monitor_) {
      MonitorResult result = monitor_(*context_);
      if (result.stop) return SimulatorStatus{t_next, now_ns_ >= final_ns, result.reason};
    }
  }
  return SimulatorStatus{NanosecondsToSeconds(now_ns_), true, ""};
}

}  // namespace caper
