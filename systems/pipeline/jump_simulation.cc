#include "systems/pipeline/jump_simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "framework/math/so3.h"
#include "framework/primitives/constant_value_source.h"
#include "framework/primitives/vector_log_sink.h"
#include "framework/simulator/simulator.h"
#include "models/multibody/center_of_mass.h"

namespace caper {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

double TiltDeg(const Eigen::Matrix3d& rotation) { return math::Tilt(rotation) * kDeg; }

double WrapAngle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

JumpSimulationResult SimulateJump(const opt::JumpTask& task, const opt::SrbPlan& srb_plan,
                                  const opt::JointPlan& joint_plan,
                                  const JumpSimulationOptions& options, JumpPipelineBlocks blocks) {
  if (joint_plan.num_knots() < 2) {
    throw std::invalid_argument("SimulateJump: task '" + task.name + "': the joint plan is empty");
  }
  DiagramBuilder builder("jump_" + task.name);
  blocks.srb_planner = std::make_unique<ConstantValueSource<opt::SrbPlan>>(srb_plan, "srb_plan");
  blocks.full_body_planner =
      std::make_unique<ConstantValueSource<opt::JointPlan>>(joint_plan, "joint_plan");
  const JumpPipeline p = AddJumpPipeline(&builder, task, std::move(blocks), options.pipeline);

  const double horizon = joint_plan.duration() + options.touchdown_wait + options.settle_time;
  const int reserve = static_cast<int>(horizon / options.log_period) + 16;
  const auto add_log = [&](const char* name, const OutputPort& port) {
    auto* sink = builder.AddNamedSystem(
        name, std::make_unique<VectorLogSink>(port.size(), options.log_period, reserve));
    builder.Connect(port, sink->get_input_port(0));
    return sink;
  };
  const int nq = static_cast<int>(p.plant->model().nq);
  VectorLogSink* log_state = add_log("log_state", p.plant->GetOutputPort("state"));
  VectorLogSink* log_q_des = add_log("log_q_des", p.interpolator->GetOutputPort("q_des"));
  VectorLogSink* log_v_des = add_log("log_v_des", p.interpolator->GetOutputPort("v_des"));
  VectorLogSink* log_tau_des = add_log("log_tau_des", p.interpolator->GetOutputPort("tau_des"));
  VectorLogSink* log_tau = add_log("log_tau", p.controller_switch->GetOutputPort("y"));
  VectorLogSink* log_forces =
      add_log("log_contact_forces", p.plant->GetOutputPort("contact_forces"));
  VectorLogSink* log_mode = add_log("log_mode", p.detector->GetOutputPort("mode"));
  VectorLogSink* log_contact = add_log("log_contact", p.detector->GetOutputPort("contact"));
  const std::unique_ptr<Diagram> diagram = builder.Build();

  Simulator simulator(*diagram);
  simulator.set_integrator(MakePlantIntegrator(options.integrator));
  Context& root = simulator.get_mutable_context();
  SetJumpInitialState(*diagram, p, &root);

  const LandingSetpoint setpoint =
      TaskLandingSetpoint(task, options.pipeline.landing.setpoint.height);
  JumpOutcome out;
  const Context& plant_context = diagram->GetSubsystemContext(*p.plant, root);
  const Context& detector_context = diagram->GetSubsystemContext(*p.detector, root);
  const OutputPort& state_port = p.plant->GetOutputPort("state");
  const OutputPort& body_contact_port = p.plant->GetOutputPort("body_contact");
  const OutputPort& mode_port = p.detector->GetOutputPort("mode");
  const double give_up = joint_plan.duration() + options.touchdown_wait;
  simulator.set_monitor([&](const Context& context) {
    const double t = context.get_time();
    if (body_contact_port.EvalVector(plant_context)[0] > 0.5) out.body_contact = true;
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
  const Eigen::VectorXd q = x.head(nq);
  multibody::Data data(p.plant->model());
  const Eigen::Vector3d com = multibody::CenterOfMass(p.plant->model(), data, q);
  const Eigen::Matrix3d rotation = math::QuaternionToRotation(q.segment<4>(3));
  out.final_position_error_m = (com - task.target_position).norm();
  out.final_yaw_error_deg = std::abs(WrapAngle(math::Heading(rotation) - setpoint.yaw)) * kDeg;
  out.final_tilt_deg = TiltDeg(rotation);

  JumpSimulationResult result;
  result.logs.state = log_state->GetLog(diagram->GetSubsystemContext(*log_state, root));
  result.logs.q_des = log_q_des->GetLog(diagram->GetSubsystemContext(*log_q_des, root));
  result.logs.v_des = log_v_des->GetLog(diagram->GetSubsystemContext(*log_v_des, root));
  result.logs.tau_des = log_tau_des->GetLog(diagram->GetSubsystemContext(*log_tau_des, root));
  result.logs.tau = log_tau->GetLog(diagram->GetSubsystemContext(*log_tau, root));
  result.logs.contact_forces = log_forces->GetLog(diagram->GetSubsystemContext(*log_forces, root));
  result.logs.mode = log_mode->GetLog(diagram->GetSubsystemContext(*log_mode, root));
  result.logs.contact = log_contact->GetLog(diagram->GetSubsystemContext(*log_contact, root));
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

  if (out.touchdown_time_s < 0.0) {
    out.failure =
        "no touchdown within " + std::to_string(options.touchdown_wait) + " s of the plan's end";
  } else if (out.body_contact) {
    out.failure = "body contact: a knee or the trunk touched the terrain";
  } else if (out.final_tilt_deg > options.max_tilt_deg) {
    out.failure = "trunk tilt " + std::to_string(out.final_tilt_deg) + " deg after landing";
  } else if (out.final_position_error_m > options.max_position_error_m) {
    out.failure = "COM " + std::to_string(out.final_position_error_m) + " m from the target";
  } else if (out.final_yaw_error_deg > options.max_yaw_error_deg) {
    out.failure = "heading " + std::to_string(out.final_yaw_error_deg) + " deg off the target";
  }
  out.success = out.failure.empty();
  result.outcome = out;
  return result;
}

}  // namespace caper
