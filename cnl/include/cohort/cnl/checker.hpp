#pragma once
/// The CNL checker: names, types and wiring, then the static schedule. Reports every
/// problem it finds (unknown procedure or source, input not wired, type mismatch,
/// duplicate names, a cycle printed as its path of nodes) and warns about nodes
/// nothing uses.

#include "cohort/cnl/ast.hpp"
#include "cohort/cnl/network.hpp"
#include "cohort/support/diagnostic.hpp"

namespace cohort::cnl {

/// Checks `program` and fills `network`. False when an error was reported; the
/// network is then incomplete and must not be emitted. `program` must outlive `network`.
bool check(const Program& program, Network& network, support::Diagnostics& diagnostics);

}  // namespace cohort::cnl
