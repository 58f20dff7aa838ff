#include "framework/common/version.h"

#ifndef CAPER_VERSION
#error "CAPER_VERSION must be defined (framework/CMakeLists.txt)"
#endif

namespace caper {

std::string_view CaperVersion() { return CAPER_VERSION; }

}  // namespace caper
