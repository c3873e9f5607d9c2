#pragma once
// CMDL's keywords, compared case-insensitively as MissionLab did: the statements, the
// overlay statements a script may hold, step labels, commands and their clauses.

#include "cohort/runtime/mission_step.hpp"
#include "cohort/support/text.hpp"

#include <string>
#include <string_view>

namespace cohort::mlab::cmdl {

// A word that starts a declaration: MISSION, SCENARIO, OVERLAY, MISSION-AREA, SET, CREATE-OBSTACLES,
// NEW-ROBOT, UNIT, COMMAND, or an overlay statement's keyword.
bool is_declaration_keyword(std::string_view word);
// The keyword of a control measure (PP, SP, AA, OBSTACLE, ...), which ODL parses.
bool is_overlay_keyword(std::string_view word);
// A step label: digits, then letters or digits, then a dot ("0.", "2a.", "11.").
bool is_step_label(std::string_view word);
// A step label without its dot ("2a"), which is reported.
bool is_label_without_dot(std::string_view word);
// FORMATION, TECHNIQUE, SPEED, UNTIL, PHASE-LINE or ON-COMPLETION.
bool is_clause_keyword(std::string_view word);

}  // namespace cohort::mlab::cmdl
