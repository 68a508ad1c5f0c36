// Typed errors of the analysis library. Every message is a whole sentence that names the file
// (and line, where there is one), what is wrong, and what to do about it.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace csd {

// A file could not be read or its content is malformed (a bad line, a missing column, NaN...).
class ParseError : public std::runtime_error {
 public:
  // line = 0 means "the file as a whole" (e.g. it cannot be opened or has no data).
  ParseError(std::string file, std::size_t line, const std::string &message);
  const std::string &file() const { return file_; }
  std::size_t line() const { return line_; }

 private:
  std::string file_;
  std::size_t line_;
};

// An argument or option value that cannot be used (unknown shape name, negative stiffness...).
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Data that parse but cannot give the requested estimate (too few points, no outflow...).
class AnalysisError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A GSL routine reported an error status (see gsl_guard.h): the numbers given to it cannot be
// handled (a stiff or singular problem, an iteration that did not converge).
class NumericalError : public AnalysisError {
 public:
  NumericalError(const std::string &message, int status);
  int status() const { return status_; } // the GSL error code (gsl_errno.h)

 private:
  int status_;
};

// An external program (gnuplot) is missing or failed.
class ToolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Text from a file, quoted for a message: bytes that would not print (NUL, other control
// characters, bytes >= 0x80) as \xHH, so that a NUL cannot end the message early and binary
// junk cannot garble the terminal; longer than max_chars is cut with "...".
std::string quote_text(std::string_view text, std::size_t max_chars = 60);

} // namespace csd
