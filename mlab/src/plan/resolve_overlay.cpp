// MISSION NAME, SCENARIO, OVERLAY, MISSION-AREA and the control measures written in the script.

#include "builder.hpp"
#include "cohort/odl/heightmap.hpp"
#include "cohort/odl/parser.hpp"

#include <filesystem>
#include <variant>

namespace cohort::mlab::plan {
namespace {

// The overlay's path: as written when absolute, else relative to the script's folder.
std::string overlay_path(const std::string& script, const std::string& written) {
  const std::filesystem::path path(written);
  if (path.is_absolute()) return written;
  const std::filesystem::path folder = std::filesystem::path(script).parent_path();
  return folder.empty() ? written : (folder / path).string();
}

void load(Builder& b, const cmdl::OverlayFile& o) {
  b.has_overlay = true;
  b.plan.overlay_path = overlay_path(b.script.file, o.path.text);
  std::string text, reason;
  if (!b.options.read_file(b.plan.overlay_path, &text, &reason)) {
    b.report(kinds::cannot_read_overlay, o.path.where, "cannot read overlay '" + b.plan.overlay_path + "': " + reason);
    b.plan.overlay = odl::Overlay{};
    b.plan.overlay.file = b.plan.overlay_path;
    return;
  }
  b.overlay_read = true;
  odl::parse_overlay(text, b.plan.overlay_path, &b.plan.overlay, b.diags);
  odl::load_heightmap(&b.plan.overlay, odl::folder_of(b.plan.overlay_path), b.diags, b.options.read_file);
}

// Adds the script's own measures after the file's (the first `from_file` measures); a
// name already taken by a measure of the same kind is reported, as ODL reports it
// within one file.
void add_measures(Builder& b, const cmdl::OverlayStatement& s, std::size_t from_file) {
  for (const auto& m : s.measures) {
    if (const auto* first = m.name.empty() ? nullptr : b.plan.overlay.find(m.kind, m.name)) {
      const auto index = static_cast<std::size_t>(first - b.plan.overlay.measures.data());
      const std::string& file = index < from_file ? b.plan.overlay_path : b.script.file;
      const std::string kind(odl::keyword(m.kind));
      b.report(kinds::script_measure_renamed, {b.script.file, m.line, m.column},
               kind + " '" + m.name + "' has the name of " + kind + " '" + first->name + "' at " + file + ":" +
                   std::to_string(first->line) + "; missions refer to the first");
    }
    b.plan.overlay.measures.push_back(m);
  }
}

}  // namespace

void resolve_overlay(Builder& b) {
  for (const auto& statement : b.script.statements) {
    if (const auto* m = std::get_if<cmdl::MissionName>(&statement)) b.plan.mission_name = m->name.text;
    if (const auto* s = std::get_if<cmdl::Scenario>(&statement)) b.plan.scenario = s->name.text;
    if (const auto* o = std::get_if<cmdl::OverlayFile>(&statement)) load(b, *o);
  }
  const std::size_t from_file = b.plan.overlay.measures.size();
  for (const auto& statement : b.script.statements) {
    if (const auto* s = std::get_if<cmdl::OverlayStatement>(&statement)) add_measures(b, *s, from_file);
    if (const auto* a = std::get_if<cmdl::MissionArea>(&statement)) {
      b.plan.overlay.mission_area = runtime::Vec2(a->width.value, a->height.value);
      b.plan.mission_area_from_script = true;
    }
  }
}

}  // namespace cohort::mlab::plan
