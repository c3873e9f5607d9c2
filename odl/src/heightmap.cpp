#include "cohort/odl/heightmap.hpp"

#include "cohort/odl/diagnostic_kinds.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/parse_number.hpp"
#include "cohort/support/quote.hpp"

#include <filesystem>

namespace cohort::odl {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// The numbers of one line, a `--` comment removed; false (with `*bad`) on a word that
// is not a finite number.
bool numbers_of(std::string_view line, std::vector<double>* out, std::string_view* bad) {
  if (const auto comment = line.find("--"); comment != std::string_view::npos) line = line.substr(0, comment);
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (start == i) break;
    const std::string_view word = line.substr(start, i - start);
    double v = 0.0;
    if (!support::parse_finite_number(word, &v)) {
      *bad = word;
      return false;
    }
    out->push_back(v);
  }
  return true;
}

}  // namespace

bool parse_heightmap(std::string_view text, Heightmap* out, std::string* problem) {
  out->rows = 0;
  out->columns = 0;
  out->heights_m.clear();
  std::vector<double> heights;
  int rows = 0;
  std::size_t columns = 0;
  int first_row_line = 0;
  int line_number = 0;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    ++line_number;
    std::vector<double> row;
    std::string_view bad;
    if (!numbers_of(text.substr(at, end - at), &row, &bad)) {
      *problem = "line " + std::to_string(line_number) + " has '" + support::shortened(bad) + "', not a number";
      return false;
    }
    if (!row.empty()) {
      if (rows == 0) {
        columns = row.size();
        first_row_line = line_number;
      } else if (row.size() != columns) {
        *problem = "line " + std::to_string(line_number) + " has " + std::to_string(row.size()) +
                   " heights, line " + std::to_string(first_row_line) + " has " + std::to_string(columns);
        return false;
      }
      ++rows;
      heights.insert(heights.end(), row.begin(), row.end());
    }
    at = end + 1;
  }
  if (rows < 2 || columns < 2) {
    *problem = "it holds " + std::to_string(rows) + " rows of " + std::to_string(columns) +
               " heights; a grid needs at least 2 x 2";
    return false;
  }
  for (double& h : heights) h *= out->scale;
  out->rows = rows;
  out->columns = static_cast<int>(columns);
  out->heights_m = std::move(heights);
  return true;
}

std::string folder_of(const std::string& path) { return std::filesystem::path(path).parent_path().string(); }

void load_heightmap(Overlay* overlay, const std::string& folder, support::Diagnostics& diags,
                    const ReadFileFn& read) {
  if (!overlay->heightmap) return;
  Heightmap& h = *overlay->heightmap;
  const std::filesystem::path written(h.file);
  const std::string path = written.is_absolute() || folder.empty() ? h.file : (std::filesystem::path(folder) / written).string();
  const support::SourceLocation where{overlay->file, h.line, h.column};
  std::string text, reason;
  if (!read(path, &text, &reason)) {
    diags.report(kinds::missing_heightmap, where,
                 "heightmap '" + h.file + "' is not there (" + reason + "): the terrain is not drawn");
    return;
  }
  std::string problem;
  if (!parse_heightmap(text, &h, &problem))
    diags.report(kinds::bad_heightmap, where,
                 "heightmap '" + h.file + "' is not a grid of heights: " + problem + "; the terrain is not drawn");
}

}  // namespace cohort::odl
