// CSV files for scripts and spreadsheets: a header of column names, then one row per line.
#pragma once

#include <ostream>

#include "clik.hpp"

namespace kinelab {

/// The CLIK log as CSV with 10 significant digits: tracking errors of 1e-9 m stay legible next to
/// metre-scale positions.
void writeClikCsv(const ClikLog& log, std::ostream& out);

}  // namespace kinelab
