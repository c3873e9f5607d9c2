#pragma once
/// Personality sliders (report, section 3): an abstract trait such as
/// Aggressiveness or Wanderlust moves several low-level parameters at once. Reads
/// MissionLab's personality-file format; a robot's CDL may declare its own traits
/// (the generated controller's personality()).

#include "cohort/runtime/params/parameter_store.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace cohort::runtime {

/// One low-level parameter a slider drives.
struct SliderParameter {
  std::string key;
  double base = 0.0;  ///< The value at the slider's middle.
  double inc = 0.0;   ///< How the slider moves it: 1 with it, 0 not at all, -1 against it.
};

struct Slider {
  std::string title;
  std::vector<SliderParameter> parameters;
  /// The slider's position where every parameter is at its base, 0..1: the middle
  /// (0.5) for a personality file; a trait a CDL declares may say another.
  double default_position = 0.5;
};

struct Personality {
  std::vector<Slider> sliders;
  /// The slider titled `title` (case-insensitively), or null.
  const Slider* find(std::string_view title) const;
};

/// Parses a personality file:
///   Number of sliders: N
///   title: T / num_params: K / then K times key: / base: / inc:
/// `#` starts a comment. On error returns false with "file:line:col: error: ...",
/// the line and a caret in `error`.
bool parse_personality(std::string_view text, std::string_view file_name, Personality* out, std::string* error);

/// The value of `parameter` with its slider at `position` (0 = left end, 0.5 = the
/// middle, 1 = right end): base * (1 + inc * (2 * position - 2 * default_position)),
/// which for a personality file's slider (default 0.5) is MissionLab's
/// base * (1 + inc * (2 * position - 1)). So a slider with inc 1 runs its parameter
/// from 0 to twice its base. Position is clamped to [0, 1].
double slider_value(const SliderParameter& parameter, double position, double default_position = 0.5);

/// `file`'s sliders, then those of `declared` (a robot's own) whose titles `file`
/// does not have: a run's personality file wins over what a robot declares, trait
/// by trait (case-insensitively).
Personality merge_personalities(const Personality& file, const Personality& declared);

/// Moves the slider `title` to `position`: sets each parameter it drives in `store`.
/// All or nothing: on an unknown slider or key, or a value the store refuses, nothing
/// is changed and `error` says why.
bool apply_slider(const Personality& personality, std::string_view title, double position, ParameterStore& store,
                  std::string* error);

}  // namespace cohort::runtime
