#include "silo/gsl_guard.h"

#include "silo/errors.h"

namespace silo {

void check_gsl(int status, const std::string &what, const std::string &advice) {
  if (status == GSL_SUCCESS) return;
  throw NumericalError(what + " failed: " + gsl_strerror(status) + " (GSL error " +
                           std::to_string(status) + "); " + advice,
                       status);
}

} // namespace silo
