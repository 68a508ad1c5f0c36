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
  // Whether the line last returned ended the file without a '\n'. LAMMPS ends every line it
  // writes: such a line was cut while being written (a run still going, or killed).
  bool unterminated() const { return unterminated_; }
  // Throws ParseError for an unterminated line: a cut line can still parse, with its last
  // number shortened ("1.2345" read as "1.2"), so the series readers refuse it.
  void require_terminated() const;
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
  bool unterminated_ = false;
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

// The largest count (atoms, rows) a file may announce: every integer up to it is exact as a
// double, and converting a larger number to an integer type would be undefined.
constexpr double kMaxCount = 9007199254740992.0; // 2^53

// Parses one token as an integer (a seed, a count), with the same kind of ParseError.
long parse_integer(std::string_view token, const std::string &file, std::size_t line,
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

// A row that repeats the output step of an earlier one (a fix redefined at the start of the next
// run writes the step the previous run ended with once more) must hold the same values, to
// kRepeatTolerance relative (the last digit of LAMMPS's default "%g" output, 6 digits); the
// repeat is then dropped. Different values mean two runs share the step (a rerun appended to the
// file, a restart from an earlier step): throws ParseError at the repeat's line naming both
// lines and the first column that differs.
constexpr double kRepeatTolerance = 1e-5;
void check_repeat(const Table &first, std::size_t first_row, const Table &repeat,
                  std::size_t repeat_row, const std::string &path);

} // namespace csd
