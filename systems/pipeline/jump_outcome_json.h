#pragma once

#include <nlohmann/json.hpp>

#include "systems/pipeline/jump_simulation.h"

namespace caper {

/// A closed-loop outcome as JSON (the `simulation` section of a run's summary.json, and the
/// closed-loop column of the ablation tables): every field of JumpOutcome under its own name.
inline nlohmann::ordered_json JumpOutcomeToJson(const JumpOutcome& o) {
  nlohmann::ordered_json j;
  j["success"] = o.success;
  j["failure"] = o.failure;
  j["failure_reason"] = o.failure_reason;
  j["touchdown_time_s"] = o.touchdown_time_s;
  j["final_position_error_m"] = o.final_position_error_m;
  j["final_yaw_error_deg"] = o.final_yaw_error_deg;
  j["final_tilt_deg"] = o.final_tilt_deg;
  j["max_tilt_after_landing_deg"] = o.max_tilt_after_landing_deg;
  j["body_contact"] = o.body_contact;
  j["max_torque_nm"] = o.max_torque_nm;
  j["max_commanded_torque_nm"] = o.max_commanded_torque_nm;
  j["simulated_time_s"] = o.simulated_time_s;
  j["realtime_factor"] = o.realtime_factor;
  j["lift_off"] = {{"time_s", o.lift_off_time_s},
                   {"com_velocity_error_m_s", o.lift_off_com_velocity_error_m_s},
                   {"angular_momentum_error_nms", o.lift_off_angular_momentum_error_nms},
                   {"plan_angular_momentum_nms", o.lift_off_plan_angular_momentum_nms}};
  return j;
}

}  // namespace caper
