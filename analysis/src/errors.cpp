#include "csd/errors.h"

#include <cstdio>
#include <utility>

namespace csd {

namespace {
std::string locate(const std::string &file, std::size_t line) {
  return line == 0 ? file + ": " : file + ":" + std::to_string(line) + ": ";
}
} // namespace

ParseError::ParseError(std::string file, std::size_t line, const std::string &message)
    : std::runtime_error(locate(file, line) + message), file_(std::move(file)), line_(line) {}

std::string quote_text(std::string_view text, std::size_t max_chars) {
  std::string q = "'";
  for (std::size_t i = 0; i < text.size() && i < max_chars; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      q += static_cast<char>(c);
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      q += hex;
    }
  }
  return q + (text.size() > max_chars ? "'..." : "'");
}

} // namespace csd
