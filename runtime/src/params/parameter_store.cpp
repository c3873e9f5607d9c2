#include "cohort/runtime/params/parameter_store.hpp"

#include "cohort/support/format_number.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::runtime {
namespace {

bool refuse(std::string* error, std::string message) {
  if (error) *error = std::move(message);
  return false;
}

}  // namespace

bool ParameterStore::bind(Parameter p, std::string* error) {
  if (p.key.empty()) return refuse(error, "parameter: empty key");
  if (p.value == nullptr) return refuse(error, "parameter " + p.key + ": no value to bind");
  if (!(p.min <= p.max))
    return refuse(error, "parameter " + p.key + ": min " + support::rounded_number(p.min) + " > max " +
                             support::rounded_number(p.max));
  if (!(*p.value >= p.min && *p.value <= p.max))
    return refuse(error, "parameter " + p.key + " = " + support::rounded_number(*p.value) + ": outside [" +
                             support::rounded_number(p.min) + ", " + support::rounded_number(p.max) + "]");
  auto at = std::lower_bound(parameters_.begin(), parameters_.end(), p.key,
                             [](const Parameter& a, const std::string& k) { return a.key < k; });
  if (at != parameters_.end() && at->key == p.key) return refuse(error, "parameter " + p.key + ": bound twice");
  parameters_.insert(at, std::move(p));
  return true;
}

void ParameterStore::add_validator(std::function<bool(std::string*)> validator) {
  validators_.push_back(std::move(validator));
}

const Parameter* ParameterStore::find(std::string_view key) const {
  auto at = std::lower_bound(parameters_.begin(), parameters_.end(), key,
                             [](const Parameter& a, std::string_view k) { return std::string_view(a.key) < k; });
  return (at != parameters_.end() && at->key == key) ? &*at : nullptr;
}

bool ParameterStore::set(std::string_view key, double value, std::string* error) {
  const Parameter* p = find(key);
  if (p == nullptr) return refuse(error, "unknown parameter " + std::string(key));
  if (!std::isfinite(value) || value < p->min || value > p->max)
    return refuse(error, "parameter " + p->key + " = " + support::rounded_number(value) + ": outside [" +
                             support::rounded_number(p->min) + ", " + support::rounded_number(p->max) + "]");
  const double old = *p->value;
  *p->value = value;
  for (const auto& validator : validators_) {
    if (!validator(error)) {
      *p->value = old;
      return false;
    }
  }
  return true;
}

std::optional<double> ParameterStore::get(std::string_view key) const {
  const Parameter* p = find(key);
  if (p == nullptr) return std::nullopt;
  return *p->value;
}

}  // namespace cohort::runtime
