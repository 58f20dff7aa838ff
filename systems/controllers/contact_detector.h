#pragma once

#include "framework/core/leaf_system.h"

namespace caper {

/// Decides when the landing controller takes over (§III): at the first tick at which any foot's
/// normal force is at least `threshold` and t ≥ T_posing, `mode` switches from 0 (jumping) to 1
/// (landing) and stays there. It also says which feet are in contact (normal force ≥ threshold).
/// Both are discrete state updated every `period`, read from the inputs before the tick.
/// With `latch_landing_contacts`, a foot found in contact in landing mode stays in contact (the
/// paper keeps a swing leg at its posture only until it touches down): without it a lightly
/// loaded foot dropped below the threshold, became a swing leg again and the robot rocked from
/// one side pair to the other after a lateral jump (measured).
///
/// Ports: inputs `contact_forces` (vector, 3·num_feet, world frame; the normal force is the z
/// component), `posing_time` (vector, 1); outputs `mode` (vector, 1), `contact` (vector,
/// num_feet, 1 or 0).
class ContactDetector final : public LeafSystem {
 public:
  ContactDetector(int num_feet, double threshold, double period = 1e-3,
                  bool latch_landing_contacts = false);

 private:
  void Update(const Context& context, DiscreteValues* next) const;
  int num_feet_;
  double threshold_;
  bool latch_landing_contacts_;
};

}  // namespace caper
