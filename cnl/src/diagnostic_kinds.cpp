#include "cohort/cnl/diagnostic_kinds.hpp"

#include <array>

namespace cohort::cnl {
namespace {

using runtime::Severity;
constexpr auto E = Severity::error;
constexpr auto lex = DiagnosticStage::lexer;
constexpr auto parse = DiagnosticStage::parser;
constexpr auto load = DiagnosticStage::loader;
constexpr auto check = DiagnosticStage::checker;

constexpr std::array kKinds{
    // The lexer.
    DiagnosticKind{"unexpected_character", E, lex, "unexpected character *", "a byte that starts no token"},
    DiagnosticKind{"bad_number", E, lex, "'*' is not a number", "a number with a name or a second dot glued to it, or out of range"},
    DiagnosticKind{"unterminated_string", E, lex, "unterminated string: a string ends with '\"' on the line it starts",
                   "a string with no closing quote on its line"},
    DiagnosticKind{"empty_constant", E, lex, "empty constant '{}': write the C++ value between the braces",
                   "a C++ constant with nothing between its braces"},
    DiagnosticKind{"unterminated_constant", E, lex, "unterminated constant: no '}' matches this '{'",
                   "a C++ constant whose braces never close"},
    DiagnosticKind{"section_not_alone", E, lex,
                   "a section keyword stands alone on its line: the C++ text starts on the next line",
                   "text after init, header, start, body (or a check's names) on the keyword's line"},

    // The parser: a token missing where the grammar needs it.
    DiagnosticKind{"expected_after_use_file", E, parse, "expected * after the file name, found *", "use \"f.cnl\" without ';'"},
    DiagnosticKind{"expected_after_type_name", E, parse, "expected * after the type's name, found *", "type NAME without '='"},
    DiagnosticKind{"expected_after_type", E, parse, "expected * after the type, found *", "type NAME = \"...\" without ';'"},
    DiagnosticKind{"expected_after_input", E, parse, "expected * after the input, found *", "a procedure's input without ';'"},
    DiagnosticKind{"expected_after_param_name", E, parse, "expected * after the parameter's name, found *",
                   "param TYPE NAME without '='"},
    DiagnosticKind{"expected_after_param_alias", E, parse, "expected * after the parameter it aliases, found *",
                   "an alias parameter without ';'"},
    DiagnosticKind{"expected_before_range", E, parse, "expected * before the range, found *", "'in' without '['"},
    DiagnosticKind{"expected_between_range_ends", E, parse, "expected * between the range's ends, found *",
                   "a range without ',' between its ends"},
    DiagnosticKind{"expected_after_range", E, parse, "expected * after the range, found *", "a range without ']'"},
    DiagnosticKind{"expected_after_param", E, parse, "expected * after the parameter, found *", "a parameter without ';'"},
    DiagnosticKind{"expected_after_wiring_input", E, parse, "expected * after the input's name, found *",
                   "a node's wiring without '='"},
    DiagnosticKind{"expected_after_sources", E, parse, "expected * after the input's sources, found *",
                   "a node's wiring without ';'"},
    DiagnosticKind{"expected_after_public", E, parse, "expected * after 'public', found *", "'public' not followed by 'node'"},
    DiagnosticKind{"expected_is", E, parse, "expected * after the node's name (node NAME is PROCEDURE ...), found *",
                   "a node without 'is'"},
    DiagnosticKind{"expected_after_network_name", E, parse, "expected * after the network's name, found *",
                   "network NAME without ';'"},
    DiagnosticKind{"expected_type_name", E, parse, "expected the type's name, found *", "type without a name"},
    DiagnosticKind{"expected_input_type", E, parse, "expected an input's type, found *", "a procedure's input without a type"},
    DiagnosticKind{"expected_input_name", E, parse, "expected the input's name, found *", "a procedure's input without a name"},
    DiagnosticKind{"expected_matches_name", E, parse, "expected the list input it matches, found *", "'matches' without a name"},
    DiagnosticKind{"expected_procedure_type", E, parse, "expected the procedure's type (procedure TYPE NAME with ...), found *",
                   "procedure without its output type"},
    DiagnosticKind{"expected_procedure_name", E, parse, "expected the procedure's name, found *",
                   "a procedure's or a node's procedure name missing"},
    DiagnosticKind{"expected_param_type", E, parse, "expected the parameter's type (param number NAME = value;), found *",
                   "param without a type"},
    DiagnosticKind{"expected_param_name", E, parse, "expected the parameter's name, found *", "param TYPE without a name"},
    DiagnosticKind{"expected_wiring_name", E, parse, "expected an input's name (input = source;), found *",
                   "a node's wiring without the input's name"},
    DiagnosticKind{"expected_node_name", E, parse, "expected the node's name, found *", "node without a name"},
    DiagnosticKind{"expected_network_name", E, parse, "expected the network's name, found *", "network without a name"},
    DiagnosticKind{"expected_param_value", E, parse,
                   "expected the parameter's value (a number, or the parameter it aliases), found *",
                   "a parameter's value that is neither a number nor a name"},
    DiagnosticKind{"expected_range_low", E, parse, "expected the range's lowest value, found *", "a range's first end not a number"},
    DiagnosticKind{"expected_range_high", E, parse, "expected the range's highest value, found *",
                   "a range's second end not a number"},
    // The parser: statements.
    DiagnosticKind{"stray_section_keyword", E, parse, "'*' outside a procedure", "header, start, check, body or pend at top level"},
    DiagnosticKind{"stray_iend", E, parse, "'iend' outside an init block", "iend with no init before it"},
    DiagnosticKind{"nend_without_node", E, parse, "'nend' without a node", "nend with no node before it"},
    DiagnosticKind{"expected_statement", E, parse,
                   "expected a statement (use, init, type, procedure, param, node, public node or network), found *",
                   "a top-level token that starts no statement"},
    DiagnosticKind{"use_not_string", E, parse, "expected the file to use as a string (use \"aura.cnl\";), found *",
                   "use without a string"},
    DiagnosticKind{"init_without_iend", E, parse, "this init block has no 'iend'", "init runs to the end of the file"},
    DiagnosticKind{"type_not_string", E, parse, "expected the C++ type as a string (type number = \"double\";), found *",
                   "a type's C++ type not a string"},
    DiagnosticKind{"empty_cpp_type", E, parse, "the C++ type of '*' is empty", "type NAME = \"\""},
    DiagnosticKind{"bad_default", E, parse, "expected a default value ({...} or a number) for input '*', found *",
                   "an input's default neither a constant nor a number"},
    DiagnosticKind{"matches_on_single", E, parse, "only a list input can match another list: '*' is not a list",
                   "'matches' on an input that is not a list"},
    DiagnosticKind{"expected_section", E, parse, "expected 'header', 'start', 'check' or 'body' in procedure '*', found *",
                   "a procedure with no section after its inputs"},
    DiagnosticKind{"section_out_of_order", E, parse,
                   "section '*' of procedure '*' is out of place: the order is header, start, check, body",
                   "a section after one that must follow it, or twice"},
    DiagnosticKind{"procedure_without_pend", E, parse, "procedure '*' has no 'pend'", "a procedure runs to the end of the file"},
    DiagnosticKind{"procedure_without_body", E, parse, "procedure '*' has no body", "a procedure with no body section"},
    DiagnosticKind{"check_names_syntax", E, parse, "expected the names of the inputs the check validates (check a, b), found '*'",
                   "something other than names and commas after 'check'"},
    DiagnosticKind{"check_trailing_comma", E, parse, "expected an input's name after ','", "check a, with nothing after the comma"},
    DiagnosticKind{"expected_source", E, parse,
                   "expected a source (a node, a parameter, {constant} or a number) for input '*', found *",
                   "a wiring with a missing or bad source"},
    DiagnosticKind{"expected_nend", E, parse, "expected 'nend' to close node '*', found *",
                   "node ... with whose wirings run into the next statement"},
    DiagnosticKind{"expected_with", E, parse, "expected 'with' or ';' after 'node * is *', found *",
                   "node NAME is PROCEDURE followed by neither 'with' nor ';'"},
    DiagnosticKind{"network_named_twice", E, parse, "the network is named twice (first '*')", "a second network statement"},
    DiagnosticKind{"input_keyword_name", E, parse,
                   "an input cannot be called '*': a node could not wire it (it starts a statement)",
                   "an input named use, init, type, procedure, param, node, public, network or nend"},

    // Loading the files.
    DiagnosticKind{"cannot_read_main", E, load, "cannot read: *", "the main file cannot be read (cnlc exits 2)", true},
    DiagnosticKind{"use_not_found", E, load, "cannot find \"*\" (looked for *)", "a used file is in none of the folders searched"},
    DiagnosticKind{"cannot_read_used", E, load, "cannot read \"*\": *", "a used file exists but cannot be read", true},

    // The checker.
    DiagnosticKind{"cpp_reserved_name", E, check, "* '*' is a name C++ reserves; choose another",
                   "a procedure, input, public node or network named with a C++ keyword, 'main' or a reserved identifier"},
    DiagnosticKind{"cpp_namespace_name", E, check, "* '*' would hide namespace '*' from the generated C++; choose another",
                   "a procedure or network named std or cohort"},
    DiagnosticKind{"procedure_member_name", E, check,
                   "a procedure cannot be called '*': the C++ it becomes has a member of that name",
                   "a procedure named step, output, check, or start when it has a start section"},
    DiagnosticKind{"type_declared_twice", E, check, "type '*' is declared twice (first at *)", "two types of one name"},
    DiagnosticKind{"procedure_declared_twice", E, check, "procedure '*' is declared twice (first at *)",
                   "two procedures of one name"},
    DiagnosticKind{"unknown_output_type", E, check, "unknown type '*' for the output of procedure '*'",
                   "a procedure's output type not declared"},
    DiagnosticKind{"unknown_input_type", E, check, "unknown type '*' for input '*' of procedure '*'",
                   "an input's type not declared"},
    DiagnosticKind{"input_name_taken", E, check,
                   "'*' is a name the procedure's C++ sections already use; call the input something else",
                   "an input named output, perception, check, seed or error"},
    DiagnosticKind{"duplicate_input", E, check, "procedure '*' has two inputs named '*'", "two inputs of one name"},
    DiagnosticKind{"check_names_unknown", E, check, "the check of procedure '*' names '*', which is not one of its inputs",
                   "check names something that is not an input"},
    DiagnosticKind{"check_names_list", E, check,
                   "the check of procedure '*' names list input '*'; a check takes configuration: single inputs wired to "
                   "parameters or constants",
                   "check names a list input"},
    DiagnosticKind{"matches_not_list", E, check, "'*' is not another list input of procedure '*'",
                   "matches names no other list input"},
    DiagnosticKind{"public_method_name", E, check,
                   "a public node cannot be called '*': every controller has a method of that name",
                   "a public node named like a controller method (step, parameters, create, ...)"},
    DiagnosticKind{"public_member_name", E, check,
                   "a public node cannot be called '*': the controller class uses that name (its own, or a member's: "
                   "names ending in '_')",
                   "a public node named like the controller class, or with a name ending in '_'"},
    DiagnosticKind{"name_declared_twice", E, check, "'*' is declared twice (first at *)",
                   "two nodes or parameters of one name (they share a namespace)"},
    DiagnosticKind{"alias_unknown", E, check, "parameter '*' aliases '*', which is not a parameter",
                   "an alias of a name that is not a parameter"},
    DiagnosticKind{"alias_of_alias", E, check, "parameter '*' aliases '*', itself an alias; alias '*' instead",
                   "an alias of an alias"},
    DiagnosticKind{"alias_type", E, check, "parameter '*' is a* but '*' is a*", "an alias whose type differs from its parameter's"},
    DiagnosticKind{"param_unknown_type", E, check, "unknown type '*' for parameter '*'", "a parameter's type not declared"},
    DiagnosticKind{"param_not_number", E, check, "parameter '*' has type '*': a parameter is a number (C++ double)",
                   "a parameter whose type is not C++ double"},
    DiagnosticKind{"param_empty_range", E, check, "parameter '*' has an empty range [*]", "a range whose low end is above its high end"},
    DiagnosticKind{"param_out_of_range", E, check, "parameter '*' = * is outside its range [*]",
                   "a parameter's value outside its range"},
    DiagnosticKind{"unknown_procedure", E, check, "unknown procedure '*' for node '*'", "a node of an undeclared procedure"},
    DiagnosticKind{"unknown_input", E, check, "procedure '*' has no input '*'*", "a wiring to an input the procedure lacks"},
    DiagnosticKind{"input_not_wired", E, check, "input '*' of node '*' (procedure '*') is not wired",
                   "an input without a default that the node does not wire"},
    DiagnosticKind{"several_sources", E, check, "input '*' of procedure '*' takes one source; a list input takes several",
                   "several sources on an input that is not a list"},
    DiagnosticKind{"checked_input_from_node", E, check,
                   "input '*' of node '*' is checked before the network runs (procedure '*' checks it), so it takes a "
                   "parameter or a constant, not node '*'",
                   "a checked input wired to a node"},
    DiagnosticKind{"list_count_mismatch", E, check, "input '*' of node '*' has * but '*' has *; they are taken in pairs",
                   "two matched lists with different numbers of sources"},
    DiagnosticKind{"unknown_source", E, check, "unknown node or parameter '*' wired to input '*' of node '*'",
                   "a source naming no node or parameter"},
    DiagnosticKind{"type_mismatch", E, check, "type mismatch: '*' is a* but input '*' of node '*' takes a*",
                   "a source whose type is not the input's"},
    DiagnosticKind{"cycle", E, check, "cycle: * (each node reads the next one's output in the same cycle)",
                   "nodes that read each other (the path is printed)"},
    DiagnosticKind{"no_command", E, check,
                   "the network has no command: make one node of type Command public (public node drive is ...)",
                   "no public node of type Command"},
    DiagnosticKind{"second_command", E, check, "a second public node of type Command; the command is '*'",
                   "two public nodes of type Command"},
    DiagnosticKind{"second_state", E, check, "a second public node of type State; the FSA state is '*'",
                   "two public nodes of type State"},
    DiagnosticKind{"unused_node", Severity::warning, check, "node '*' is never used: no node reads it and it is not public",
                   "a node nothing reads that is not public"},
};

}  // namespace

std::span<const DiagnosticKind> diagnostic_kinds() { return kKinds; }

bool matches(const DiagnosticKind& kind, std::string_view message) { return runtime::matches_pattern(kind.pattern, message); }

const DiagnosticKind* kind_of(const runtime::Diagnostic& diagnostic) {
  const DiagnosticKind* found = nullptr;
  for (const auto& k : kKinds) {
    if (k.severity != diagnostic.severity || !matches(k, diagnostic.message)) continue;
    if (found != nullptr) return nullptr;
    found = &k;
  }
  return found;
}

}  // namespace cohort::cnl
