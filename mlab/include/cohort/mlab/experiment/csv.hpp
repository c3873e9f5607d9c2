#pragma once
/// The CSV files of scores and experiments (RFC 4180): written, and read back (an
/// experiment that resumes reads the rows it has).

#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace cohort::mlab {

/// A number as a cell: exact (support::shortest_number); "" for NaN.
std::string csv_number(double value);

/// A cell as a number: NaN for "" or for anything that is not a finite number.
double csv_value(const std::string& cell);

/// One row: cells joined by ',', a cell with ',', '"' or a line break quoted.
void write_csv_row(const std::vector<std::string>& cells, std::ostream& out);

/// Reads the next row into `cells`; false at the end of input. A quoted cell may hold
/// ',', '""' and line breaks.
bool read_csv_row(std::istream& in, std::vector<std::string>* cells);

}  // namespace cohort::mlab
