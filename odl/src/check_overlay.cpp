#include "cohort/odl/check_overlay.hpp"

#include "cohort/odl/describe.hpp"
#include "cohort/odl/heightmap.hpp"
#include "cohort/odl/parser.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/read_file.hpp"

#include <ostream>

namespace cohort::odl {

int check_overlay(const std::string& path, std::ostream& out, std::ostream& err) {
  std::string text, reason;
  if (!support::read_file(path, &text, &reason)) {
    // A file-level error has no line to show, so it is written GCC's way for files.
    err << path << ": error: cannot read '" << path << "': " << reason << "\n";
    return kCheckUnreadable;
  }
  support::Diagnostics diags;
  odl::Overlay overlay;
  const bool ok = odl::parse_overlay(text, path, &overlay, diags);
  odl::load_heightmap(&overlay, odl::folder_of(path), diags, support::read_file);
  err << diags.render();
  if (!ok) return kCheckErrors;
  out << odl::describe(overlay);
  return kCheckOk;
}

}  // namespace cohort::odl
