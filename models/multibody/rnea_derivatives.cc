#include "models/multibody/rnea_derivatives.h"

namespace caper::multibody {

template void ComputeRneaDerivativesAnalytic<double>(const Model&, RneaDerivativeWorkspace<double>&,
                                                     const Eigen::VectorXd&, const Eigen::VectorXd&,
                                                     const Eigen::VectorXd&, Eigen::MatrixXd&,
                                                     Eigen::MatrixXd&);

}  // namespace caper::multibody
