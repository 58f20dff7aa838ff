// What the A1's legs can absorb at touchdown, against what a landing at a given speed needs
// (the double backflip off 2 m meets the ground at about 6.5 m/s; benchmarks/RESULTS.md, "The
// double backflip's landing").
//
// Model: the A1 of data/robots/a1/a1.urdf with its base fixed; one leg in the family of poses with
// the foot under the thigh joint (hip 0, thigh α, calf −2α: thigh and calf are both 0.2 m long),
// which is how a leg compresses under a vertical landing. Along that family, from the leg's foot
// Jacobian J (world-aligned, linear rows):
//   - the largest vertical ground force within the torque limits: F_max(h) = τ_max / max_i |J_zi|
//     (τ = Jᵀ F for a vertical F);
//   - the fastest compression within the speed limits: |ż| = |J_z,thigh − 2 J_z,calf| · α̇_max with
//     α̇_max = q̇_max / 2 (the calf turns twice as fast as the thigh).
// A landing at speed v with four legs over the stroke [h_low, h_high] needs
// ½ m v² + m g (h_high − h_low) ≤ 4 ∫ F_max dh (energy), and v ≤ the compression speed the joints
// allow at touchdown (otherwise the legs are driven faster than the motors turn).
//
// Usage: landing_capacity [v_impact m/s ...]   (default: 2 3 4 5 6 6.5)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "benchmarks/guarded_main.h"
#include "models/a1/a1_parameters.h"
#include "models/multibody/data.h"
#include "models/multibody/jacobian.h"
#include "models/multibody/kinematics.h"
#include "models/multibody/urdf_parser.h"

namespace {

using caper::a1::A1Parameters;
namespace mb = caper::multibody;

struct LegPoint {
  double alpha = 0.0;        // thigh angle (rad); calf = −2α
  double height = 0.0;       // thigh joint above the ground contact (m)
  double foot_offset = 0.0;  // |x| of the foot from the thigh joint (m): ~0 for this family
  double max_force = 0.0;    // N, vertical, within |τ| ≤ τ_max
  double max_speed = 0.0;    // m/s, vertical compression within |q̇| ≤ q̇_max
};

std::vector<LegPoint> Sweep(const mb::Model& model, const A1Parameters& a1) {
  mb::Data data(model);
  const int foot = model.FrameIndex("FR_foot");
  const int thigh_joint = model.JointIndex("FR_thigh_joint");
  const int calf_joint = model.JointIndex("FR_calf_joint");
  const int thigh = model.idx_v[thigh_joint], calf = model.idx_v[calf_joint];
  mb::Matrix6X<double> jacobian;
  std::vector<LegPoint> points;
  for (double alpha = 0.46; alpha <= 1.348; alpha += 0.002) {  // calf within its limits
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
    q[model.idx_q[thigh_joint]] = alpha;
    q[model.idx_q[calf_joint]] = -2.0 * alpha;
    mb::ForwardKinematics(model, data, q);
    mb::FrameJacobian(model, data, foot, mb::ReferenceFrame::kLocalWorldAligned, jacobian);
    const Eigen::Vector3d p_foot = data.oMf[foot].translation();
    const Eigen::Vector3d p_hip = data.oMi[thigh_joint].translation();
    LegPoint point;
    point.alpha = alpha;
    point.height = p_hip.z() - p_foot.z() + a1.foot_radius;
    point.foot_offset = std::abs(p_foot.x() - p_hip.x());
    double worst = 0.0;
    for (int i = 0; i < model.nv; ++i) worst = std::max(worst, std::abs(jacobian(2, i)));
    point.max_force = a1.max_joint_torque / worst;
    point.max_speed =
        std::abs(jacobian(2, thigh) - 2.0 * jacobian(2, calf)) * 0.5 * a1.max_joint_speed;
    points.push_back(point);
  }
  return points;
}

}  // namespace

int Run(int argc, char** argv) {
  std::vector<double> speeds;
  for (int i = 1; i < argc; ++i) {
    char* end = nullptr;
    const double v = std::strtod(argv[i], &end);
    if (end == argv[i] || *end != '\0' || !(v > 0.0)) {
      std::fprintf(stderr, "landing_capacity: impact speed '%s' is not a positive number\n",
                   argv[i]);
      return 2;
    }
    speeds.push_back(v);
  }
  if (speeds.empty()) speeds = {2.0, 3.0, 4.0, 5.0, 6.0, 6.5};

  const A1Parameters a1;
  mb::UrdfOptions urdf;
  urdf.floating_base = false;
  const mb::Model model = mb::ModelFromUrdfFile(caper::a1::A1UrdfPath(), urdf);
  // The whole robot lands (the fixed-base model leaves the trunk out of its mass).
  const double mass = a1.total_mass, g = 9.81;
  const std::vector<LegPoint> points = Sweep(model, a1);  // height falls as α grows

  std::printf(
      "A1 leg, foot under the thigh joint (hip 0, thigh a, calf -2a), torque <= %.1f N m, "
      "speed <= %.1f rad/s, total mass %.3f kg\n",
      a1.max_joint_torque, a1.max_joint_speed, mass);
  std::printf("%8s %8s %10s %12s %14s\n", "thigh", "h (m)", "|x_foot|", "F_max (N)",
              "max |z'| (m/s)");
  for (size_t i = 0; i < points.size(); i += 40) {
    const LegPoint& p = points[i];
    std::printf("%8.3f %8.3f %10.4f %12.1f %14.2f\n", p.alpha, p.height, p.foot_offset, p.max_force,
                p.max_speed);
  }

  // Strokes from a touchdown height down to the crouch (the deepest pose the plans use).
  const double h_crouch = [&] {
    double best = 0.0, distance = 1e9;
    for (const LegPoint& p : points) {
      if (std::abs(p.alpha - a1.crouch_leg_pose[1]) < distance) {
        distance = std::abs(p.alpha - a1.crouch_leg_pose[1]);
        best = p.height;
      }
    }
    return best;
  }();
  // The deepest the leg goes: the calf at its limit (the last pose of the sweep).
  const double h_limit = points.back().height;
  std::printf("\nstrokes end at the crouch pose (h = %.3f m) or at the calf limit (h = %.3f m)\n",
              h_crouch, h_limit);
  std::printf("%9s %9s %9s %11s %12s %12s %13s %15s\n", "v (m/s)", "h_td (m)", "h_end (m)",
              "needed (J)", "4 legs (J)", "stroke (m)", "needed s (m)", "|z'| at td");
  for (const double v : speeds) {
    for (const double h_touchdown : {points.front().height, 0.30}) {
      for (const double h_end : {h_crouch, h_limit}) {
        // Capacity from touchdown down to h_end, and the stroke at which it would suffice.
        double work = 0.0, needed_stroke = -1.0, speed_at_touchdown = 0.0;
        for (size_t i = 1; i < points.size(); ++i) {
          const LegPoint& a = points[i - 1];
          const LegPoint& b = points[i];
          if (a.height > h_touchdown) continue;
          if (speed_at_touchdown == 0.0) speed_at_touchdown = a.max_speed;
          if (b.height < h_end - 1e-9) break;
          work += 4.0 * 0.5 * (a.max_force + b.max_force) * (a.height - b.height);
          const double stroke = h_touchdown - b.height;
          if (needed_stroke < 0.0 && work >= 0.5 * mass * v * v + mass * g * stroke) {
            needed_stroke = stroke;
          }
        }
        const double stroke = h_touchdown - h_end;
        const double needed = 0.5 * mass * v * v + mass * g * stroke;
        char within[32];
        if (needed_stroke >= 0.0) {
          std::snprintf(within, sizeof(within), "%.3f", needed_stroke);
        } else {
          std::snprintf(within, sizeof(within), "> stroke");
        }
        std::printf("%9.2f %9.3f %9.3f %11.1f %12.1f %12.3f %13s %15.2f\n", v, h_touchdown, h_end,
                    needed, work, stroke, within, speed_at_touchdown);
      }
    }
  }
  return 0;
}

int main(int argc, char** argv) {
  return caper::bench::GuardedMain("landing_capacity", Run, argc, argv);
}
