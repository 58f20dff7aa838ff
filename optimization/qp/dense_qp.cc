#include "optimization/qp/dense_qp.h"

#include "optimization/nlp/infinity.h"

namespace caper::opt {

void DenseQp::Resize(int n, int num_eq, int num_in) {
  hessian.setZero(n, n);
  gradient.setZero(n);
  equality_matrix.setZero(num_eq, n);
  equality_rhs.setZero(num_eq);
  inequality_matrix.setZero(num_in, n);
  inequality_rhs.setZero(num_in);
  lower.setConstant(n, -kInf);
  upper.setConstant(n, kInf);
}

}  // namespace caper::opt
