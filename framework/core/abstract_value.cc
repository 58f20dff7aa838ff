#include "framework/core/abstract_value.h"

#include <cxxabi.h>

#include <cstdlib>
#include <stdexcept>

namespace caper {

std::string NiceTypeName(const std::type_info& info) {
  int status = 0;
  char* demangled = abi::__cxa_demangle(info.name(), nullptr, nullptr, &status);
  std::string name = (status == 0 && demangled != nullptr) ? demangled : info.name();
  std::free(demangled);
  return name;
}

void AbstractValue::ThrowTypeMismatch(const std::type_info& requested) const {
  throw std::logic_error("AbstractValue: requested a value of type " + NiceTypeName(requested) +
                         " but it holds " + type_name());
}

}  // namespace caper
