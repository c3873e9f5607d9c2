#pragma once
/// What every language's catalogue of diagnostic kinds shares: finding the entry that
/// a diagnostic's kind id points to.

#include "cohort/support/diagnostic.hpp"

#include <span>
#include <string_view>

namespace cohort::support {

/// The entry of `catalogue` (named `name`, in the order of its kinds' indices) that `id`
/// points to; null when `id` belongs to another catalogue or is out of its range.
template <class Entry>
const Entry* find_kind(std::span<const Entry> catalogue, std::string_view name, const DiagnosticKindId& id) {
  if (id.catalogue != name || id.index < 0 || static_cast<std::size_t>(id.index) >= catalogue.size()) return nullptr;
  return &catalogue[static_cast<std::size_t>(id.index)];
}

}  // namespace cohort::support
