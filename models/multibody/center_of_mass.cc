#include "models/multibody/center_of_mass.h"

namespace caper::multibody {

template const Vector3<double>& CenterOfMass<double>(const Model&, Data&, const Eigen::VectorXd&);
template const Matrix3X<double>& CenterOfMassJacobian<double>(const Model&, Data&,
                                                              const Eigen::VectorXd&);

}  // namespace caper::multibody
