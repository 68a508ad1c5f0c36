#include "csd/tsv.h"

#include "csd/errors.h"

#include <algorithm>

namespace csd {

std::vector<std::string> split_tabs(const std::string &line) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (;;) {
    const auto tab = line.find('\t', from);
    out.push_back(line.substr(from, tab - from));
    if (tab == std::string::npos) return out;
    from = tab + 1;
  }
}

std::vector<TsvRow> read_tsv(std::istream &in, const std::string &source,
                             const std::vector<std::string> &header) {
  std::vector<TsvRow> rows;
  std::string line;
  bool seen_header = false;
  for (std::size_t no = 1; std::getline(in, line); ++no) {
    if (line.empty() || line[0] == '#') continue;
    auto f = split_tabs(line);
    if (!seen_header) {
      if (f != header) {
        std::string names;
        for (const auto &h : header)
          names += " " + h;
        throw ParseError(source, no, "the header is not the tab-separated columns" + names + ".");
      }
      seen_header = true;
      continue;
    }
    if (f.size() != header.size())
      throw ParseError(source, no,
                       "the row has " + std::to_string(f.size()) + " tab-separated fields, not " +
                           std::to_string(header.size()) + ".");
    rows.push_back({no, std::move(f)});
  }
  return rows;
}

} // namespace csd
