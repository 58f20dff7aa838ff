#include "models/multibody/data.h"

namespace caper::multibody {

template class DataTpl<double>;

}  // namespace caper::multibody
