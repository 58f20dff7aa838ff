#include "framework/core/context.h"

#include <stdexcept>

#include "framework/core/diagram_context.h"
#include "framework/core/leaf_context.h"
#include "framework/core/system.h"

namespace caper {

namespace {
[[noreturn]] void ThrowKind(const System& system, const char* wanted) {
  throw std::logic_error("Context of system '" + system.get_name() + "' is not a " + wanted);
}
}  // namespace

const LeafContext& Context::as_leaf() const {
  if (is_diagram_context()) ThrowKind(*system_, "LeafContext");
  return static_cast<const LeafContext&>(*this);
}
LeafContext& Context::as_leaf() {
  if (is_diagram_context()) ThrowKind(*system_, "LeafContext");
  return static_cast<LeafContext&>(*this);
}
const DiagramContext& Context::as_diagram() const {
  if (!is_diagram_context()) ThrowKind(*system_, "DiagramContext");
  return static_cast<const DiagramContext&>(*this);
}
DiagramContext& Context::as_diagram() {
  if (!is_diagram_context()) ThrowKind(*system_, "DiagramContext");
  return static_cast<DiagramContext&>(*this);
}

}  // namespace caper
