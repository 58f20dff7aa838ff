#include "framework/core/port_base.h"

#include "framework/core/system.h"

namespace caper {

std::string PortBase::GetFullDescription() const {
  return std::string(direction_) + " port '" + name_ + "' of system '" + system_->get_name() + "'";
}

std::string PortBase::GetDataDescription() const {
  if (is_vector()) return "vector of size " + std::to_string(size_);
  return "abstract of type " + NiceTypeName(*value_type_);
}

}  // namespace caper
