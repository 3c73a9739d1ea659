// CSV files for scripts and spreadsheets.
#include "csv_export.hpp"

#include "decimal_text.hpp"

#include <charconv>

namespace kinelab {

void writeClikCsv(const ClikLog& log, std::ostream& out) {
  for (std::size_t c = 0; c < log.columns.size(); ++c) out << (c ? "," : "") << log.columns[c];
  out << '\n';
  // to_chars (formatDouble) into one buffer per row: a million-row log is tens of millions of numbers, and
  // snprintf took most of the command's time.
  std::string line;
  char number[32];
  for (int r = 0; r < log.rows; ++r) {
    line.clear();
    for (std::size_t c = 0; c < log.columns.size(); ++c) {
      if (c) line += ',';
      const auto end = formatDouble(number, number + sizeof number, log.at(r, static_cast<int>(c)), 10);
      line.append(number, end.ptr);
    }
    line += '\n';
    out << line;
  }
}

}  // namespace kinelab
