// Personalities: the traits an agent declares (`personality AGENT { trait ... }`),
// checked once for the program and, for each binding, against the keys the bound
// agent has, then written as CNL `trait` statements.

#include "cohort/cdl/diagnostic_kinds.hpp"
#include "cohort/support/format_number.hpp"
#include "cohort/support/text.hpp"

#include "elaborator.hpp"

namespace cohort::cdl::elaboration {

void Elaborator::check_personalities() {
  std::map<std::string, const PersonalityDecl*> seen;
  for (const auto& p : p_.personalities) {
    const Definition* d = definition(p.agent);
    if (d == nullptr || !d->is_agent) {
      report(kinds::personality_of_non_agent, p.agent_where,
             "personality of '" + p.agent + "', which is not an agent" + (d == nullptr ? "" : " (an assemblage)"));
    }
    const auto [it, fresh] = seen.emplace(p.agent, &p);
    if (!fresh) {
      report(kinds::personality_defined_twice, p.where, "agent '" + p.agent + "' has a personality already");
      report(kinds::first_defined_here, it->second->where, "first defined here");
    } else {
      personalities_[p.agent] = &p;
    }
    for (std::size_t i = 0; i < p.traits.size(); ++i) {
      const auto& t = p.traits[i];
      for (std::size_t j = 0; j < i; ++j)
        if (support::same_text_ignoring_case(p.traits[j].name, t.name)) {
          report(kinds::trait_defined_twice, t.where,
                 "trait '" + t.name + "' is defined twice in the personality of '" + p.agent + "'");
          report(kinds::first_defined_here, p.traits[j].where, "first defined here");
          break;
        }
      if (t.has_position && !(t.default_position >= 0.0 && t.default_position <= 1.0))
        report(kinds::trait_position_out_of_range, t.position_where,
               "trait '" + t.name + "': its default position " + support::shortest_number(t.default_position) +
                   " is not a slider's position (0 to 1)");
      for (std::size_t k = 0; k < t.moves.size(); ++k)
        for (std::size_t m = 0; m < k; ++m)
          if (t.moves[m].key == t.moves[k].key) {
            report(kinds::trait_key_twice, t.moves[k].where,
                   "trait '" + t.name + "' moves '" + t.moves[k].key + "' twice");
            break;
          }
    }
  }
}

std::string Elaborator::personality_cnl(const Definition& agent) {
  const auto it = personalities_.find(agent.name);
  if (it == personalities_.end()) return {};
  std::string out;
  for (const auto& t : it->second->traits) {
    out += "trait " + t.name + " = " + support::exact_number(t.default_position) + " moves";
    bool first = true;
    for (const auto& m : t.moves) {
      // An alias moves the key it names; a base not written is the key's default.
      const auto alias = aliases_.find(m.key);
      const auto key = keys_.find(alias == aliases_.end() ? m.key : alias->second.key);
      if (key == keys_.end()) {
        std::string known;
        for (const auto& [k, unused] : keys_) known += (known.empty() ? "" : ", ") + k;
        report(kinds::trait_unknown_key, m.where,
               "trait '" + t.name + "' moves '" + m.key + "', which is no parameter key of agent '" + agent.name +
                   "' on robot '" + robot_->name + "' (its keys: " + (known.empty() ? "none" : known) + ")");
        continue;
      }
      out += std::string(first ? " " : ", ") + m.key + " = " +
             support::exact_number(m.has_base ? m.base : key->second.value) + " weight " +
             support::exact_number(m.weight);
      first = false;
    }
    out += ";\n";
  }
  return out;
}

}  // namespace cohort::cdl::elaboration
