#include "module/check.h"

namespace gfxlab {

std::string visibility_name(Visibility visibility) {
  switch (visibility) {
    case Visibility::Visible:
      return "visible";
    case Visibility::Hidden:
      return "hidden";
    case Visibility::AfterDueDate:
      return "after_due_date";
  }
  return "visible";
}

}  // namespace gfxlab
