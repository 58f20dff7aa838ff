#include "models/multibody/configuration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "models/multibody/spatial_vector.h"

namespace caper::multibody {
namespace {

void CheckSize(const Eigen::VectorXd& x, int expected, const char* function, const char* name) {
  if (x.size() != expected) {
    throw std::invalid_argument(std::string(function) + ": " + name + " has " +
                                std::to_string(x.size()) + " entries, expected " +
                                std::to_string(expected));
  }
}

// Coefficients of the SE(3) left Jacobian V = 1 + b [w] + c [w]^2 with small-angle series.
void VCoefficients(double theta, double& b, double& c) {
  const double t2 = theta * theta;
  if (theta < 1e-4) {
    b = 0.5 - t2 / 24.0;
    c = 1.0 / 6.0 - t2 / 120.0;
  } else {
    b = (1.0 - std::cos(theta)) / t2;
    c = (theta - std::sin(theta)) / (t2 * theta);
  }
}

Eigen::Quaterniond QuaternionAt(const Eigen::VectorXd& q, int index) {
  return Eigen::Quaterniond(q[index + 6], q[index + 3], q[index + 4], q[index + 5]);
}

}  // namespace

void Se3Exp(const Eigen::Matrix<double, 6, 1>& twist, Eigen::Matrix3d& rotation,
            Eigen::Vector3d& translation) {
  const Eigen::Vector3d w = twist.tail<3>();
  const double theta = w.norm();
  const Eigen::Matrix3d s = Skew<double>(w);
  double b, c;
  VCoefficients(theta, b, c);
  double a;  // sin(theta)/theta
  if (theta < 1e-4) {
    a = 1.0 - theta * theta / 6.0;
  } else {
    a = std::sin(theta) / theta;
  }
  rotation = Eigen::Matrix3d::Identity() + a * s + b * s * s;
  translation = (Eigen::Matrix3d::Identity() + b * s + c * s * s) * twist.head<3>();
}

Eigen::Matrix<double, 6, 1> Se3Log(const Eigen::Matrix3d& rotation,
                                   const Eigen::Vector3d& translation) {
  const Eigen::AngleAxisd angle_axis(rotation);
  const double theta = angle_axis.angle();
  const Eigen::Vector3d w = angle_axis.axis() * theta;
  const Eigen::Matrix3d s = Skew<double>(w);
  // V^-1 = 1 - [w]/2 + k [w]^2, k = (1 - theta sin / (2 (1 - cos))) / theta^2.
  double k;
  if (theta < 1e-4) {
    k = 1.0 / 12.0 + theta * theta / 720.0;
  } else {
    k = (1.0 - theta * std::sin(theta) / (2.0 * (1.0 - std::cos(theta)))) / (theta * theta);
  }
  Eigen::Matrix<double, 6, 1> twist;
  twist.head<3>() = (Eigen::Matrix3d::Identity() - 0.5 * s + k * s * s) * translation;
  twist.tail<3>() = w;
  return twist;
}

Eigen::VectorXd Neutral(const Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  for (int i = 1; i < model.njoints; ++i) {
    const int iq = model.idx_q[i];
    if (model.joint_type[i] == JointType::kFree) {
      q[iq + 6] = 1.0;
    } else {
      q[iq] = std::clamp(0.0, model.lower_position_limit[iq], model.upper_position_limit[iq]);
    }
  }
  return q;
}

Eigen::VectorXd Integrate(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                          double dt) {
  CheckSize(q, model.nq, "Integrate", "q");
  CheckSize(v, model.nv, "Integrate", "v");
  Eigen::VectorXd out = q;
  for (int i = 1; i < model.njoints; ++i) {
    const int iq = model.idx_q[i], iv = model.idx_v[i];
    if (model.joint_type[i] == JointType::kFree) {
      const Eigen::Quaterniond quat = QuaternionAt(q, iq).normalized();
      Eigen::Matrix3d dr;
      Eigen::Vector3d dp;
      Se3Exp(v.segment<6>(iv) * dt, dr, dp);
      const Eigen::Matrix3d r = quat.toRotationMatrix();
      out.segment<3>(iq) = q.segment<3>(iq) + r * dp;
      Eigen::Quaterniond result = quat * Eigen::Quaterniond(dr);
      result.normalize();
      if (result.dot(quat) < 0) result.coeffs() *= -1.0;  // stay in q's hemisphere
      out.segment<4>(iq + 3) = result.coeffs();
    } else {
      out[iq] = q[iq] + v[iv] * dt;
    }
  }
  return out;
}

Eigen::VectorXd Difference(const Model& model, const Eigen::VectorXd& q0,
                           const Eigen::VectorXd& q1) {
  CheckSize(q0, model.nq, "Difference", "q0");
  CheckSize(q1, model.nq, "Difference", "q1");
  Eigen::VectorXd v(model.nv);
  for (int i = 1; i < model.njoints; ++i) {
    const int iq = model.idx_q[i], iv = model.idx_v[i];
    if (model.joint_type[i] == JointType::kFree) {
      const Eigen::Matrix3d r0 = QuaternionAt(q0, iq).normalized().toRotationMatrix();
      const Eigen::Matrix3d r1 = QuaternionAt(q1, iq).normalized().toRotationMatrix();
      const Eigen::Matrix3d dr = r0.transpose() * r1;
      const Eigen::Vector3d dp = r0.transpose() * (q1.segment<3>(iq) - q0.segment<3>(iq));
      v.segment<6>(iv) = Se3Log(dr, dp);
    } else {
      v[iv] = q1[iq] - q0[iq];
    }
  }
  return v;
}

Eigen::VectorXd RandomConfiguration(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd q(model.nq);
  for (int i = 1; i < model.njoints; ++i) {
    const int iq = model.idx_q[i];
    if (model.joint_type[i] == JointType::kFree) {
      for (int k = 0; k < 3; ++k) q[iq + k] = unit(rng);
      Eigen::Vector4d quat;
      for (int k = 0; k < 4; ++k) quat[k] = normal(rng);
      q.segment<4>(iq + 3) = quat.normalized();
    } else {
      double lo = model.lower_position_limit[iq], hi = model.upper_position_limit[iq];
      if (!std::isfinite(lo)) lo = -M_PI;
      if (!std::isfinite(hi)) hi = M_PI;
      q[iq] = lo + (hi - lo) * 0.5 * (unit(rng) + 1.0);
    }
  }
  return q;
}

void NormalizeConfiguration(const Model& model, Eigen::VectorXd& q) {
  CheckSize(q, model.nq, "NormalizeConfiguration", "q");
  for (int i = 1; i < model.njoints; ++i) {
    if (model.joint_type[i] == JointType::kFree) q.segment<4>(model.idx_q[i] + 3).normalize();
  }
}

}  // namespace caper::multibody
