// Typed errors of the analysis library. Every message is a whole sentence that names the file
// (and line, where there is one), what is wrong, and what to do about it.
#pragma once

#include "silo/errors.h"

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

// InputError, AnalysisError and NumericalError (a GSL failure) are the core library's.
using silo::AnalysisError;
using silo::InputError;
using silo::NumericalError;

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
