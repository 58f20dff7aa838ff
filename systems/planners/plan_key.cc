#include "systems/planners/plan_key.h"

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <typeinfo>

#include "framework/common/version.h"
#include "optimization/jump_task/jump_task_writer.h"

namespace caper {
namespace {

// A key's text: `name=value;` items, numbers in their shortest exact form.
class KeyText {
 public:
  KeyText& Add(const char* name, const std::string& value) {
    text_ += name;
    text_ += '=';
    text_ += value;
    text_ += ';';
    return *this;
  }
  KeyText& Add(const char* name, const char* value) { return Add(name, std::string(value)); }
  KeyText& Add(const char* name, double x) { return Add(name, Exact(x)); }
  KeyText& Add(const char* name, int x) { return Add(name, std::to_string(x)); }
  KeyText& Add(const char* name, bool x) { return Add(name, std::string(x ? "1" : "0")); }
  KeyText& Add(const char* name, const Eigen::Ref<const Eigen::MatrixXd>& m) {
    std::string values = std::to_string(m.rows()) + "x" + std::to_string(m.cols()) + ":";
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      for (Eigen::Index i = 0; i < m.rows(); ++i) values += Exact(m(i, j)) + ",";
    }
    return Add(name, values);
  }
  const std::string& text() const { return text_; }

 private:
  static std::string Exact(double x) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), x);
    return std::string(buffer, result.ptr);
  }
  std::string text_;
};

// FNV-1a, 64 bit: stable across builds and platforms (std::hash is not).
std::string Hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof(buffer), "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

void AddHeader(KeyText* k, const char* kind) {
  k->Add("kind", kind)
      .Add("format", kPlanFormat)
      .Add("version", std::string(CaperVersion()))
      .Add("revision", std::string(CaperSourceRevision()));
}

void AddSolver(KeyText* k, const opt::SolverOptions& s) {
  k->Add("solver.tolerance", s.tolerance)
      .Add("solver.constraint_tolerance", s.constraint_tolerance)
      .Add("solver.max_iterations", s.max_iterations)
      .Add("solver.hessian", static_cast<int>(s.hessian))
      .Add("solver.linear_solver", static_cast<int>(s.linear_solver));
  if (s.warm_start != nullptr) k->Add("solver.warm_start", s.warm_start->x);
  for (const auto& [name, value] : s.string_options) k->Add(("solver." + name).c_str(), value);
  for (const auto& [name, value] : s.int_options) k->Add(("solver." + name).c_str(), value);
  for (const auto& [name, value] : s.double_options) k->Add(("solver." + name).c_str(), value);
}

void AddModel(KeyText* k, const multibody::Model& m) {
  k->Add("model.njoints", m.njoints)
      .Add("model.nq", m.nq)
      .Add("model.nv", m.nv)
      .Add("model.floating_base", m.floating_base)
      .Add("model.gravity", m.gravity);
  for (int i = 0; i < m.njoints; ++i) {
    k->Add("joint", m.joint_name[i])
        .Add("body", m.body_name[i])
        .Add("parent", m.parent[i])
        .Add("type", static_cast<int>(m.joint_type[i]))
        .Add("axis", m.joint_axis[i])
        .Add("rotation", m.joint_placement[i].rotation())
        .Add("translation", m.joint_placement[i].translation())
        .Add("mass", m.inertia[i].mass())
        .Add("first_moment", m.inertia[i].first_moment())
        .Add("inertia", m.inertia[i].rotational());
  }
  k->Add("damping", m.damping)
      .Add("friction", m.friction)
      .Add("velocity_limit", m.velocity_limit)
      .Add("effort_limit", m.effort_limit)
      .Add("lower_position_limit", m.lower_position_limit)
      .Add("upper_position_limit", m.upper_position_limit);
  for (const multibody::Frame& f : m.frames) {
    k->Add("frame", f.name)
        .Add("body", f.body)
        .Add("rotation", f.placement.rotation())
        .Add("translation", f.placement.translation());
  }
  for (const multibody::CollisionGeometry& g : m.collisions) {
    k->Add("collision", g.link + "/" + g.name)
        .Add("body", g.body)
        .Add("type", static_cast<int>(g.type))
        .Add("rotation", g.placement.rotation())
        .Add("translation", g.placement.translation())
        .Add("radius", g.radius)
        .Add("size", g.size);
  }
}

// What the full-body problem reads of the SRB plan: the timings, the schedule and the samples.
void AddSrbPlanContent(KeyText* k, const opt::SrbPlan& p) {
  k->Add("srb.task", p.task_name)
      .Add("srb.durations", Eigen::Map<const Eigen::VectorXd>(
                                p.durations.data(), static_cast<Eigen::Index>(p.durations.size())))
      .Add("srb.sample_rate_hz", p.sample_rate_hz)
      .Add("srb.position", p.position)
      .Add("srb.velocity", p.velocity)
      .Add("srb.angular_velocity", p.angular_velocity);
  for (const std::string& f : p.feet) k->Add("srb.foot", f);
  for (std::size_t i = 0; i < p.phase_names.size(); ++i) {
    std::string stance;
    for (const std::string& f : p.stance_feet[i]) stance += f + ",";
    k->Add("srb.phase", p.phase_names[i]).Add("srb.stance", stance);
  }
  for (std::size_t i = 0; i < p.times.size(); ++i) {
    k->Add("t", p.times[i])
        .Add("R", p.rotation[i])
        .Add("feet", p.foot_positions[i])
        .Add("forces", p.forces[i]);
  }
}

}  // namespace

std::string SrbPlanKeyText(const opt::JumpTask& task, const opt::SrbTimingOptions& o) {
  KeyText k;
  AddHeader(&k, "srb_plan");
  // The SRB problem reads no full-body setting: a change there keeps the SRB plan.
  opt::JumpTask srb_task = task;
  srb_task.full_body = opt::FullBodySettings{};
  k.Add("task", opt::JumpTaskToYaml(srb_task));
  AddSolver(&k, o.solver);
  k.Add("backend", o.backend ? std::string(typeid(*o.backend).name()) : std::string("ipopt"))
      .Add("hessian", static_cast<int>(o.hessian))
      .Add("knot_scale", o.knot_scale)
      .Add("srb.mass", o.model.mass())
      .Add("srb.inertia", o.model.inertia())
      .Add("srb.gravity", o.model.gravity())
      .Add("foot_radius", o.foot_radius)
      .Add("rotation_update", static_cast<int>(o.rotation_update))
      .Add("taylor_exponential", o.taylor_exponential ? (*o.taylor_exponential ? 1 : 0) : -1)
      .Add("force_cost_per_second", o.force_cost_per_second)
      .Add("sample_rate_hz", o.sample_rate_hz);
  for (const opt::FootWorkspace& w : o.foot_workspaces) {
    k.Add("workspace", w.foot).Add("center", w.center).Add("radius", w.radius);
  }
  return k.text();
}

std::string JointPlanKeyText(const multibody::Model& model, const opt::JumpTask& task,
                             const opt::SrbPlan& srb_plan, const FullBodyPlannerOptions& o) {
  KeyText k;
  AddHeader(&k, "joint_plan");
  k.Add("task", opt::JumpTaskToYaml(task));
  AddModel(&k, model);
  AddSrbPlanContent(&k, srb_plan);
  const opt::FullBodyOptions& f = o.full_body;
  AddSolver(&k, f.solver);
  k.Add("dt", f.dt)
      .Add("exact_hessian", f.exact_hessian)
      .Add("scale.configuration", f.variable_scales.configuration)
      .Add("scale.velocity", f.variable_scales.velocity)
      .Add("scale.torque", f.variable_scales.torque)
      .Add("scale.force", f.variable_scales.force)
      .Add("initial_guess", static_cast<int>(f.initial_guess))
      .Add("base_dynamics", static_cast<int>(f.base_dynamics))
      .Add("world_frame_step", f.world_frame_step)
      .Add("contact_below_foot", f.contact_below_foot)
      .Add("rolling_feet", f.rolling_feet)
      .Add("com_step", f.com_step)
      .Add("task_transcription", f.task_transcription)
      .Add("initial_forces_from_reference", f.initial_forces_from_reference)
      .Add("voltage_envelope", f.voltage_envelope)
      .Add("clearance", f.clearance)
      .Add("self_collision", f.self_collision)
      .Add("clearance_margin", f.clearance_margin)
      .Add("self_collision_margin", f.self_collision_margin)
      .Add("pre_landing_knots", f.pre_landing_knots)
      .Add("final_com_tolerance", f.final_com_tolerance)
      .Add("final_rotation_tolerance", f.final_rotation_tolerance)
      .Add("landing_extension_time", o.landing_extension_time)
      .Add("max_landing_extension", o.max_landing_extension);
  for (const std::string& frame : o.foot_frames) k.Add("foot_frame", frame);
  return k.text();
}

std::string SrbPlanKey(const opt::JumpTask& task, const opt::SrbTimingOptions& options) {
  return Hash(SrbPlanKeyText(task, options));
}

std::string JointPlanKey(const multibody::Model& model, const opt::JumpTask& task,
                         const opt::SrbPlan& srb_plan, const FullBodyPlannerOptions& options) {
  return Hash(JointPlanKeyText(model, task, srb_plan, options));
}

}  // namespace caper
