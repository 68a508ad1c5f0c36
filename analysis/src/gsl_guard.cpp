#include "csd/gsl_guard.h"

#include "csd/errors.h"

namespace csd {

void check_gsl(int status, const std::string &what, const std::string &advice) {
  if (status == GSL_SUCCESS) return;
  throw NumericalError(what + " failed: " + gsl_strerror(status) + " (GSL error " +
                           std::to_string(status) + "); " + advice,
                       status);
}

} // namespace csd
