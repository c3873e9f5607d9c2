#pragma once
/// The parameter store: every behavior parameter of a controller addressable by key
/// while it runs (CMDL's NEW-ROBOT parameters, the console's NewState messages, the
/// personality sliders). Keys are bound at set-up; a set is range-checked and then
/// re-validated as a whole, and undone if the configuration would become invalid.

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace cohort::runtime {

/// One bound parameter.
struct Parameter {
  std::string key;          ///< e.g. "navigation_move_to_goal_gain".
  double* value = nullptr;  ///< The behavior's own field.
  double min = 0.0;         ///< Inclusive range a set must stay in.
  double max = 0.0;
  std::string units;        ///< "m", "m/s", "" for gains...
  std::string description;
};

class ParameterStore {
 public:
  /// Binds `key` to `*value` (which must outlive the store). Refused with a message
  /// for an empty or duplicate key, a null pointer, min > max, or a current value
  /// outside [min, max].
  bool bind(Parameter parameter, std::string* error);

  /// Adds a whole-configuration check run after each set (e.g. a dead zone smaller
  /// than the controlled zone); it returns false and fills the message on failure.
  void add_validator(std::function<bool(std::string*)> validator);

  /// Sets `key` to `value`. Refused, with the value left unchanged, when the key is
  /// unknown, the value is not finite or out of range, or a validator fails.
  /// Allocates nothing unless it fails (the message).
  bool set(std::string_view key, double value, std::string* error);

  /// The current value, or nullopt for an unknown key.
  std::optional<double> get(std::string_view key) const;
  bool contains(std::string_view key) const { return find(key) != nullptr; }

  /// All parameters, sorted by key.
  std::span<const Parameter> parameters() const { return parameters_; }

 private:
  const Parameter* find(std::string_view key) const;
  std::vector<Parameter> parameters_;  // sorted by key
  std::vector<std::function<bool(std::string*)>> validators_;
};

}  // namespace cohort::runtime
