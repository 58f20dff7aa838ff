#include "report/replay_frames.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

#include "models/multibody/data.h"
#include "models/multibody/kinematics.h"
#include "report/report_input_error.h"

namespace caper::report {
namespace mb = caper::multibody;

int RowAtOrBefore(const std::vector<double>& time, double t) {
  const auto it = std::upper_bound(time.begin(), time.end(), t);
  return it == time.begin() ? 0 : static_cast<int>(it - time.begin()) - 1;
}

Eigen::Vector3d ReplayFrames::Position(int frame, int shape) const {
  const double* p = &poses[(static_cast<std::size_t>(frame) * shapes.size() + shape) * 7];
  return {p[0], p[1], p[2]};
}

Eigen::Matrix3d ReplayFrames::Rotation(int frame, int shape) const {
  const double* p = &poses[(static_cast<std::size_t>(frame) * shapes.size() + shape) * 7];
  return Eigen::Quaterniond(p[6], p[3], p[4], p[5]).toRotationMatrix();
}

double ReplayFrames::SideOnAzimuthDeg() const {
  if (base_path.size() < 2) return -70.0;
  const Eigen::Vector3d travel = base_path.back() - base_path.front();
  if (travel.head<2>().norm() < 0.05) return -70.0;
  // Keep the camera on the -y side for travel along +-x, so forward jumps read left to right.
  double heading = std::atan2(travel.y(), travel.x()) * 180.0 / std::numbers::pi;
  if (heading > 90.0) heading -= 180.0;
  if (heading < -90.0) heading += 180.0;
  return heading - 90.0 + 20.0;
}

namespace {

std::string RoleOf(const mb::CollisionGeometry& g) {
  auto has = [&](const std::string& s, const char* part) {
    return s.find(part) != std::string::npos;
  };
  if (has(g.name, "knee")) return "knee";
  for (const char* role : {"trunk", "foot", "calf", "thigh", "hip"}) {
    if (has(g.link, role)) return role;
  }
  return "other";
}

}  // namespace

ReplayFrames ComputeReplayFrames(const mb::Model& model, const RunData& run, double rate_hz) {
  if (!(rate_hz > 0)) throw std::invalid_argument("ComputeReplayFrames: rate_hz must be > 0");
  if (!run.Motion() || run.Motion()->rows() == 0) {
    throw ReportInputError(run.PathOf("state.csv") +
                           ": missing or empty, and no joint_plan.csv (nothing to replay)");
  }
  if (!model.floating_base || model.joint_type.size() < 2 ||
      model.joint_type[1] != mb::JointType::kFree) {
    throw std::invalid_argument("ComputeReplayFrames: the model has no floating base");
  }
  const CsvTable& state = *run.Motion();
  // Where each of the run's joints sits in q.
  std::vector<int> q_index;
  for (const std::string& joint : run.joints) {
    int index = -1;
    for (const std::string& name : {joint + "_joint", joint}) {
      const auto it = std::find(model.joint_name.begin(), model.joint_name.end(), name);
      if (it != model.joint_name.end()) {
        index = model.idx_q[it - model.joint_name.begin()];
        break;
      }
    }
    if (index < 0) {
      throw ReportInputError(run.PathOf("summary.json") + ": joint '" + joint +
                             "' is not a joint of the robot model");
    }
    q_index.push_back(index);
  }

  ReplayFrames out;
  out.source = run.MotionIsPlan() ? "plan" : "simulation";
  for (const mb::CollisionGeometry& g : model.collisions) {
    ReplayShape shape;
    shape.name = g.name.empty() ? g.link : g.link + "/" + g.name;
    shape.role = RoleOf(g);
    shape.box = g.type == mb::GeometryType::kBox;
    shape.size = g.size;
    shape.radius = g.radius;
    out.shapes.push_back(shape);
  }
  for (const std::string& foot : run.feet) {
    int index = -1;
    for (std::size_t s = 0; s < model.collisions.size(); ++s) {
      const mb::CollisionGeometry& g = model.collisions[s];
      if (g.link == foot + "_foot" && g.type == mb::GeometryType::kSphere) {
        index = static_cast<int>(s);
      }
    }
    out.feet.push_back(index);
  }

  const std::vector<double>& time = state.Column("time");
  const double t0 = time.front();
  const double t1 = time.back();
  const int n = std::max(1, static_cast<int>(std::floor((t1 - t0) * rate_hz + 1e-9))) + 1;
  for (int k = 0; k < n; ++k) out.times.push_back(k + 1 == n ? t1 : t0 + k / rate_hz);

  const std::vector<std::string> base_columns{"x", "y", "z", "qx", "qy", "qz", "qw"};
  std::vector<const std::vector<double>*> base;
  for (const std::string& c : base_columns) base.push_back(&state.Column(c));
  std::vector<const std::vector<double>*> joints;
  for (const std::string& j : run.joints) joints.push_back(&state.Column(j));

  mb::Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  const int base_q = model.idx_q[1];
  out.poses.reserve(static_cast<std::size_t>(n) * out.shapes.size() * 7);
  for (double t : out.times) {
    const int row = RowAtOrBefore(time, t);
    for (int i = 0; i < 3; ++i) q[base_q + i] = (*base[i])[row];
    Eigen::Quaterniond quat((*base[6])[row], (*base[3])[row], (*base[4])[row], (*base[5])[row]);
    // A logged quaternion is only nearly unit (and all-zero in a broken log): keep FK sane.
    if (!(quat.norm() > 1e-9) || !std::isfinite(quat.norm())) quat = Eigen::Quaterniond::Identity();
    quat.normalize();
    q.segment<4>(base_q + 3) << quat.x(), quat.y(), quat.z(), quat.w();
    for (std::size_t j = 0; j < joints.size(); ++j) q[q_index[j]] = (*joints[j])[row];
    mb::ForwardKinematics(model, data, q);
    for (const mb::CollisionGeometry& g : model.collisions) {
      const mb::SE3 placement = g.body > 0 ? data.oMi[g.body] * g.placement : g.placement;
      const Eigen::Quaterniond r(placement.rotation());
      const Eigen::Vector3d& p = placement.translation();
      out.poses.insert(out.poses.end(), {p.x(), p.y(), p.z(), r.x(), r.y(), r.z(), r.w()});
    }
    out.base_path.emplace_back(q[base_q], q[base_q + 1], q[base_q + 2]);
  }

  if (run.contact_forces) {
    const std::vector<double>& ft = run.contact_forces->Column("time");
    std::vector<const std::vector<double>*> columns;
    for (const std::string& foot : run.feet) {
      for (const char* axis : {"_fx", "_fy", "_fz"}) {
        columns.push_back(&run.contact_forces->Column(foot + axis));
      }
    }
    for (double t : out.times) {
      const int row = RowAtOrBefore(ft, t);
      for (const auto* c : columns) out.forces.push_back(ft.empty() ? 0.0 : (*c)[row]);
    }
  }
  if (run.mode && run.mode->rows() > 0) {
    const std::vector<double>& mt = run.mode->Column("time");
    const std::vector<double>& mode = run.mode->Column("mode");
    for (double t : out.times) out.mode.push_back(mode[RowAtOrBefore(mt, t)]);
  }
  if (run.reference && run.reference->rows() > 0) {
    const std::vector<double>& rt = run.reference->Column("time");
    const auto& x = run.reference->Column("com_x_ref");
    const auto& y = run.reference->Column("com_y_ref");
    const auto& z = run.reference->Column("com_z_ref");
    const auto& qx = run.reference->Column("qx_ref");
    const auto& qy = run.reference->Column("qy_ref");
    const auto& qz = run.reference->Column("qz_ref");
    const auto& qw = run.reference->Column("qw_ref");
    for (double t : out.times) {
      if (t < rt.front() || t > rt.back()) continue;
      const int row = RowAtOrBefore(rt, t);
      // An all-zero reference quaternion marks a row without an SRB sample.
      if (std::abs(qx[row]) + std::abs(qy[row]) + std::abs(qz[row]) + std::abs(qw[row]) < 1e-9) {
        continue;
      }
      out.ref_path.emplace_back(x[row], y[row], z[row]);
    }
  }
  return out;
}

}  // namespace caper::report
