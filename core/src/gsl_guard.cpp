#include "silo/gsl_guard.h"

#include "silo/errors.h"

#include <gsl/gsl_roots.h>

#include <memory>

namespace silo {

void check_gsl(int status, const std::string &what, const std::string &advice) {
  if (status == GSL_SUCCESS) return;
  throw NumericalError(what + " failed: " + gsl_strerror(status) + " (GSL error " +
                           std::to_string(status) + "); " + advice,
                       status);
}

double brent_root(gsl_function &fn, double lo, double hi, double epsabs, double epsrel,
                  const std::string &what, const std::string &advice) {
  const GslStatusScope gsl;
  std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> s(
      gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
  if (!s) check_gsl(GSL_ENOMEM, what, "out of memory.");
  check_gsl(gsl_root_fsolver_set(s.get(), &fn, lo, hi), what, advice);
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    check_gsl(gsl_root_fsolver_iterate(s.get()), what, advice);
    x = gsl_root_fsolver_root(s.get());
    if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s.get()), gsl_root_fsolver_x_upper(s.get()),
                               epsabs, epsrel) == GSL_SUCCESS)
      break;
  }
  return x;
}

} // namespace silo
