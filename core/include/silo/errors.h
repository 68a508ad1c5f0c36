// Typed errors of the core library (contact formulas, GSL guard), shared with the analysis
// library, which adds its own (csd/errors.h). The LAMMPS styles catch them and report through
// error->all.
#pragma once

#include <stdexcept>
#include <string>

namespace silo {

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

} // namespace silo
