// The network written as CNL: the banner, the architecture's library files, its name and
// where it wants its teammates from (when the binding says), the robot's
// parameter keys and their aliases, its personality's traits, then every node in the order it was made.

#include "elaborator.hpp"

#include "cohort/support/format_number.hpp"

namespace cohort::cdl::elaboration {

std::string Elaborator::render(const CompiledRobot& r) const {
  std::string out = "-- Agent " + r.agent + " on robot " + r.robot + " under " + r.architecture + ": generated from " +
                    p_.files[static_cast<std::size_t>(p_.main_file)] + " by cdlc " + kVersion +
                    ". Do not edit: edit the .cdl file.\n";
  for (const auto& f : arch_->cnl_files) out += "use \"" + f + "\";\n";
  out += "\nnetwork " + r.network + ";\n" + teammates_cnl_ + "\n";
  for (const auto& [key, k] : keys_) out += "param number " + key + " = " + support::exact_number(k.value) + ";\n";
  for (const auto& [alias, a] : aliases_) out += "param number " + alias + " = " + a.key + ";\n";
  if (!traits_cnl_.empty()) out += "\n" + traits_cnl_;
  out += "\n";
  for (const auto& n : nodes_) {
    out += std::string(n.is_public ? "public " : "") + "node " + n.name + " is " + n.procedure;
    if (n.inputs.empty()) {
      out += ";\n";
      continue;
    }
    out += " with\n";
    for (const auto& [input, source] : n.inputs) out += "  " + input + " = " + source + ";\n";
    out += "nend\n";
  }
  return out;
}

}  // namespace cohort::cdl::elaboration
