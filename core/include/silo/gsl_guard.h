// GSL's default error handler prints a message and calls abort(): inside `csd` that loses the
// file and line of the input, inside LAMMPS (fix stability calls the contact formulas) it kills
// the whole simulation. Every library function that calls GSL holds a GslStatusScope, so GSL
// returns its status codes instead, and turns a failing status into a NumericalError.
#pragma once

#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>

#include <string>

namespace silo {

// Turns GSL's error handler off for the lifetime of the object and puts back whatever handler
// was set before (the caller's, e.g. a LAMMPS plugin's or GSL's default), so the library leaves
// the process as it found it. GSL's handler is process-wide: like any GSL caller, this is not
// safe against other threads changing the handler at the same time.
class GslStatusScope {
 public:
  GslStatusScope() : previous_(gsl_set_error_handler_off()) {}
  ~GslStatusScope() { gsl_set_error_handler(previous_); }
  GslStatusScope(const GslStatusScope &) = delete;
  GslStatusScope &operator=(const GslStatusScope &) = delete;

 private:
  gsl_error_handler_t *previous_;
};

// Throws NumericalError "<what> failed: <GSL's reason> (GSL error <status>); <advice>" unless
// status is GSL_SUCCESS.
void check_gsl(int status, const std::string &what, const std::string &advice);

// The root of fn in [lo, hi], which must bracket a sign change, by GSL's Brent solver: the
// bracket is narrowed to epsabs + epsrel |x| (at most 200 iterations). Holds its own
// GslStatusScope; a GSL failure throws as check_gsl, with `what` and `advice`.
double brent_root(gsl_function &fn, double lo, double hi, double epsabs, double epsrel,
                  const std::string &what, const std::string &advice);

} // namespace silo
