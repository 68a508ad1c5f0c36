#include "csd/errors.h"

#include <utility>

namespace csd {

namespace {
std::string locate(const std::string &file, std::size_t line) {
  return line == 0 ? file + ": " : file + ":" + std::to_string(line) + ": ";
}
} // namespace

ParseError::ParseError(std::string file, std::size_t line, const std::string &message)
    : std::runtime_error(locate(file, line) + message), file_(std::move(file)), line_(line) {}

} // namespace csd
