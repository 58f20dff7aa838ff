#include "systems/pipeline/jump_pipeline.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "framework/math/so3.h"
#include "models/a1/a1_model.h"
#include "optimization/jump_task/task_terrain.h"
#include "systems/planners/srb_planner.h"
#include "systems/plant/a1_plant.h"

namespace caper {

LandingSetpoint TaskLandingSetpoint(const opt::JumpTask& task, double standing_height) {
  const Eigen::Matrix3d start = math::Exp(task.start_rotation_vector);
  const Eigen::Matrix3d target = start * math::Exp(task.target_rotation_vector);
  LandingSetpoint setpoint;
  setpoint.x = task.target_position.x();
  setpoint.y = task.target_position.y();
  setpoint.yaw = math::Heading(target);
  setpoint.height = opt::TaskTerrain(task).HeightAt(setpoint.x, setpoint.y) + standing_height;
  return setpoint;
}

JumpPipeline AddJumpPipeline(DiagramBuilder* builder, const opt::JumpTask& task,
                             JumpPipelineBlocks blocks, const JumpPipelineOptions& options) {
  JumpPipeline p;
  const multibody::Model& model = options.model ? *options.model : a1::A1Model();
  const std::vector<std::string>& feet = options.full_body.foot_frames;

  // The plant, with the actuation and sensing blocks around it when given.
  if (!blocks.plant) blocks.plant = MakeA1Plant(opt::TaskTerrain(task), options.plant);
  p.plant = builder->AddNamedSystem("plant", std::move(blocks.plant));
  if (blocks.actuation) {
    p.actuation = builder->AddNamedSystem("actuation", std::move(blocks.actuation));
    builder->Connect(p.actuation->GetOutputPort("y"), p.plant->GetInputPort("tau"));
  }
  p.sensed_state = &p.plant->GetOutputPort("state");
  if (blocks.sensing) {
    p.sensing = builder->AddNamedSystem("sensing", std::move(blocks.sensing));
    builder->Connect(p.plant->GetOutputPort("state"), p.sensing->GetInputPort("u"));
    p.sensed_state = &p.sensing->GetOutputPort("y");
  }
  const OutputPort& state = *p.sensed_state;

  // The planners.
  if (!blocks.srb_planner) {
    blocks.srb_planner = std::make_unique<SrbPlanner>(task, options.srb, options.plan_cache);
  }
  if (!blocks.full_body_planner) {
    blocks.full_body_planner =
        std::make_unique<FullBodyPlanner>(model, task, options.full_body, options.plan_cache);
  }
  p.srb_planner = builder->AddNamedSystem("srb_planner", std::move(blocks.srb_planner));
  p.full_body_planner =
      builder->AddNamedSystem("full_body_planner", std::move(blocks.full_body_planner));
  if (p.full_body_planner->HasInputPort("srb_plan")) {
    builder->Connect(p.srb_planner->GetOutputPort("srb_plan"),
                     p.full_body_planner->GetInputPort("srb_plan"));
  }

  // The jumping controller: interpolation, Cartesian PD, joint PD.
  const int num_joints = static_cast<int>(model.nv) - 6;
  const int num_feet = static_cast<int>(feet.size());
  p.interpolator = builder->AddNamedSystem(
      "interpolator",
      std::make_unique<TrajectoryInterpolator>(num_joints, num_feet, options.interpolator_period));
  p.cartesian_pd = builder->AddNamedSystem(
      "cartesian_pd",
      std::make_unique<CartesianPdController>(model, feet, options.cartesian_kp,
                                              options.cartesian_kd, options.cartesian_pd_period));
  p.joint_pd = builder->AddNamedSystem(
      "joint_pd",
      std::make_unique<JointPdController>(JointStateLayout::FloatingBase(num_joints),
                                          Eigen::VectorXd::Constant(num_joints, options.joint_kp),
                                          Eigen::VectorXd::Constant(num_joints, options.joint_kd),
                                          options.joint_pd_period));
  builder->Connect(p.full_body_planner->GetOutputPort("joint_plan"),
                   p.interpolator->GetInputPort("joint_plan"));
  // The posture references: the plan's, or corrected for the predicted touchdown.
  const OutputPort* q_des = &p.interpolator->GetOutputPort("q_des");
  const OutputPort* foot_pos_des = &p.interpolator->GetOutputPort("foot_pos_des");
  if (options.predict_landing_posture) {
    p.landing_posture = builder->AddNamedSystem(
        "landing_posture", std::make_unique<PredictedLandingPosture>(
                               model, feet, options.landing_posture, options.interpolator_period));
    builder->Connect(p.full_body_planner->GetOutputPort("joint_plan"),
                     p.landing_posture->GetInputPort("joint_plan"));
    builder->Connect(state, p.landing_posture->GetInputPort("state"));
    builder->Connect(*q_des, p.landing_posture->GetInputPort("q_des"));
    builder->Connect(*foot_pos_des, p.landing_posture->GetInputPort("foot_pos_des"));
    q_des = &p.landing_posture->GetOutputPort("q_des");
    foot_pos_des = &p.landing_posture->GetOutputPort("foot_pos_des");
  }
  builder->Connect(*foot_pos_des, p.cartesian_pd->GetInputPort("foot_pos_des"));
  for (const char* port : {"foot_vel_des", "tau_des"}) {
    builder->Connect(p.interpolator->GetOutputPort(port), p.cartesian_pd->GetInputPort(port));
  }
  builder->Connect(state, p.cartesian_pd->GetInputPort("state"));
  builder->Connect(p.cartesian_pd->GetOutputPort("tau_ff"), p.joint_pd->GetInputPort("tau_ff"));
  builder->Connect(*q_des, p.joint_pd->GetInputPort("q_des"));
  builder->Connect(p.interpolator->GetOutputPort("v_des"), p.joint_pd->GetInputPort("v_des"));
  builder->Connect(state, p.joint_pd->GetInputPort("state"));

  // The contact detector and the landing controller.
  p.detector = builder->AddNamedSystem(
      "detector", std::make_unique<ContactDetector>(num_feet, options.contact_threshold,
                                                    options.detector_period,
                                                    /*latch_landing_contacts=*/true));
  builder->Connect(p.plant->GetOutputPort("contact_forces"),
                   p.detector->GetInputPort("contact_forces"));
  builder->Connect(p.interpolator->GetOutputPort("posing_time"),
                   p.detector->GetInputPort("posing_time"));
  if (!blocks.landing_controller) {
    LandingQpParameters landing = options.landing;
    landing.setpoint = TaskLandingSetpoint(task, options.landing.setpoint.height);
    blocks.landing_controller =
        std::make_unique<LandingQpController>(model, feet, landing, options.landing_period);
  }
  p.landing_controller =
      builder->AddNamedSystem("landing_controller", std::move(blocks.landing_controller));
  builder->Connect(state, p.landing_controller->GetInputPort("state"));
  builder->Connect(p.detector->GetOutputPort("contact"),
                   p.landing_controller->GetInputPort("contact"));
  builder->Connect(*q_des, p.landing_controller->GetInputPort("q_des"));
  if (p.landing_posture) {
    builder->Connect(p.detector->GetOutputPort("contact"),
                     p.landing_posture->GetInputPort("contact"));
  }

  // The switch: mode 0 jumping (joint PD), 1 landing.
  p.controller_switch = builder->AddNamedSystem(
      "controller_switch",
      std::make_unique<PortSwitch>(num_joints, std::vector<std::string>{"jumping", "landing"}));
  builder->Connect(p.joint_pd->GetOutputPort("tau"), p.controller_switch->GetInputPort("jumping"));
  builder->Connect(p.landing_controller->GetOutputPort("tau"),
                   p.controller_switch->GetInputPort("landing"));
  builder->Connect(p.detector->GetOutputPort("mode"), p.controller_switch->get_mode_input_port());
  builder->Connect(p.controller_switch->GetOutputPort("y"),
                   p.actuation ? p.actuation->GetInputPort("u") : p.plant->GetInputPort("tau"));
  return p;
}

void SetJumpInitialState(const Diagram& diagram, const JumpPipeline& pipeline, Context* root,
                         const Eigen::Isometry3d& offset) {
  const Context& planner_context = diagram.GetSubsystemContext(*pipeline.full_body_planner, *root);
  const opt::JointPlan& plan =
      pipeline.full_body_planner->GetOutputPort("joint_plan").Eval<opt::JointPlan>(planner_context);
  if (plan.num_knots() == 0) {
    throw std::invalid_argument("SetJumpInitialState: the joint plan of '" +
                                pipeline.full_body_planner->get_name() + "' is empty");
  }
  Eigen::VectorXd q = plan.q.col(0);
  q.head<3>() += offset.translation();
  const Eigen::Matrix3d rotation = offset.linear() * math::QuaternionToRotation(q.segment<4>(3));
  q.segment<4>(3) = math::RotationToQuaternion(rotation);
  Context& plant_context = diagram.GetMutableSubsystemContext(*pipeline.plant, root);
  pipeline.plant->SetDefaultState(&plant_context, q, Eigen::VectorXd::Zero(plan.v.rows()));
}

}  // namespace caper
