#pragma once
/// CNL, the Configuration Network Language (docs/cnl.md): what the parser makes of a
/// set of .cnl files. Types map CNL names to C++ types; procedures declare typed
/// inputs and carry C++ sections; parameters are tunable numbers; nodes instantiate
/// procedures and wire each input to its sources. Plain structs: the checker and the
/// emitter read them, nothing here knows C++ or files.

#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace cohort::cnl {

/// Where something was written: an index into Program::files, 1-based line and column.
struct Where {
  int file = 0;
  int line = 1;
  int column = 1;
};

/// C++ text copied from a .cnl file (an init block or a procedure section), with the
/// line its first line was on (for `#line`).
struct CppText {
  std::string_view text;  ///< Into the file's text, which Program::texts keeps.
  Where where;  ///< The first line of `text`.
  bool present = false;
};

/// `type NAME = "C++ type";`
struct TypeDecl {
  std::string name;
  std::string cpp;
  Where where;
};

/// One input of a procedure: `[list] TYPE NAME [= {default}] [matches OTHER];`
struct InputDecl {
  std::string type;
  std::string name;
  bool list = false;
  bool has_default = false;
  std::string default_cpp;  ///< The default's C++ expression (without braces).
  std::string matches;      ///< A list input this list must have as many sources as.
  Where where;
  Where type_where;
  Where matches_where;
};

/// `procedure TYPE NAME with inputs; header ... start ... check ... body ... pend`
struct ProcedureDecl {
  std::string type;  ///< The type of `output`.
  std::string name;
  std::vector<InputDecl> inputs;
  CppText header;  ///< Members that persist between cycles.
  CppText start;   ///< Statements run once, when the controller is made (sees `seed`).
  CppText check;   ///< Returns false and fills `*error` when the checked inputs are invalid.
  std::vector<std::string> checked;  ///< The inputs `check` sees: `check a, b` (configuration).
  std::vector<Where> checked_where;
  CppText body;    ///< Statements run every cycle (sees the inputs, `perception`, `output`).
  Where where;
  Where type_where;
};

/// `param TYPE NAME = default [in [min, max]] ["units" ["description"]];`, or
/// `param TYPE NAME = OTHER;`: a second key for parameter OTHER's value.
struct ParamDecl {
  std::string type;
  std::string name;
  std::string alias_of;  ///< Non-empty for an alias.
  double value = 0.0;
  /// Without a range, every finite double: any value cnlc reads fits, so the
  /// parameter store binds it.
  double min = -std::numeric_limits<double>::max();
  double max = std::numeric_limits<double>::max();
  bool has_range = false;
  std::string units;
  std::string description;
  Where where;
  Where type_where;
  Where value_where;
  Where range_where;
};

/// `trait NAME = POSITION moves KEY = BASE weight W, ...;`: a personality trait the
/// console's slider moves (runtime::Slider): at POSITION (0..1) every KEY is at its
/// BASE, and the slider moves it by W (the personality file's `inc`).
struct TraitDecl {
  std::string name;
  double default_position = 0.5;
  struct Moved {
    std::string key;
    double base = 0.0;
    double weight = 0.0;
    Where where;
  };
  std::vector<Moved> moves;
  Where where;
  Where position_where;
};

/// One source wired to an input: another node or a parameter by name, or a C++
/// constant (`{expr}` or a number).
struct Source {
  enum class Kind { name, constant };
  Kind kind = Kind::name;
  std::string text;  ///< The name, or the constant's C++ expression.
  Where where;
};

/// `input = source, source, ...;` inside a node.
struct Wiring {
  std::string input;
  std::vector<Source> sources;
  Where where;
};

/// `[public] node NAME is PROCEDURE [with wirings nend | ;]`
struct NodeDecl {
  std::string name;
  std::string procedure;
  std::vector<Wiring> wirings;
  bool is_public = false;
  Where where;
  Where procedure_where;
};

/// `network NAME;`: the controller's name (the default is the main file's stem).
struct NetworkDecl {
  std::string name;
  Where where;
  bool present = false;
};

/// `teammate_source reported;` or `teammate_source sensed;`: where the controller wants
/// its teammates from (runtime::TeammateSource; reported when not written).
struct TeammateSourceDecl {
  bool sensed = false;
  Where where;
  bool present = false;
};

/// `use "file.cnl";`
struct UseDecl {
  std::string path;
  Where where;
};

/// Everything read from one compilation: the main file and every file it uses.
struct Program {
  std::vector<std::string> files;  ///< Display names; Where::file indexes them.
  std::vector<std::shared_ptr<const std::string>> texts;  ///< Each file's text (C++ sections point into them).
  std::vector<CppText> inits;
  std::vector<TypeDecl> types;
  std::vector<ProcedureDecl> procedures;
  std::vector<ParamDecl> params;
  std::vector<TraitDecl> traits;
  std::vector<NodeDecl> nodes;
  std::vector<UseDecl> uses;
  NetworkDecl network;
  TeammateSourceDecl teammate_source;
  int main_file = 0;
};

}  // namespace cohort::cnl
