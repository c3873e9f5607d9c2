#pragma once
/// A checked CNL network: every node resolved to its procedure, every input to its
/// sources, and the order the nodes run in each cycle (a static schedule: a node
/// runs after every node it reads). What the checker makes and the emitter reads.

#include "cohort/cnl/ast.hpp"

#include <string>
#include <vector>

namespace cohort::cnl {

/// Where one input's value comes from.
struct ResolvedSource {
  enum class Kind { node, param, constant };
  Kind kind = Kind::constant;
  int index = -1;    ///< Node or parameter index (Program::nodes / Program::params).
  std::string cpp;   ///< The constant's C++ expression.
};

struct ResolvedInput {
  const InputDecl* decl = nullptr;
  std::vector<ResolvedSource> sources;  ///< Empty: the input takes its default.
};

struct ResolvedNode {
  const NodeDecl* decl = nullptr;
  const ProcedureDecl* procedure = nullptr;
  int procedure_index = -1;
  std::vector<ResolvedInput> inputs;  ///< In the procedure's input order.
  bool used = false;                  ///< Some node reads it, or it is public.
};

struct Network {
  std::string name;                   ///< The controller's name (snake_case as written).
  std::vector<ResolvedNode> nodes;    ///< Same order as Program::nodes.
  std::vector<int> schedule;          ///< Node indices in run order.
  std::vector<int> procedures_used;   ///< Procedure indices, in declaration order.
  int command_node = -1;              ///< The public node of type Command.
  int state_node = -1;                ///< The public node of type State, or -1.
};

/// The C++ type a CNL type name maps to ("" when undeclared).
std::string cpp_type(const Program& program, const std::string& type);

}  // namespace cohort::cnl
