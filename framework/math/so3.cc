#include "framework/math/so3.h"

#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

namespace caper::math {

Matrix3<double> ProjectToRotation(const Matrix3<double>& M) {
  if (!M.allFinite()) {
    throw std::invalid_argument("ProjectToRotation: M has a non-finite entry");
  }
  const Eigen::JacobiSVD<Matrix3<double>> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Matrix3<double>& U = svd.matrixU();
  const Matrix3<double>& V = svd.matrixV();
  // Flipping the direction of the smallest singular value keeps det = +1 at the least cost.
  Eigen::Vector3d signs(1.0, 1.0, (U * V.transpose()).determinant() < 0.0 ? -1.0 : 1.0);
  return U * signs.asDiagonal() * V.transpose();
}

double OrthogonalityError(const Matrix3<double>& M) {
  const Matrix3<double> E = M.transpose() * M - Matrix3<double>::Identity();
  const Eigen::SelfAdjointEigenSolver<Matrix3<double>> eig(E, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace caper::math
