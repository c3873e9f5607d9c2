#include "cohort/runtime/params/personality.hpp"

#include "cohort/support/diagnostic.hpp"
#include "cohort/support/parse_number.hpp"
#include "cohort/support/text.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace cohort::runtime {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// One "name: value" line, with the columns of both parts.
struct Field {
  std::string_view name, value;
  int line = 0, name_column = 1, value_column = 1;
};

class Reader {
 public:
  Reader(std::string_view text, std::string_view file) : text_(text), file_(file) {}

  // The next field, skipping blank and comment lines; nullopt at the end or on error.
  std::optional<Field> next() {
    while (pos_ < text_.size()) {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      const std::string_view raw = text_.substr(pos_, end - pos_);
      pos_ = end < text_.size() ? end + 1 : end;
      ++line_;
      last_line_ = line_;
      std::string_view body = raw.substr(0, std::min(raw.find('#'), raw.size()));
      if (trim(body).empty()) continue;
      const std::size_t colon = body.find(':');
      const int first = column_of(trim(body).data() - raw.data());
      if (colon == std::string_view::npos) {
        fail(line_, first, "expected 'name: value'");
        return std::nullopt;
      }
      Field f;
      f.line = line_;
      f.name = trim(body.substr(0, colon));
      f.value = trim(body.substr(colon + 1));
      f.name_column = first;
      f.value_column = f.value.empty() ? static_cast<int>(colon) + 2 : column_of(f.value.data() - raw.data());
      return f;
    }
    return std::nullopt;
  }

  void fail(int line, int column, const std::string& message) {
    if (error_.empty()) error_ = support::render_diagnostic({file_, line, column}, "error", message, text_);
  }
  // An error at the end of the file: on its last line, after its last character.
  void fail_at_end(const std::string& message) {
    const int line = std::max(last_line_, 1);
    fail(line, static_cast<int>(line_text(line).size()) + 1, message);
  }
  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }

 private:
  static int column_of(std::ptrdiff_t offset) { return static_cast<int>(offset) + 1; }
  std::string_view line_text(int line) const {
    std::size_t start = 0;
    for (int l = 1; l < line; ++l) start = text_.find('\n', start) + 1;
    std::size_t end = text_.find('\n', start);
    return trim(text_.substr(start, (end == std::string_view::npos ? text_.size() : end) - start));
  }

  std::string_view text_, file_;
  std::size_t pos_ = 0;
  int line_ = 0, last_line_ = 0;
  std::string error_;
};

// Reads the field `name` expected next.
std::optional<Field> expect(Reader& r, std::string_view name, std::string_view context) {
  auto f = r.next();
  if (!f) {
    if (!r.failed()) r.fail_at_end("file ends where '" + std::string(name) + ":' was expected " + std::string(context));
    return std::nullopt;
  }
  if (!support::same_text_ignoring_case(f->name, name)) {
    r.fail(f->line, f->name_column,
           "expected '" + std::string(name) + ":' " + std::string(context) + ", found '" + std::string(f->name) + "'");
    return std::nullopt;
  }
  if (f->value.empty()) {
    r.fail(f->line, f->value_column, "'" + std::string(name) + ":' has no value");
    return std::nullopt;
  }
  return f;
}

std::optional<double> number(Reader& r, const Field& f) {
  // A personality file's numbers take no '+', as MissionLab wrote them.
  double v = 0.0;
  if (!support::parse_finite_number(f.value, &v, support::PlusSign::refused)) {
    r.fail(f.line, f.value_column, "'" + std::string(f.value) + "' is not a number");
    return std::nullopt;
  }
  return v;
}

std::optional<int> count(Reader& r, const Field& f) {
  auto v = number(r, f);
  if (!v) return std::nullopt;
  if (*v < 0 || *v != std::floor(*v) || *v > 10000) {
    r.fail(f.line, f.value_column, "'" + std::string(f.value) + "' is not a count (a whole number from 0)");
    return std::nullopt;
  }
  return static_cast<int>(*v);
}

}  // namespace

const Slider* Personality::find(std::string_view title) const {
  for (const auto& s : sliders)
    if (support::same_text_ignoring_case(s.title, title)) return &s;
  return nullptr;
}

bool parse_personality(std::string_view text, std::string_view file_name, Personality* out, std::string* error) {
  Reader r(text, file_name);
  Personality result;
  auto parse = [&]() -> bool {
    auto header = expect(r, "Number of sliders", "at the start of a personality file");
    if (!header) return false;
    auto sliders = count(r, *header);
    if (!sliders) return false;
    for (int s = 0; s < *sliders; ++s) {
      const std::string where = "for slider " + std::to_string(s + 1) + " of " + std::to_string(*sliders);
      auto title = expect(r, "title", where);
      if (!title) return false;
      if (result.find(title->value)) {
        r.fail(title->line, title->value_column, "slider '" + std::string(title->value) + "' is defined twice");
        return false;
      }
      Slider slider;
      slider.title = std::string(title->value);
      auto num = expect(r, "num_params", "after title '" + slider.title + "'");
      if (!num) return false;
      auto params = count(r, *num);
      if (!params) return false;
      for (int p = 0; p < *params; ++p) {
        const std::string in = "for parameter " + std::to_string(p + 1) + " of slider '" + slider.title + "'";
        auto key = expect(r, "key", in);
        if (!key) return false;
        auto base = expect(r, "base", in);
        if (!base) return false;
        auto base_value = number(r, *base);
        if (!base_value) return false;
        auto inc = expect(r, "inc", in);
        if (!inc) return false;
        auto inc_value = number(r, *inc);
        if (!inc_value) return false;
        slider.parameters.push_back({std::string(key->value), *base_value, *inc_value});
      }
      result.sliders.push_back(std::move(slider));
    }
    if (auto extra = r.next()) {
      r.fail(extra->line, extra->name_column,
             "unexpected '" + std::string(extra->name) + "' after the " + std::to_string(*sliders) +
                 " slider(s) the file announces");
      return false;
    }
    return !r.failed();
  };
  if (!parse()) {
    if (error) *error = r.error();
    return false;
  }
  *out = std::move(result);
  return true;
}

double slider_value(const SliderParameter& p, double position, double default_position) {
  const double x = std::isfinite(position) ? std::clamp(position, 0.0, 1.0) : default_position;
  return p.base * (1.0 + p.inc * (2.0 * x - 2.0 * default_position));
}

Personality merge_personalities(const Personality& file, const Personality& declared) {
  Personality merged = file;
  for (const auto& slider : declared.sliders)
    if (file.find(slider.title) == nullptr) merged.sliders.push_back(slider);
  return merged;
}

bool apply_slider(const Personality& personality, std::string_view title, double position, ParameterStore& store,
                  std::string* error) {
  const Slider* slider = personality.find(title);
  if (slider == nullptr) {
    if (error) *error = "unknown personality slider '" + std::string(title) + "'";
    return false;
  }
  for (const auto& p : slider->parameters) {
    if (!store.contains(p.key)) {
      if (error) *error = "slider '" + slider->title + "' drives unknown parameter " + p.key;
      return false;
    }
  }
  std::vector<double> old;
  old.reserve(slider->parameters.size());
  for (std::size_t i = 0; i < slider->parameters.size(); ++i) {
    const auto& p = slider->parameters[i];
    old.push_back(*store.get(p.key));
    if (!store.set(p.key, slider_value(p, position, slider->default_position), error)) {
      // Undo in reverse order: each step returns to a state that was valid before.
      for (std::size_t j = i; j-- > 0;) store.set(slider->parameters[j].key, old[j], nullptr);
      if (error) *error = "slider '" + slider->title + "': " + *error;
      return false;
    }
  }
  return true;
}

}  // namespace cohort::runtime
