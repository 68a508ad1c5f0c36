#include "csd/lines.h"

#include "csd/errors.h"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <iomanip>
#include <sstream>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace csd {

namespace {
// Large enough that the per-read cost vanishes, small enough to stay in L2/L3-friendly range.
constexpr std::size_t kChunk = std::size_t{4} << 20;
// Progress is reported every this many bytes.
constexpr std::uint64_t kReportEvery = std::uint64_t{64} << 20;
} // namespace

// Either a plain file descriptor or a zlib stream; both expose "read up to n bytes".
struct LineReader::Source {
  int fd = -1;
  gzFile gz = nullptr;
  std::uint64_t size = 0, done = 0;
  ~Source() {
    if (gz) gzclose(gz);
    if (fd >= 0) ::close(fd);
  }
  long read(char *dst, std::size_t n, const std::string &path) {
    long got;
    if (gz) {
      got = gzread(gz, dst, static_cast<unsigned>(n));
      if (got < 0) {
        int err = 0;
        const char *msg = gzerror(gz, &err);
        throw ParseError(path, 0,
                         std::string("the gzip stream is corrupt (") + msg +
                             "); check the file with `gzip -t` or regenerate it.");
      }
      if (got == 0) {
        // zlib reports a stream cut short (no end-of-stream block or no CRC/size trailer) only
        // as a soft error at the end, and would hand out the data as if complete.
        int err = 0;
        gzerror(gz, &err);
        if (err == Z_BUF_ERROR)
          throw ParseError(path, 0,
                           "the gzip stream ends early (no end-of-data trailer): the file is "
                           "truncated (an interrupted copy or run?); check it with `gzip -t`, "
                           "and recompress or regenerate it.");
      }
      done = static_cast<std::uint64_t>(gzoffset(gz));
    } else {
      got = ::read(fd, dst, n);
      if (got < 0)
        throw ParseError(path, 0, std::string("reading failed: ") + std::strerror(errno) + ".");
      done += static_cast<std::uint64_t>(got);
    }
    return got;
  }
};

LineReader::LineReader(const std::string &path, Progress progress)
    : src_(std::make_unique<Source>()), path_(path), progress_(std::move(progress)) {
  src_->fd = ::open(path.c_str(), O_RDONLY);
  if (src_->fd < 0)
    throw ParseError(path, 0,
                     std::string("cannot open the file (") + std::strerror(errno) +
                         "); check the path and its permissions.");
  struct stat st {};
  if (::fstat(src_->fd, &st) == 0) src_->size = static_cast<std::uint64_t>(st.st_size);
  unsigned char magic[2] = {0, 0};
  const bool is_gz = ::pread(src_->fd, magic, 2, 0) == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
  if (is_gz) {
    src_->gz = gzdopen(src_->fd, "rb");
    if (!src_->gz) throw ParseError(path, 0, "cannot open the gzip stream; is the file complete?");
    src_->fd = -1; // owned by gz now
    gzbuffer(src_->gz, 1u << 20);
  }
  // A small plain file in one small buffer (thousands of tables or fuzz inputs a second); the
  // buffer grows in refill() when a read could fill it.
  buf_.resize(is_gz ? kChunk : std::min<std::uint64_t>(kChunk, src_->size + 1));
}

LineReader::~LineReader() = default;

std::uint64_t LineReader::plain_size() const {
  return src_->gz ? 0 : src_->size;
}

bool LineReader::refill() {
  if (eof_) return false;
  // Keep the unfinished line at the front, grow the buffer if a single line fills it.
  const std::size_t keep = end_ - begin_;
  if (begin_ > 0 && keep > 0) std::memmove(buf_.data(), buf_.data() + begin_, keep);
  begin_ = 0;
  end_ = keep;
  if (buf_.size() - end_ < std::min(kChunk, buf_.size()) / 2) buf_.resize(buf_.size() * 2);
  const long got = src_->read(buf_.data() + end_, buf_.size() - end_, path_);
  if (got == 0) eof_ = true;
  end_ += static_cast<std::size_t>(got);
  if (progress_ && (src_->done >= next_report_ || eof_)) {
    progress_(src_->done, src_->size);
    next_report_ = src_->done + kReportEvery;
  }
  return got > 0;
}

bool LineReader::next(std::string_view &line) {
  for (;;) {
    const char *start = buf_.data() + begin_;
    const void *nl = std::memchr(start, '\n', end_ - begin_);
    if (nl) {
      const auto len = static_cast<std::size_t>(static_cast<const char *>(nl) - start);
      line = std::string_view(start, len);
      begin_ += len + 1;
      break;
    }
    if (!refill()) {
      if (begin_ == end_) return false;
      line = std::string_view(buf_.data() + begin_, end_ - begin_); // last line without '\n'
      begin_ = end_;
      unterminated_ = true;
      break;
    }
  }
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  ++line_no_;
  return true;
}

void LineReader::require_terminated() const {
  if (unterminated_)
    throw ParseError(path_, line_no_,
                     "the file ends inside this line (no end of line): it was cut while being "
                     "written (a run still going, or killed); wait for the run to end, or "
                     "delete the partial line.");
}

std::size_t split_blanks(std::string_view line, std::string_view *out, std::size_t max) {
  std::size_t n = 0, i = 0;
  const std::size_t len = line.size();
  while (true) {
    while (i < len && (line[i] == ' ' || line[i] == '\t'))
      ++i;
    if (i >= len) break;
    const std::size_t b = i;
    while (i < len && line[i] != ' ' && line[i] != '\t')
      ++i;
    if (n < max) out[n] = line.substr(b, i - b);
    ++n;
  }
  return n;
}

namespace {
[[noreturn]] void bad_number(std::string_view token, const std::string &file, std::size_t line,
                             std::size_t column, bool non_finite) {
  if (token.find('\0') != std::string_view::npos)
    throw ParseError(file, line,
                     "column " + std::to_string(column) + " holds a NUL byte (" +
                         quote_text(token) +
                         "); the file is corrupt (a crash or a full disk while it was written?): "
                         "delete the line and those after it, or rerun.");
  const std::string what = non_finite ? "is not finite" : "is not a number";
  throw ParseError(file, line,
                   "column " + std::to_string(column) + " holds " + quote_text(token) + ", which " +
                       what +
                       (non_finite ? "; the simulation produced NaN/Inf (check the time step "
                                     "with `csd stability`) or the output is corrupt."
                                   : "; the line is truncated or not LAMMPS output: repair or "
                                     "delete it."));
}
} // namespace

double parse_number(std::string_view token, const std::string &file, std::size_t line,
                    std::size_t column) {
  const char *b = token.data();
  const char *e = b + token.size();
  if (b != e && *b == '+') ++b; // from_chars rejects a leading '+', C printf may write one
  double v = 0;
  const auto res = std::from_chars(b, e, v);
  if (res.ec != std::errc() || res.ptr != e) {
    // from_chars reports out-of-range for 1e-400 etc.; LAMMPS never writes those, treat as bad.
    bad_number(token, file, line, column, false);
  }
  if (!std::isfinite(v)) bad_number(token, file, line, column, true);
  return v;
}

long parse_integer(std::string_view token, const std::string &file, std::size_t line,
                   std::size_t column) {
  const char *b = token.data();
  const char *e = b + token.size();
  if (b != e && *b == '+') ++b;
  long v = 0;
  const auto res = std::from_chars(b, e, v);
  if (res.ec != std::errc() || res.ptr != e)
    throw ParseError(file, line,
                     "column " + std::to_string(column) + " holds " + quote_text(token) +
                         ", which is not an integer" +
                         (res.ec == std::errc::result_out_of_range ? " in range" : "") +
                         "; repair the line or regenerate the file.");
  return v;
}

void parse_numbers(std::string_view line, std::vector<double> &out, const std::string &file,
                   std::size_t line_no) {
  out.clear();
  const char *p = line.data();
  const char *const e = p + line.size();
  std::size_t column = 0;
  while (true) {
    while (p < e && (*p == ' ' || *p == '\t'))
      ++p;
    if (p >= e) break;
    ++column;
    const char *tok = p;
    if (*p == '+') ++p;
    double v = 0;
    const auto res = std::from_chars(p, e, v);
    const char *end = res.ptr;
    const bool at_blank = end == e || *end == ' ' || *end == '\t';
    if (res.ec != std::errc() || !at_blank || !std::isfinite(v)) {
      const char *te = tok;
      while (te < e && *te != ' ' && *te != '\t')
        ++te;
      parse_number(std::string_view(tok, static_cast<std::size_t>(te - tok)), file, line_no,
                   column); // throws with the right message
    }
    out.push_back(v);
    p = end;
  }
}

void advise_huge_pages(void *p, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto b = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
  const auto e = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kHuge - 1);
  if (e > b) ::madvise(reinterpret_cast<void *>(b), e - b, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

void check_repeat(const Table &first, std::size_t first_row, const Table &repeat,
                  std::size_t repeat_row, const std::string &path) {
  for (std::size_t c = 0; c < first.columns.size(); ++c) {
    const double a = first.at(first_row, c), b = repeat.at(repeat_row, c);
    if (std::fabs(a - b) <= kRepeatTolerance * std::max(std::fabs(a), std::fabs(b))) continue;
    std::ostringstream o;
    o << std::setprecision(12) << "this row repeats the output step of line "
      << first.lines[first_row] << " (" << first.columns[0] << " " << first.at(first_row, 0)
      << ") with other values (" << first.columns[c] << ": " << b << " here, " << a
      << " there): two runs share the step (a rerun appended to the file, or a restart from an "
         "earlier step?); keep the rows of one run only.";
    throw ParseError(path, repeat.lines[repeat_row], o.str());
  }
}

std::vector<double> Table::column(std::size_t col) const {
  std::vector<double> c(rows());
  const std::size_t nc = columns.size();
  for (std::size_t r = 0; r < c.size(); ++r)
    c[r] = values[r * nc + col];
  return c;
}

std::size_t Table::find_name(const std::string &name) const {
  return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) -
                                  columns.begin());
}

std::size_t Table::find(const std::string &spec, const std::string &file) const {
  std::string list;
  for (std::size_t i = 0; i < columns.size(); ++i)
    list += (i ? ", " : "") + std::to_string(i + 1) + ":" + columns[i];
  std::size_t idx = 0;
  const auto res = std::from_chars(spec.data(), spec.data() + spec.size(), idx);
  if (res.ec == std::errc() && res.ptr == spec.data() + spec.size()) {
    if (idx >= 1 && idx <= columns.size()) return idx - 1;
    throw ParseError(file, 0,
                     "column index " + spec + " is out of range: the file has " +
                         std::to_string(columns.size()) + " columns (" + list +
                         "); give a 1-based index or a header name.");
  }
  const std::size_t i = find_name(spec);
  if (i == columns.size())
    throw ParseError(file, 0,
                     "there is no column named '" + spec + "'; the columns are " + list +
                         ". Choose one by name or 1-based index.");
  return i;
}

} // namespace csd
