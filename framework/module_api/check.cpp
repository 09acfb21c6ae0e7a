#include "module_api/check.h"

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

std::string golden_path(const std::string& folder, const std::string& name) {
  return "data/golden/" + folder + "/" + name;
}

}  // namespace gfxlab
