// Fast line-oriented reading of text files, plain or gzip-compressed, and the numeric table type
// the readers fill. Lines are handed out as string_views into a large buffer (no per-line
// allocation), numbers are parsed with std::from_chars: this is what makes 1 GB files cheap.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace csd {

// Called now and then with (bytes read so far, file size in bytes) for progress lines.
using Progress = std::function<void(std::uint64_t done, std::uint64_t total)>;

class LineReader {
 public:
  // Opens `path`; gzip is recognised by its magic bytes, not by the file name.
  explicit LineReader(const std::string &path, Progress progress = {});
  ~LineReader();
  LineReader(const LineReader &) = delete;
  LineReader &operator=(const LineReader &) = delete;

  // The next line without its '\n' (and '\r'); false at end of file. The view stays valid until
  // the next call.
  bool next(std::string_view &line);
  // 1-based number of the line last returned.
  std::size_t line_number() const { return line_no_; }
  const std::string &path() const { return path_; }
  // Size of an uncompressed file in bytes, 0 for gzip (unknown until read): lets readers
  // reserve their tables once instead of growing them by copies.
  std::uint64_t plain_size() const;

 private:
  bool refill();
  struct Source;
  std::unique_ptr<Source> src_;
  std::string path_;
  Progress progress_;
  std::vector<char> buf_;
  std::size_t begin_ = 0, end_ = 0;
  bool eof_ = false;
  std::size_t line_no_ = 0;
  std::uint64_t next_report_ = 0;
};

// Splits on blanks (space, tab). Returns the number of tokens written to `out` (at most max);
// more tokens than max are counted in the return value but not written.
std::size_t split_blanks(std::string_view line, std::string_view *out, std::size_t max);

// Parses one token as a finite double. Throws ParseError naming file, line and the 1-based
// column when the token is not a number or is NaN/Inf.
double parse_number(std::string_view token, const std::string &file, std::size_t line,
                    std::size_t column);

// Parses all blank-separated numbers of `line` into `out` (cleared first), with the same errors
// as parse_number. This is the hot loop of every reader.
void parse_numbers(std::string_view line, std::vector<double> &out, const std::string &file,
                   std::size_t line_no);

// Asks the kernel to back [p, p + bytes) with transparent huge pages (Linux madvise; a no-op
// elsewhere or when refused). Used on freshly reserved, untouched table storage: filling 1 GB
// of 4 KiB pages costs ~250k page faults, several seconds on a VM.
void advise_huge_pages(void *p, std::size_t bytes);

// A numeric table: named columns, row-major values, and the source line of every row so that
// later checks (time going backwards...) can still point at the line.
struct Table {
  std::vector<std::string> columns;
  std::vector<double> values;
  std::vector<std::size_t> lines;

  std::size_t rows() const { return lines.size(); }
  double at(std::size_t row, std::size_t col) const { return values[row * columns.size() + col]; }
  std::vector<double> column(std::size_t col) const;
  // Column index from a header name or a 1-based index ("3"); throws ParseError listing the
  // available columns when there is no such column.
  std::size_t find(const std::string &spec, const std::string &file) const;
  // Like find() but returns columns.size() when absent.
  std::size_t find_name(const std::string &name) const;
};

} // namespace csd
