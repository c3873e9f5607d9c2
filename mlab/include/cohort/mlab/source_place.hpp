#pragma once
/// Where a construct of a CMDL script was written: the script's AST and the plan
/// made from it both keep it, so that every later message can point at the line.

#include <string>

namespace cohort::mlab {

/// A file and a 1-based line and column in it.
struct SourcePlace {
  std::string file;
  int line = 0;
  int column = 0;
};

}  // namespace cohort::mlab
