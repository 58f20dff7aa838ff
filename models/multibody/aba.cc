#include "models/multibody/aba.h"

namespace caper::multibody {

template const Eigen::VectorXd& Aba<double>(const Model&, Data&, const Eigen::VectorXd&,
                                            const Eigen::VectorXd&, const Eigen::VectorXd&);
template const Eigen::VectorXd& Aba<double>(const Model&, Data&, const Eigen::VectorXd&,
                                            const Eigen::VectorXd&, const Eigen::VectorXd&,
                                            const std::vector<Vector6<double>>&);
template const Eigen::VectorXd& AbaFromKinematics<double>(const Model&, Data&,
                                                          const Eigen::VectorXd&,
                                                          const Eigen::VectorXd&,
                                                          const std::vector<Vector6<double>>&);

}  // namespace caper::multibody
