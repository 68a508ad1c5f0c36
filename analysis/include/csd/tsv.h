// The project's tab-separated definition files (inputs/shapes.tsv, thresholds.tsv, series.tsv):
// '#' comment lines, one header line naming the columns, then rows of exactly those fields.
#pragma once

#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace csd {

// The fields of a line, split at every tab (an empty field stays one).
std::vector<std::string> split_tabs(const std::string &line);

struct TsvRow {
  std::size_t line = 0;            // 1-based line number in the file
  std::vector<std::string> fields; // as many as the header's columns
};

// The rows of a definition file whose header must be `header`; ParseError (naming source and
// the line) for another header or a row with another number of fields. Blank lines and lines
// starting with '#' are skipped.
std::vector<TsvRow> read_tsv(std::istream &in, const std::string &source,
                             const std::vector<std::string> &header);

} // namespace csd
