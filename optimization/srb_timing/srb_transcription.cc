#include "optimization/srb_timing/srb_transcription.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "framework/math/so3.h"
#include "optimization/jump_task/jump_task_validator.h"
#include "optimization/nlp/infinity.h"
#include "optimization/nlp/knot_constraint_set.h"
#include "optimization/nlp/knot_cost_term.h"
#include "optimization/nlp/partial_hessian_knot_set.h"
#include "optimization/srb_timing/srb_contact_functions.h"
#include "optimization/srb_timing/srb_cost_functions.h"
#include "optimization/srb_timing/srb_dynamics_functions.h"
#include "optimization/srb_timing/wrench_sum_constraint.h"

namespace caper::opt {

namespace {

// Σ T_i (one knot, any number of phases).
struct DurationSum {
  template <class T>
  void operator()(const Eigen::Matrix<T, Eigen::Dynamic, 1>& x,
                  Eigen::Matrix<T, Eigen::Dynamic, 1>& y) const {
    T sum(0.0);
    for (Eigen::Index i = 0; i < x.size(); ++i) sum += x[i];
    y[0] = sum;
  }
};

void Fail(const JumpTask& task, const std::string& what) {
  throw std::invalid_argument("SRB timing, task '" + task.name + "': " + what);
}

Eigen::MatrixXi Columns(const std::vector<std::vector<int>>& columns, int rows) {
  Eigen::MatrixXi m(rows, static_cast<Eigen::Index>(columns.size()));
  for (size_t k = 0; k < columns.size(); ++k) {
    for (int r = 0; r < rows; ++r) m(r, static_cast<Eigen::Index>(k)) = columns[k][r];
  }
  return m;
}

void Append(std::vector<int>& column, int first, int count) {
  for (int i = 0; i < count; ++i) column.push_back(first + i);
}

}  // namespace

SrbTranscription::SrbTranscription(const JumpTask& task, const SrbTimingOptions& options)
    : options_(options),
      taylor_(options.taylor_exponential.value_or(task.taylor_exponential)),
      feet_(task.feet) {
  if (task.phases.empty()) Fail(task, "no contact phases");
  if (!(options.knot_scale > 0.0)) Fail(task, "knot_scale must be positive");
  if (!(options.foot_radius >= 0.0)) Fail(task, "foot_radius must be non-negative");
  if (task.max_total_time > 0.0 && task.min_total_time > task.max_total_time) {
    Fail(task, "min_total_time > max_total_time");
  }
  // Workspaces: options, else task, else the A1's.
  std::vector<FootWorkspace> given = options.foot_workspaces;
  if (given.empty()) given = task.foot_workspaces;
  if (given.empty()) given = DefaultA1FootWorkspaces();
  for (const std::string& foot : feet_) {
    const auto it = std::find_if(given.begin(), given.end(),
                                 [&](const FootWorkspace& w) { return w.foot == foot; });
    if (it == given.end()) Fail(task, "no foot workspace (2c) for foot '" + foot + "'");
    if (!(it->radius > 0.0)) Fail(task, "foot workspace of '" + foot + "' has no radius");
    workspaces_.push_back(*it);
  }
  const int nf = static_cast<int>(feet_.size());
  for (size_t i = 0; i < task.phases.size(); ++i) {
    const ContactPhase& phase = task.phases[i];
    const std::string label = "phase " + std::to_string(i) + " '" + phase.name + "'";
    if (phase.knots < 1) Fail(task, label + " has no knots");
    if (!(phase.min_duration > 0.0) || phase.max_duration < phase.min_duration) {
      Fail(task, label + " needs 0 < min_duration <= max_duration");
    }
    std::vector<char> mask(nf, 0);
    for (const std::string& name : phase.stance_feet) {
      const auto it = std::find(feet_.begin(), feet_.end(), name);
      if (it == feet_.end()) Fail(task, label + " names unknown stance foot '" + name + "'");
      mask[it - feet_.begin()] = 1;
    }
    stance_.push_back(mask);
    const double scaled = std::round(options.knot_scale * phase.knots);
    if (!(scaled <= kMaxPhaseKnots)) {
      Fail(task, label + ": knot_scale " + std::to_string(options.knot_scale) + " makes " +
                     std::to_string(scaled) + " knots, over the limit of " +
                     std::to_string(kMaxPhaseKnots) + " a phase");
    }
    const int n = std::max(1, static_cast<int>(scaled));
    phase_knots_.push_back(n);
    for (int k = 0; k < n; ++k) interval_phase_.push_back(static_cast<int>(i));
  }
  for (const Platform& platform : task.platforms) {
    terrain_.AddBox(platform.center, 0.5 * platform.size);
  }
  const srb::SrbModel<double>& model = options_.model;
  force_scale_ = model.mass() * model.gravity().norm();
  start_rotation_ = math::Exp(task.start_rotation_vector);
  rotation_vector_ = task.target_rotation_vector;

  BuildGuess(task);
  AddVariables(task);
  AddConstraints(task);
  AddCosts(task);
  program_.Build();
  if (program_.num_variables() != num_variables_ ||
      program_.VariableOffset(set_names_.back()) != off_T_) {
    throw std::logic_error("SrbTranscription: variable layout mismatch");
  }
}

void SrbTranscription::BuildGuess(const JumpTask& task) {
  const int n = num_intervals();
  std::vector<double> durations;
  for (const ContactPhase& phase : task.phases) {
    double d = phase.initial_duration;
    if (!(d > 0.0)) d = 0.5 * (phase.min_duration + phase.max_duration);
    durations.push_back(std::clamp(d, phase.min_duration, phase.max_duration));
  }
  guess_times_.assign(n + 1, 0.0);
  for (int k = 0; k < n; ++k) {
    const int i = interval_phase_[k];
    guess_times_[k + 1] = guess_times_[k] + durations[i] / phase_knots_[i];
  }
  const double total = guess_times_.back();
  const double g = options_.model.gravity().norm();
  const Eigen::Vector3d drift = (task.target_position - task.start_position) / total;
  // Flight phases [start, end] for the ballistic arcs.
  std::vector<std::pair<double, double>> flights;
  double start = 0.0;
  for (size_t i = 0; i < task.phases.size(); ++i) {
    if (task.phases[i].stance_feet.empty()) flights.push_back({start, start + durations[i]});
    start += durations[i];
  }
  // Rotation profile s(t) in [0, 1]: still until the last stance phase before the final flight
  // (the push), then s = c (t - t_a)² over the push (spin-up) and linear in the flight, with the
  // rate continuous at lift-off. Without a flight: linear over the whole motion.
  double push_start = 0.0, lift_off = total;
  bool final_flight = false;  // the last phase is a flight after some stance
  {
    int last_flight = -1;
    for (size_t i = 0; i < task.phases.size(); ++i) {
      if (task.phases[i].stance_feet.empty()) last_flight = static_cast<int>(i);
    }
    if (last_flight > 0) {
      double t0 = 0.0;
      for (int i = 0; i < last_flight; ++i) t0 += durations[i];
      lift_off = t0;
      push_start = t0 - durations[last_flight - 1];
      final_flight = last_flight + 1 == static_cast<int>(task.phases.size());
    }
  }
  const double push = lift_off - push_start;
  const double fly = total - lift_off;
  auto RotationProfile = [&](double t) -> std::pair<double, double> {
    if (push <= 0.0 || fly <= 0.0) return {t / total, 1.0 / total};
    const double c = 1.0 / (push * push + 2.0 * push * fly);
    if (t <= push_start) return {0.0, 0.0};
    if (t <= lift_off) return {c * (t - push_start) * (t - push_start), 2.0 * c * (t - push_start)};
    return {c * push * push + 2.0 * c * push * (t - lift_off), 2.0 * c * push};
  };
  guess_p_.resize(3, n + 1);
  guess_v_.resize(3, n + 1);
  guess_w_.resize(3, n + 1);
  guess_R_.clear();
  reference_R_.clear();
  // COM with a final flight: still over the start stance (its feet are fixed there), a push from
  // rest over the last stance phase, then the ballistic arc from lift-off to the target. (A COM
  // drifting linearly from start to target moved 0.3 m during stance with the feet fixed, and off a
  // 0.9 m box it sank into the box: the terrain under the guess, which sets the clearance bounds,
  // was then the wrong one.) The push moves the COM d toward the lift-off velocity v0, at most
  // half the smallest workspace radius, so that the guess stays inside (2c).
  const Eigen::Vector3d gravity = options_.model.gravity();
  Eigen::Vector3d push_d = Eigen::Vector3d::Zero(), v0 = Eigen::Vector3d::Zero();
  const bool ballistic = final_flight && push > 0.0 && fly > 0.0;
  if (ballistic) {
    const Eigen::Vector3d delta = task.target_position - task.start_position;
    push_d = 0.5 * push * (delta / fly - 0.5 * fly * gravity) / (1.0 + 0.5 * push / fly);
    double reach = kInf;
    for (const FootWorkspace& w : workspaces_) reach = std::min(reach, 0.5 * w.radius);
    if (push_d.norm() > reach) push_d *= reach / push_d.norm();
    v0 = (delta - push_d) / fly - 0.5 * fly * gravity;
  }
  for (int k = 0; k <= n; ++k) {
    const double t = guess_times_[k];
    if (ballistic) {
      const double a = std::clamp((t - push_start) / push, 0.0, 1.0);
      guess_p_.col(k) = task.start_position + a * a * push_d;
      guess_v_.col(k) = 2.0 * a / push * push_d;
      if (t > lift_off) {
        const double tau = t - lift_off;
        guess_p_.col(k) = task.start_position + push_d + tau * v0 + 0.5 * tau * tau * gravity;
        guess_v_.col(k) = v0 + tau * gravity;
      }
    } else {
      guess_p_.col(k) = task.start_position + drift * t;
      guess_v_.col(k) = drift;
      for (const auto& [a, b] : flights) {
        if (t >= a && t <= b) {
          guess_p_(2, k) += 0.5 * g * (t - a) * (b - t);
          guess_v_(2, k) += 0.5 * g * (a + b - 2.0 * t);
        }
      }
    }
    const auto [s, rate] = RotationProfile(t);
    reference_R_.push_back(start_rotation_ * math::Exp((s * rotation_vector_).eval()));
    guess_R_.push_back(reference_R_.back());
    guess_w_.col(k) = rate * rotation_vector_;
  }
  guess_v_.col(0).setZero();
  guess_w_.col(0).setZero();
}

void SrbTranscription::AddVariables(const JumpTask& task) {
  const int n = num_intervals();
  const int nf = static_cast<int>(feet_.size());
  const int np = static_cast<int>(task.phases.size());
  const srb::SrbModel<double>& model = options_.model;

  // Stance runs and force blocks.
  force_index_.assign(n, std::vector<int>(nf, -1));
  run_of_.assign(n, std::vector<int>(nf, -1));
  int forces = 0;
  for (int s = 0; s < nf; ++s) {
    int current = -1;
    for (int k = 0; k < n; ++k) {
      if (!Stance(interval_phase_[k], s)) {
        current = -1;
        continue;
      }
      if (current < 0) {
        current = static_cast<int>(runs_.size());
        runs_.push_back({s, k, k + 1, 0});
      }
      runs_[current].last_knot = k + 1;
      run_of_[k][s] = current;
      force_index_[k][s] = forces++;
    }
  }
  off_p_ = 0;
  off_v_ = off_p_ + 3 * (n + 1);
  off_R_ = off_v_ + 3 * (n + 1);
  off_w_ = off_R_ + 9 * (n + 1);
  off_L_ = off_w_ + 3 * (n + 1);
  off_theta_ = off_L_ + 3 * (n + 1);
  off_F_ = off_theta_ + 3 * n;
  off_A_ = off_F_ + 3 * n;
  off_f_ = off_A_ + 3 * n;
  off_foot_ = off_f_ + 3 * forces;
  off_T_ = off_foot_ + 3 * static_cast<int>(runs_.size());
  num_variables_ = off_T_ + np;
  for (int s = 0; s < nf; ++s) {
    for (int k = 0; k < n; ++k) {
      if (force_index_[k][s] >= 0) force_index_[k][s] = off_f_ + 3 * force_index_[k][s];
    }
  }
  for (size_t r = 0; r < runs_.size(); ++r) runs_[r].index = off_foot_ + 3 * static_cast<int>(r);

  auto set = [&](const std::string& name, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                 const Eigen::VectorXd& init) {
    set_names_.push_back(name);
    program_.AddVariableSet(VariableSet(name, lo, hi, init));
  };
  auto free = [](int size) {
    return std::pair<Eigen::VectorXd, Eigen::VectorXd>(Eigen::VectorXd::Constant(size, -kInf),
                                                       Eigen::VectorXd::Constant(size, kInf));
  };

  // Positions: fixed ends, COM clearance over the terrain under the guess.
  {
    auto [lo, hi] = free(3 * (n + 1));
    Eigen::VectorXd init = Eigen::Map<const Eigen::VectorXd>(guess_p_.data(), 3 * (n + 1));
    for (int k = 1; k < n; ++k) {
      lo[3 * k + 2] = terrain_.HeightAt(guess_p_(0, k), guess_p_(1, k)) + task.min_body_clearance;
    }
    lo.head<3>() = hi.head<3>() = task.start_position;
    lo.tail<3>() = hi.tail<3>() = task.target_position;
    set("srb_position", lo, hi, init);
  }
  {
    auto [lo, hi] = free(3 * (n + 1));
    lo.head<3>().setZero();
    hi.head<3>().setZero();
    set("srb_velocity", lo, hi, Eigen::Map<const Eigen::VectorXd>(guess_v_.data(), 3 * (n + 1)));
  }
  {
    auto [lo, hi] = free(9 * (n + 1));
    Eigen::VectorXd init(9 * (n + 1));
    for (int k = 0; k <= n; ++k) {
      init.segment<9>(9 * k) = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(guess_R_[k].data());
    }
    lo.head<9>() = hi.head<9>() = init.head<9>();
    const Eigen::Matrix3d target = start_rotation_ * math::Exp(rotation_vector_);
    init.tail<9>() = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(target.data());
    set("srb_rotation", lo, hi, init);
  }
  {
    auto [lo, hi] = free(3 * (n + 1));
    lo.head<3>().setZero();
    hi.head<3>().setZero();
    set("srb_angular_velocity", lo, hi,
        Eigen::Map<const Eigen::VectorXd>(guess_w_.data(), 3 * (n + 1)));
  }
  {
    auto [lo, hi] = free(3 * (n + 1));
    Eigen::VectorXd init(3 * (n + 1));
    for (int k = 0; k <= n; ++k) {
      init.segment<3>(3 * k) = guess_R_[k] * model.inertia() * guess_w_.col(k);
    }
    set("srb_momentum", lo, hi, init);
  }
  {
    auto [lo, hi] = free(3 * n);
    Eigen::VectorXd init(3 * n);
    for (int k = 0; k < n; ++k) {
      init.segment<3>(3 * k) = math::RotationError(guess_R_[k], guess_R_[k + 1]);
    }
    set("srb_rotation_increment", lo, hi, init);
  }

  // Stance foot positions (needed by the force and moment guesses).
  Eigen::VectorXd foot_lo = Eigen::VectorXd::Constant(3 * runs_.size(), -kInf);
  Eigen::VectorXd foot_hi = Eigen::VectorXd::Constant(3 * runs_.size(), kInf);
  Eigen::VectorXd foot_init(3 * runs_.size());
  for (size_t r = 0; r < runs_.size(); ++r) {
    const StanceRun& run = runs_[r];
    const int k = run.first_knot;
    Eigen::Vector3d pos = guess_p_.col(k) + guess_R_[k] * workspaces_[run.foot].center;
    pos.z() = terrain_.HeightAt(pos.x(), pos.y()) + options_.foot_radius;
    foot_init.segment<3>(3 * r) = pos;
    foot_lo[3 * r + 2] = foot_hi[3 * r + 2] = pos.z();
    if (k == 0) {  // (2a): the initial stance is given
      foot_lo.segment<3>(3 * r) = foot_hi.segment<3>(3 * r) = pos;
    }
  }

  // Totals F, A (scaled) and per-foot forces.
  Eigen::VectorXd f_lo(3 * forces), f_hi(3 * forces), f_init(3 * forces);
  Eigen::VectorXd total_lo = Eigen::VectorXd::Zero(3 * n), total_hi = Eigen::VectorXd::Zero(3 * n);
  Eigen::VectorXd F_init = Eigen::VectorXd::Zero(3 * n), A_init = Eigen::VectorXd::Zero(3 * n);
  const double fz_min = task.min_normal_force / force_scale_;
  const double fz_max = task.max_normal_force / force_scale_;
  for (int k = 0; k < n; ++k) {
    int count = 0;
    for (int s = 0; s < nf; ++s) count += force_index_[k][s] >= 0 ? 1 : 0;
    if (count == 0) continue;
    total_lo.segment<3>(3 * k).setConstant(-kInf);
    total_hi.segment<3>(3 * k).setConstant(kInf);
    for (int s = 0; s < nf; ++s) {
      const int j = force_index_[k][s] - off_f_;
      if (j < 0) continue;
      f_lo.segment<3>(j) << -task.friction * fz_max, -task.friction * fz_max, fz_min;
      f_hi.segment<3>(j) << task.friction * fz_max, task.friction * fz_max, fz_max;
      const Eigen::Vector3d f(0.0, 0.0, std::clamp(1.0 / count, fz_min, fz_max));
      f_init.segment<3>(j) = f;
      F_init.segment<3>(3 * k) += f;
      const Eigen::Vector3d pos = foot_init.segment<3>(runs_[run_of_[k][s]].index - off_foot_);
      A_init.segment<3>(3 * k) += pos.cross(f);
    }
  }
  set("srb_total_force", total_lo, total_hi, F_init);
  set("srb_total_moment", total_lo, total_hi, A_init);
  set("srb_force", f_lo, f_hi, f_init);
  set("srb_foot", foot_lo, foot_hi, foot_init);

  Eigen::VectorXd t_lo(np), t_hi(np), t_init(np);
  for (int i = 0; i < np; ++i) {
    t_lo[i] = task.phases[i].min_duration;
    t_hi[i] = task.phases[i].max_duration;
  }
  {
    int k = 0;
    for (int i = 0; i < np; ++i) {
      t_init[i] = guess_times_[k + phase_knots_[i]] - guess_times_[k];
      k += phase_knots_[i];
    }
  }
  set("srb_duration", t_lo, t_hi, t_init);
}

void SrbTranscription::AddConstraints(const JumpTask& task) {
  const int n = num_intervals();
  const int nf = static_cast<int>(feet_.size());
  const srb::SrbModel<double>& model = options_.model;
  std::vector<double> inverse_knots(n);
  for (int k = 0; k < n; ++k) inverse_knots[k] = 1.0 / phase_knots_[interval_phase_[k]];

  // (2e) wrench sums of the stance intervals.
  std::vector<WrenchSumConstraint::Interval> wrench;
  for (int k = 0; k < n; ++k) {
    WrenchSumConstraint::Interval in{F(k), A(k), {}};
    for (int s = 0; s < nf; ++s) {
      if (force_index_[k][s] >= 0)
        in.feet.push_back({force_index_[k][s], runs_[run_of_[k][s]].index});
    }
    if (!in.feet.empty()) wrench.push_back(in);
  }
  program_.AddConstraintSet(
      std::make_unique<WrenchSumConstraint>("srb_wrench_sum", set_names_, std::move(wrench)));

  const bool exact = options_.hessian != HessianMode::kLimitedMemory;
  // (2e) translation and momentum.
  {
    std::vector<std::vector<int>> cols(n);
    std::vector<std::vector<int>> mcols(n);
    for (int k = 0; k < n; ++k) {
      auto& c = cols[k];
      Append(c, P(k), 3);
      Append(c, V(k), 3);
      Append(c, P(k + 1), 3);
      Append(c, V(k + 1), 3);
      Append(c, F(k), 3);
      c.push_back(Tv(interval_phase_[k]));
      auto& m = mcols[k];
      Append(m, L(k), 3);
      Append(m, L(k + 1), 3);
      Append(m, A(k), 3);
      Append(m, F(k), 3);
      Append(m, P(k), 3);
      Append(m, V(k), 3);
      m.push_back(Tv(interval_phase_[k]));
    }
    TranslationDefect translation{inverse_knots, force_scale_ / model.mass(), model.gravity()};
    program_.AddConstraintSet(MakePartialHessianKnotSet("srb_translation", set_names_,
                                                        Columns(cols, 16), translation, exact));
    MomentumDefect momentum{inverse_knots, force_scale_, model.gravity()};
    program_.AddConstraintSet(MakePartialHessianKnotSet("srb_momentum_step", set_names_,
                                                        Columns(mcols, 19), momentum, exact));
  }
  // Momentum definition at every knot.
  {
    std::vector<std::vector<int>> cols(n + 1);
    for (int k = 0; k <= n; ++k) {
      Append(cols[k], R(k), 9);
      Append(cols[k], W(k), 3);
      Append(cols[k], L(k), 3);
    }
    program_.AddConstraintSet(
        MakePartialHessianKnotSet("srb_momentum_definition", set_names_, Columns(cols, 15),
                                  MomentumDefinition{model.inertia()}, exact));
  }
  // (2f), through the rotation increments.
  {
    std::vector<std::vector<int>> cols(n);
    std::vector<std::vector<int>> icols(n);
    for (int k = 0; k < n; ++k) {
      Append(cols[k], R(k), 9);
      Append(cols[k], R(k + 1), 9);
      Append(cols[k], Theta(k), 3);
      Append(icols[k], Theta(k), 3);
      Append(icols[k], W(k), 3);
      Append(icols[k], W(k + 1), 3);
      icols[k].push_back(Tv(interval_phase_[k]));
    }
    RotationIncrement increment{inverse_knots, 0.5, 0.5, 1.0 / 12.0};
    if (options_.rotation_update != SrbRotationUpdate::kMagnus) increment.weight_cross = 0.0;
    if (options_.rotation_update == SrbRotationUpdate::kPaper) {
      increment.weight_start = 1.0;
      increment.weight_end = 0.0;
    }
    program_.AddConstraintSet(MakePartialHessianKnotSet("srb_rotation_increment", set_names_,
                                                        Columns(icols, 10), increment, exact));
    program_.AddConstraintSet(MakePartialHessianKnotSet(
        "srb_rotation_step", set_names_, Columns(cols, 21), RotationStep{taylor_}, exact));
  }
  // (2b) final orientation.
  {
    std::vector<std::vector<int>> cols(1);
    Append(cols[0], R(n), 9);
    const Eigen::Matrix3d target = start_rotation_ * math::Exp(rotation_vector_);
    program_.AddConstraintSet(MakeKnotConstraintSet(
        "srb_final_rotation", set_names_, Columns(cols, 9), FinalRotation{target}, exact));
  }
  // (2c) stance feet in their spheres at every knot of their run.
  {
    std::vector<std::vector<int>> cols;
    FootSphere sphere;
    for (const StanceRun& run : runs_) {
      for (int k = run.first_knot; k <= run.last_knot; ++k) {
        std::vector<int> c;
        Append(c, R(k), 9);
        Append(c, P(k), 3);
        Append(c, run.index, 3);
        cols.push_back(c);
        sphere.centers.push_back(workspaces_[run.foot].center);
        sphere.radii.push_back(workspaces_[run.foot].radius);
      }
    }
    if (!cols.empty()) {
      auto& set = program_.AddConstraintSet(MakeKnotConstraintSet(
          "srb_foot_sphere", set_names_, Columns(cols, 15), std::move(sphere), exact));
      set.SetKnotBounds(Eigen::VectorXd::Constant(1, -kInf), Eigen::VectorXd::Zero(1));
    }
  }
  // (2d) friction cones.
  {
    std::vector<std::vector<int>> cols;
    for (int k = 0; k < n; ++k) {
      for (int s = 0; s < nf; ++s) {
        if (force_index_[k][s] < 0) continue;
        std::vector<int> c;
        Append(c, force_index_[k][s], 3);
        cols.push_back(c);
      }
    }
    if (!cols.empty()) {
      auto& set = program_.AddConstraintSet(MakeKnotConstraintSet(
          "srb_friction_cone", set_names_, Columns(cols, 3), FrictionCone{task.friction}, exact));
      set.SetKnotBounds(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, kInf));
    }
  }
  // (2d) swing-foot clearance at knots where the foot touches nothing on either side.
  {
    std::vector<std::vector<int>> cols;
    SwingClearance clearance;
    for (int k = 1; k <= n; ++k) {
      for (int s = 0; s < nf; ++s) {
        const bool before = Stance(interval_phase_[k - 1], s);
        const bool after = k < n && Stance(interval_phase_[k], s);
        if (before || after) continue;
        std::vector<int> c = {R(k) + 2, R(k) + 5, R(k) + 8, P(k) + 2};
        cols.push_back(c);
        const FootWorkspace& w = workspaces_[s];
        const Eigen::Vector3d centre = guess_p_.col(k) + guess_R_[k] * w.center;
        clearance.centers.push_back(w.center);
        clearance.radii.push_back(w.radius);
        clearance.heights.push_back(terrain_.HeightAt(centre.x(), centre.y()) +
                                    options_.foot_radius + task.min_foot_clearance);
      }
    }
    if (!cols.empty()) {
      auto& set = program_.AddConstraintSet(MakeKnotConstraintSet(
          "srb_swing_clearance", set_names_, Columns(cols, 4), std::move(clearance), exact));
      set.SetKnotBounds(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, kInf));
    }
  }
  // (2g) total time.
  {
    const int np = static_cast<int>(phase_knots_.size());
    Eigen::MatrixXi cols(np, 1);
    for (int i = 0; i < np; ++i) cols(i, 0) = Tv(i);
    auto set = std::make_unique<KnotConstraintSet<DurationSum, Eigen::Dynamic, Eigen::Dynamic>>(
        "srb_total_time", set_names_, cols, DurationSum{}, exact, 1);
    const double hi = task.max_total_time > 0.0 ? task.max_total_time : kInf;
    set->SetKnotBounds(Eigen::VectorXd::Constant(1, task.min_total_time),
                       Eigen::VectorXd::Constant(1, hi));
    program_.AddConstraintSet(std::move(set));
  }
}

void SrbTranscription::AddCosts(const JumpTask& task) {
  const int n = num_intervals();
  const int nf = static_cast<int>(feet_.size());
  const bool exact = options_.hessian != HessianMode::kLimitedMemory;
  const SrbWeights& w = task.srb_weights;
  {
    std::vector<std::vector<int>> cols;
    for (int k = 1; k <= n; ++k) {
      std::vector<int> c;
      Append(c, W(k), 3);
      cols.push_back(c);
    }
    program_.AddCostTerm(std::make_unique<KnotCostTerm<SquaredNormCost, 3>>(
        "srb_angular_velocity_cost", set_names_, Columns(cols, 3),
        SquaredNormCost{w.angular_velocity}, exact));
  }
  {
    const bool per_second = options_.force_cost_per_second;
    const int inputs = per_second ? 4 : 3;
    std::vector<std::vector<int>> cols;
    IntervalForceCost integral{w.force * force_scale_ * force_scale_, {}};
    for (int k = 0; k < n; ++k) {
      for (int s = 0; s < nf; ++s) {
        if (force_index_[k][s] < 0) continue;
        std::vector<int> c;
        Append(c, force_index_[k][s], 3);
        if (per_second) c.push_back(Tv(interval_phase_[k]));
        cols.push_back(c);
        integral.inverse_knots.push_back(1.0 / phase_knots_[interval_phase_[k]]);
      }
    }
    if (!cols.empty() && per_second) {
      program_.AddCostTerm(std::make_unique<KnotCostTerm<IntervalForceCost, 4>>(
          "srb_force_cost", set_names_, Columns(cols, inputs), std::move(integral), exact));
    } else if (!cols.empty()) {
      program_.AddCostTerm(std::make_unique<KnotCostTerm<SquaredNormCost, 3>>(
          "srb_force_cost", set_names_, Columns(cols, inputs),
          SquaredNormCost{w.force * force_scale_ * force_scale_}, exact));
    }
  }
  {
    std::vector<std::vector<int>> cols;
    RotationErrorCost cost{w.rotation, {}};
    for (int k = 1; k <= n; ++k) {
      std::vector<int> c;
      Append(c, R(k), 9);
      cols.push_back(c);
      cost.references.push_back(reference_R_[k]);
    }
    program_.AddCostTerm(std::make_unique<KnotCostTerm<RotationErrorCost, 9>>(
        "srb_rotation_cost", set_names_, Columns(cols, 9), std::move(cost), exact));
  }
  if (w.touchdown_velocity > 0.0) {
    std::vector<int> c;
    Append(c, V(n), 3);
    program_.AddCostTerm(std::make_unique<KnotCostTerm<HorizontalSquaredNormCost, 3>>(
        "srb_touchdown_velocity_cost", set_names_, Columns({c}, 3),
        HorizontalSquaredNormCost{w.touchdown_velocity}, exact));
  }
}

std::vector<double> SrbTranscription::Durations(const Eigen::VectorXd& x) const {
  std::vector<double> d;
  for (size_t i = 0; i < phase_knots_.size(); ++i) d.push_back(x[Tv(static_cast<int>(i))]);
  return d;
}

std::vector<double> SrbTranscription::StepAngles(const Eigen::VectorXd& x) const {
  std::vector<double> angles;
  for (int k = 0; k < num_intervals(); ++k) angles.push_back(x.segment<3>(Theta(k)).norm());
  return angles;
}

SrbKnotTrajectory SrbTranscription::Extract(const Eigen::VectorXd& x) const {
  const int n = num_intervals();
  const int nf = static_cast<int>(feet_.size());
  SrbKnotTrajectory out;
  out.feet = feet_;
  out.interval_phase = interval_phase_;
  out.times.assign(n + 1, 0.0);
  for (int k = 0; k < n; ++k) {
    const int i = interval_phase_[k];
    out.times[k + 1] = out.times[k] + x[Tv(i)] / phase_knots_[i];
  }
  out.position.resize(3, n + 1);
  out.velocity.resize(3, n + 1);
  out.angular_velocity.resize(3, n + 1);
  for (int k = 0; k <= n; ++k) {
    out.position.col(k) = x.segment<3>(P(k));
    out.velocity.col(k) = x.segment<3>(V(k));
    out.angular_velocity.col(k) = x.segment<3>(W(k));
    out.rotation.push_back(Eigen::Map<const Eigen::Matrix3d>(x.data() + R(k)));
  }
  for (int k = 0; k < n; ++k) {
    Eigen::Matrix3Xd forces = Eigen::Matrix3Xd::Zero(3, nf);
    Eigen::Matrix3Xd where = Eigen::Matrix3Xd::Zero(3, nf);
    for (int s = 0; s < nf; ++s) {
      if (force_index_[k][s] < 0) continue;
      forces.col(s) = force_scale_ * x.segment<3>(force_index_[k][s]);
      where.col(s) = x.segment<3>(runs_[run_of_[k][s]].index);
    }
    out.forces.push_back(forces);
    out.contact_positions.push_back(where);
  }
  for (int k = 0; k <= n; ++k) {
    Eigen::Matrix3Xd feet(3, nf);
    for (int s = 0; s < nf; ++s) {
      int run = -1;
      if (k < n && run_of_[k][s] >= 0) run = run_of_[k][s];
      if (run < 0 && k > 0 && run_of_[k - 1][s] >= 0) run = run_of_[k - 1][s];
      if (run >= 0) {
        feet.col(s) = x.segment<3>(runs_[run].index);
      } else {
        Eigen::Vector3d c = out.position.col(k) + out.rotation[k] * workspaces_[s].center;
        c.z() = std::max(c.z(), terrain_.HeightAt(c.x(), c.y()) + options_.foot_radius);
        feet.col(s) = c;
      }
    }
    out.foot_positions.push_back(feet);
  }
  return out;
}

}  // namespace caper::opt
