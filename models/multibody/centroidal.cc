#include "models/multibody/centroidal.h"

namespace caper::multibody {

template const Vector6<double>& CentroidalMomentum<double>(const Model&, Data&,
                                                           const Eigen::VectorXd&,
                                                           const Eigen::VectorXd&);
template const Matrix6X<double>& CentroidalMomentumMatrix<double>(const Model&, Data&,
                                                                  const Eigen::VectorXd&);

}  // namespace caper::multibody
