#include "silo/errors.h"

namespace silo {

NumericalError::NumericalError(const std::string &message, int status)
    : AnalysisError(message), status_(status) {}

} // namespace silo
