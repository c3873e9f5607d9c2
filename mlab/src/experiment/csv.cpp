#include "cohort/mlab/experiment/csv.hpp"

#include "cohort/support/format_number.hpp"
#include "cohort/support/parse_number.hpp"

#include <cmath>
#include <limits>

namespace cohort::mlab {

std::string csv_number(double value) { return std::isnan(value) ? "" : support::shortest_number(value); }

double csv_value(const std::string& cell) {
  double x = 0.0;
  return support::parse_finite_number(cell, &x) ? x : std::numeric_limits<double>::quiet_NaN();
}

void write_csv_row(const std::vector<std::string>& cells, std::ostream& out) {
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) out << ',';
    const std::string& c = cells[i];
    if (c.find_first_of(",\"\r\n") == std::string::npos) {
      out << c;
      continue;
    }
    out << '"';
    for (const char ch : c) {
      if (ch == '"') out << '"';
      out << ch;
    }
    out << '"';
  }
  out << '\n';
}

bool read_csv_row(std::istream& in, std::vector<std::string>* cells) {
  cells->clear();
  if (in.peek() == std::char_traits<char>::eof()) return false;
  std::string cell;
  bool quoted = false;
  for (int c = in.get(); c != std::char_traits<char>::eof(); c = in.get()) {
    const char ch = static_cast<char>(c);
    if (quoted) {
      if (ch != '"') cell += ch;
      else if (in.peek() == '"') cell += static_cast<char>(in.get());
      else quoted = false;
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      cells->push_back(std::move(cell));
      cell.clear();
    } else if (ch == '\n') {
      break;
    } else if (ch != '\r') {
      cell += ch;
    }
  }
  cells->push_back(std::move(cell));
  return true;
}

}  // namespace cohort::mlab
