#pragma once

#include <memory>
#include <string>
#include <vector>

#include "framework/core/leaf_system.h"
#include "models/multibody/model.h"
#include "optimization/full_body/solve_full_body.h"
#include "optimization/jump_task/jump_task.h"
#include "optimization/srb_timing/srb_plan.h"
#include "systems/planners/plan_cache.h"

namespace caper {

/// Options of the full-body planning stage: the optimization's, and the landing extension of the
/// paper's Remark 4.
struct FullBodyPlannerOptions {
  opt::FullBodyOptions full_body;
  /// Remark 4: over the pre-landing segment each foot reference is moved along the trunk's
  /// horizontal velocity at the end of the plan (the impact velocity of the optimization, in the
  /// base frame) by landing_extension_time · v, at most max_landing_extension (m), so that the
  /// legs meet the ground ahead of where the body is carrying on to. 0 turns it off.
  double landing_extension_time = 0.03;  // s
  double max_landing_extension = 0.06;   // m
  std::vector<std::string> foot_frames = {"FR_foot", "FL_foot", "RR_foot", "RL_foot"};
};

/// The full-body stage of Fig. 2 as a function: the SRB plan turned into the full-body reference,
/// problem (5) solved on `model`, then the Remark 4 extension applied to the plan. A failed solve
/// is returned as such (result.ok() false; its plan is the last iterate's).
/// Throws std::invalid_argument if the SRB plan failed or does not fit the task or model.
opt::FullBodyResult PlanFullBody(const multibody::Model& model, const opt::JumpTask& task,
                                 const opt::SrbPlan& srb_plan,
                                 const FullBodyPlannerOptions& options = {});

/// Remark 4 on a solved plan (see FullBodyPlannerOptions): from the start of the pre-landing
/// segment (posing_time) the foot references move, ramping in over half the segment, to the
/// landing posture's foot positions plus the extension, and the joint references follow by the
/// legs' inverse kinematics (multibody::SolveLegInverseKinematics: Newton on each 3-joint leg,
/// clamped to the joint limits); then the trunk answers the legs (KeepFlightMomentum), as it does
/// in flight. Does nothing if the extension is zero. Throws std::invalid_argument if the plan's
/// feet are not the model's legs.
void ApplyLandingExtension(const multibody::Model& model, const FullBodyPlannerOptions& options,
                           opt::JointPlan* plan);

/// After the joints of knots first..N of a plan in flight were edited (`unedited` the plan
/// before): each knot's joint rates become the edit's differences (q̇_k = (q_k − q_{k−1})/dt, the
/// transcription's step), and the base takes what keeps the plan's COM and centroidal momentum at
/// the knot: its velocity solves A_g(q_k) v_k = h_k (the unedited knot's), its orientation steps
/// from the previous knot's by that velocity (R_k = R_{k−1} Exp(ω_k dt)), its position puts the
/// COM back; the foot velocity references follow the joint rates. A knot with a contact force (in
/// stance) keeps its base. Moving the legs in flight moves the trunk the other way: without this
/// the edited plan's COM left gravity's parabola (opt::CheckPlanPhysics). `foot_frames`: the
/// model's foot frames in the plan's foot order. Throws std::invalid_argument if `first` is not
/// inside the plan (1..N) or the plan's joints are not the model's.
void KeepFlightMomentum(const multibody::Model& model, const std::vector<std::string>& foot_frames,
                        const opt::JointPlan& unedited, int first, opt::JointPlan* plan);

/// The second block of Fig. 2: solves the full-body trajectory optimization (§II-C, problem (5))
/// for its task, referenced and initialized from the SRB plan on its input, and offers the joint
/// plan the controllers track (samples every dt: the task's, 10 ms unless it says, or the
/// smallest of its phase_dt steps). The plan is
/// computed when first asked for and cached until the input plan or the task changes. With a
/// PlanCache the block asks it first, under JointPlanKey (plan_key.h: the model, the task, the
/// input plan's content, the options), and stores what it solved, failed or not; a plan from the
/// cache has report.from_cache set. Progress: the options' full_body.solver.iteration_callback.
///
/// Ports: input `srb_plan` (abstract opt::SrbPlan); output `joint_plan` (abstract
/// opt::JointPlan; depends on the input and the parameters).
/// Throws: std::runtime_error when the optimization fails, naming the block, the task and the
/// solver's status and iterations (a failed plan is never passed on); std::invalid_argument for a
/// plan that does not fit.
class FullBodyPlanner final : public LeafSystem {
 public:
  FullBodyPlanner(const multibody::Model& model, const opt::JumpTask& task,
                  FullBodyPlannerOptions options = {}, std::shared_ptr<PlanCache> cache = nullptr);

  const opt::JumpTask& GetTask(const Context& context) const;
  void SetTask(Context* context, const opt::JumpTask& task) const;

 private:
  void CalcPlan(const Context& context, opt::JointPlan* plan) const;
  multibody::Model model_;
  FullBodyPlannerOptions options_;
  std::shared_ptr<PlanCache> cache_;
};

}  // namespace caper
