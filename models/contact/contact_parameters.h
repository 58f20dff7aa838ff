#pragma once

namespace caper::contact {

// Parameters of the compliant contact law of models/contact/contact_law.h. The defaults suit the
// A1's 0.02 m rubber feet on hard ground:
// - stiffness k = 5e5 N/m^1.5: a 12.45 kg robot on 4 feet (W = 30.5 N per foot) sinks
//   δ0 = (W/k)^(2/3) ≈ 1.55 mm.
// - dissipation d = 5 s/m: at δ0 the contact has linearized stiffness k_lin = 1.5·k·δ0^(1/2)
//   ≈ 2.95e4 N/m and damping c = k·δ0^(3/2)·d = W·d ≈ 153 N·s/m; critical damping for the lower
//   leg's 0.226 kg (calf + foot) is 2·sqrt(k_lin·m) ≈ 163 N·s/m, so ζ ≈ 0.94. For the 3 kg of body
//   a foot carries, ζ ≈ 0.26.
// - friction μ = 0.6 (the paper's friction-cone value).
// - slip velocity v_ε = 0.01 m/s: below it friction acts as a viscous damper μ·f_n/v_ε
//   (≈ 1.8e3 N·s/m per standing foot); smaller values creep less but make the contact stiffer
//   for the integrator. See CreepSpeed for the creep this allows.
struct ContactParameters {
  double stiffness = 5.0e5;           // k, N/m^1.5
  double dissipation = 5.0;           // d, s/m
  double friction_coefficient = 0.6;  // μ, dimensionless
  double slip_velocity = 0.01;        // v_ε, m/s

  // Throws std::invalid_argument unless stiffness, friction_coefficient and slip_velocity are
  // positive and dissipation is non-negative (all finite).
  void Validate() const;
};

}  // namespace caper::contact
