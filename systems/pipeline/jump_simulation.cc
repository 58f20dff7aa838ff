#include "systems/pipeline/jump_simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "framework/common/interruption.h"
#include "framework/math/so3.h"
#include "framework/primitives/constant_value_source.h"
#include "framework/primitives/vector_log_sink.h"
#include "framework/simulator/simulator.h"
#include "models/multibody/center_of_mass.h"
#include "models/multibody/centroidal.h"

namespace caper {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

double TiltDeg(const Eigen::Matrix3d& rotation) { return math::Tilt(rotation) * kDeg; }

// The verdict: the first of the success criteria the landing fails, if any.
JumpOutcome Judge(JumpOutcome out, const JumpSimulationOptions& options) {
  if (out.failure_reason == "interrupted") {
    out.failure = "interrupted at t = " + std::to_string(out.simulated_time_s) + " s";
  } else if (out.touchdown_time_s < 0.0) {
    out.failure =
        "no touchdown within " + std::to_string(options.touchdown_wait) + " s of the plan's end";
    out.failure_reason = "no_touchdown";
  } else if (out.body_contact) {
    out.failure = "body contact: a knee or the trunk touched the terrain";
    out.failure_reason = "body_contact";
  } else if (out.final_tilt_deg > options.max_tilt_deg) {
    out.failure = "trunk tilt " + std::to_string(out.final_tilt_deg) + " deg after landing";
    out.failure_reason = "tilt";
  } else if (out.final_position_error_m > options.max_position_error_m) {
    out.failure = "COM " + std::to_string(out.final_position_error_m) + " m from the target";
    out.failure_reason = "position_error";
  } else if (out.final_yaw_error_deg > options.max_yaw_error_deg) {
    out.failure = "heading " + std::to_string(out.final_yaw_error_deg) + " deg off the target";
    out.failure_reason = "heading_error";
  }
  out.success = out.failure.empty();
  return out;
}

}  // namespace

struct JumpSimulation::Impl {
  opt::JumpTask task;
  JumpSimulationOptions options;
  std::unique_ptr<Diagram> diagram;
  JumpPipeline p;
  std::unique_ptr<Simulator> simulator;
  VectorLogSink* log_state = nullptr;
  VectorLogSink* log_q_des = nullptr;
  VectorLogSink* log_v_des = nullptr;
  VectorLogSink* log_tau_des = nullptr;
  VectorLogSink* log_tau = nullptr;
  VectorLogSink* log_forces = nullptr;
  VectorLogSink* log_mode = nullptr;
  VectorLogSink* log_contact = nullptr;
  bool ran = false;

  VectorLog Log(const VectorLogSink* sink) const {
    return sink->GetLog(diagram->GetSubsystemContext(*sink, simulator->get_context()));
  }
};

JumpSimulation::JumpSimulation(const opt::JumpTask& task, const JumpSimulationOptions& options,
                               JumpPipelineBlocks blocks)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.task = task;
  m.options = options;
  DiagramBuilder builder("jump_" + task.name);
  m.p = AddJumpPipeline(&builder, task, std::move(blocks), options.pipeline);
  // Room for the samples of a plan up to 5 s, so that logging does not allocate in the loop.
  const int reserve =
      static_cast<int>((5.0 + options.touchdown_wait + options.settle_time) / options.log_period);
  const auto add_log = [&](const char* name, const OutputPort& port) {
    auto* sink = builder.AddNamedSystem(
        name, std::make_unique<VectorLogSink>(port.size(), options.log_period, reserve));
    builder.Connect(port, sink->get_input_port(0));
    return sink;
  };
  const JumpPipeline& p = m.p;
  if (options.log) {
    m.log_state = add_log("log_state", p.plant->GetOutputPort("state"));
    m.log_q_des = add_log("log_q_des", p.interpolator->GetOutputPort("q_des"));
    m.log_v_des = add_log("log_v_des", p.interpolator->GetOutputPort("v_des"));
    m.log_tau_des = add_log("log_tau_des", p.interpolator->GetOutputPort("tau_des"));
    m.log_tau = add_log("log_tau", p.controller_switch->GetOutputPort("y"));
    m.log_forces = add_log("log_contact_forces", p.plant->GetOutputPort("contact_forces"));
    m.log_mode = add_log("log_mode", p.detector->GetOutputPort("mode"));
    m.log_contact = add_log("log_contact", p.detector->GetOutputPort("contact"));
  }
  m.diagram = builder.Build();
  m.simulator = std::make_unique<Simulator>(*m.diagram);
  m.simulator->set_integrator(MakePlantIntegrator(options.integrator));
}

JumpSimulation::~JumpSimulation() = default;

const Diagram& JumpSimulation::diagram() const { return *impl_->diagram; }
const JumpPipeline& JumpSimulation::pipeline() const { return impl_->p; }
Context& JumpSimulation::context() { return impl_->simulator->get_mutable_context(); }
const Simulator& JumpSimulation::simulator() const { return *impl_->simulator; }

const opt::SrbPlan& JumpSimulation::srb_plan() {
  const System& planner = *impl_->p.srb_planner;
  return planner.GetOutputPort("srb_plan")
      .Eval<opt::SrbPlan>(impl_->diagram->GetSubsystemContext(planner, context()));
}

const opt::JointPlan& JumpSimulation::joint_plan() {
  const System& planner = *impl_->p.full_body_planner;
  return planner.GetOutputPort("joint_plan")
      .Eval<opt::JointPlan>(impl_->diagram->GetSubsystemContext(planner, context()));
}

JumpSimulationResult JumpSimulation::Run(const Eigen::Isometry3d& initial_offset) {
  Impl& m = *impl_;
  if (m.ran) throw std::logic_error("JumpSimulation::Run: task '" + m.task.name + "' ran already");
  m.ran = true;
  const opt::JumpTask& task = m.task;
  const JumpSimulationOptions& options = m.options;
  const JumpPipeline& p = m.p;
  const opt::JointPlan& plan = joint_plan();
  if (plan.num_knots() < 2) {
    throw std::invalid_argument("JumpSimulation: task '" + task.name +
                                "': the joint plan is empty");
  }
  Simulator& simulator = *m.simulator;
  Context& root = simulator.get_mutable_context();
  SetJumpInitialState(*m.diagram, p, &root, initial_offset);

  const LandingSetpoint setpoint =
      TaskLandingSetpoint(task, options.pipeline.landing.setpoint.height);
  JumpOutcome out;
  const Context& plant_context = m.diagram->GetSubsystemContext(*p.plant, root);
  const Context& detector_context = m.diagram->GetSubsystemContext(*p.detector, root);
  const OutputPort& state_port = p.plant->GetOutputPort("state");
  const OutputPort& body_contact_port = p.plant->GetOutputPort("body_contact");
  const OutputPort& mode_port = p.detector->GetOutputPort("mode");
  const double give_up = plan.duration() + options.touchdown_wait;
  const double horizon = give_up + options.settle_time;
  // Body contact is checked once a millisecond (as the logs sample): its contact kinematics
  // would otherwise be evaluated again at every 0.1 ms step, and a knee or trunk strike lasts
  // longer than that.
  double next_contact_check = 0.0;
  // The plan's lift-off: its first knot without contact force after one with.
  int lift_off_knot = -1;
  for (int k = 1; k < plan.num_knots() && lift_off_knot < 0; ++k) {
    if (plan.contact_forces.col(k).isZero(0.0) && !plan.contact_forces.col(k - 1).isZero(0.0)) {
      lift_off_knot = k;
    }
  }
  const multibody::Model& nominal = p.plant->model();
  multibody::Data momentum_data(nominal);
  const auto momentum = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    return Eigen::Matrix<double, 6, 1>(multibody::CentroidalMomentum(nominal, momentum_data, q, v));
  };
  bool lift_off_measured = lift_off_knot < 0;
  simulator.set_monitor([&](const Context& context) {
    const double t = context.get_time();
    if (StopRequested()) {
      out.failure_reason = "interrupted";
      return MonitorResult::Stop("interrupted");
    }
    if (!lift_off_measured && t >= lift_off_knot * plan.dt - 1e-9) {
      lift_off_measured = true;
      const Eigen::VectorXd& x = state_port.EvalVector(plant_context);
      const double mass = nominal.TotalMass();
      const Eigen::Matrix<double, 6, 1> sim = momentum(x.head(nominal.nq), x.tail(nominal.nv));
      const Eigen::Matrix<double, 6, 1> planned =
          momentum(plan.q.col(lift_off_knot), plan.v.col(lift_off_knot));
      out.lift_off_time_s = t;
      out.lift_off_com_velocity_error_m_s = (sim.head<3>() - planned.head<3>()).norm() / mass;
      out.lift_off_angular_momentum_error_nms = (sim.tail<3>() - planned.tail<3>()).norm();
      out.lift_off_plan_angular_momentum_nms = planned.tail<3>().norm();
    }
    if (t >= next_contact_check) {
      next_contact_check = t + options.log_period - 1e-9;
      if (body_contact_port.EvalVector(plant_context)[0] > 0.5) out.body_contact = true;
    }
    if (out.touchdown_time_s < 0.0 && mode_port.EvalVector(detector_context)[0] > 0.5) {
      out.touchdown_time_s = t;
    }
    if (out.touchdown_time_s >= 0.0) {
      const Eigen::VectorXd& x = state_port.EvalVector(plant_context);
      const Eigen::Matrix3d rotation = math::QuaternionToRotation(x.segment<4>(3));
      out.max_tilt_after_landing_deg = std::max(out.max_tilt_after_landing_deg, TiltDeg(rotation));
      if (t >= out.touchdown_time_s + options.settle_time) return MonitorResult::Stop("settled");
    } else if (t >= give_up) {
      return MonitorResult::Stop("no touchdown");
    }
    return MonitorResult::Continue();
  });
  const auto start = std::chrono::steady_clock::now();
  simulator.AdvanceTo(horizon + 0.5);
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.simulated_time_s = root.get_time();
  out.realtime_factor = out.wall_time_s > 0.0 ? out.simulated_time_s / out.wall_time_s : 0.0;

  // The landing, judged at the end of the run.
  const Eigen::VectorXd x = state_port.EvalVector(plant_context);
  const int nq = static_cast<int>(p.plant->model().nq);
  const Eigen::VectorXd q = x.head(nq);
  multibody::Data data(p.plant->model());
  const Eigen::Vector3d com = multibody::CenterOfMass(p.plant->model(), data, q);
  const Eigen::Matrix3d rotation = math::QuaternionToRotation(q.segment<4>(3));
  out.final_position_error_m = (com - task.target_position).norm();
  out.final_yaw_error_deg = std::abs(math::WrapToPi(math::Heading(rotation) - setpoint.yaw)) * kDeg;
  out.final_tilt_deg = TiltDeg(rotation);

  JumpSimulationResult result;
  if (!options.log) {
    result.outcome = Judge(out, options);
    return result;
  }
  result.logs.state = m.Log(m.log_state);
  result.logs.q_des = m.Log(m.log_q_des);
  result.logs.v_des = m.Log(m.log_v_des);
  result.logs.tau_des = m.Log(m.log_tau_des);
  result.logs.tau = m.Log(m.log_tau);
  result.logs.contact_forces = m.Log(m.log_forces);
  result.logs.mode = m.Log(m.log_mode);
  result.logs.contact = m.Log(m.log_contact);
  // The torque log holds what the plant applies: the command saturated at the effort limits as the
  // plant saturates it (the command itself can exceed them at an impact).
  if (options.pipeline.plant.effort_limits) {
    const Eigen::VectorXd limit = p.plant->model().effort_limit.tail(p.plant->model().nv - 6);
    VectorLog applied(result.logs.tau.size());
    applied.Reserve(result.logs.tau.num_samples());
    for (int i = 0; i < result.logs.tau.num_samples(); ++i) {
      out.max_commanded_torque_nm =
          std::max(out.max_commanded_torque_nm, result.logs.tau.value(i).cwiseAbs().maxCoeff());
      applied.Append(result.logs.tau.time(i),
                     result.logs.tau.value(i).cwiseMax(-limit).cwiseMin(limit));
    }
    result.logs.tau = std::move(applied);
  }
  if (result.logs.tau.num_samples() > 0) {
    out.max_torque_nm = result.logs.tau.values().cwiseAbs().maxCoeff();
  }

  result.outcome = Judge(out, options);
  return result;
}

JumpSimulationResult SimulateJump(const opt::JumpTask& task, const opt::SrbPlan& srb_plan,
                                  const opt::JointPlan& joint_plan,
                                  const JumpSimulationOptions& options, JumpPipelineBlocks blocks) {
  if (joint_plan.num_knots() < 2) {
    throw std::invalid_argument("SimulateJump: task '" + task.name + "': the joint plan is empty");
  }
  if (!joint_plan.ok()) {
    throw std::invalid_argument("SimulateJump: task '" + task.name +
                                "': the joint plan failed: " + joint_plan.report.failure);
  }
  blocks.srb_planner = std::make_unique<ConstantValueSource<opt::SrbPlan>>(srb_plan, "srb_plan");
  blocks.full_body_planner =
      std::make_unique<ConstantValueSource<opt::JointPlan>>(joint_plan, "joint_plan");
  JumpSimulation simulation(task, options, std::move(blocks));
  return simulation.Run();
}

}  // namespace caper
