// Typed errors of the analysis library. Every message is a whole sentence that names the file
// (and line, where there is one), what is wrong, and what to do about it.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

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

// An external program (gnuplot) is missing or failed.
class ToolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

} // namespace csd
