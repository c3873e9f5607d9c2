#include "cohort/runtime/diagnostic.hpp"
#include "cohort/odl/parser.hpp"
#include "cohort/runtime/read_file.hpp"

namespace cohort::odl {

bool load_overlay(const std::string& path, Overlay* out, runtime::Diagnostics& diags, bool* unreadable) {
  std::string text, reason;
  const bool read = runtime::read_file(path, &text, &reason);
  if (unreadable != nullptr) *unreadable = !read;
  if (!read) {
    *out = Overlay{};
    out->file = path;
    diags.error({path, 1, 1}, "cannot read '" + path + "': " + reason);
    return false;
  }
  return parse_overlay(text, path, out, diags);
}

}  // namespace cohort::odl
