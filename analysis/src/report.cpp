// The report engine: placeholders in hand-written prose filled from the committed tables.
#include "csd/report.h"

#include "csd/errors.h"

#include <cctype>
#include <fstream>
#include <istream>
#include <iterator>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace csd {

namespace {

/* ---------------------------------------------------------------------- */
// Whether `s` (between two '@') is a placeholder: NAME, or NAME, one space and an argument.
bool parse_placeholder(const std::string &s, std::string &name, std::string &arg) {
  std::size_t i = 0;
  while (i < s.size() && (std::isupper(static_cast<unsigned char>(s[i])) ||
                          std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '_'))
    ++i;
  if (i == 0 || !std::isupper(static_cast<unsigned char>(s[0]))) return false;
  if (i < s.size() && (s[i] != ' ' || i + 1 == s.size())) return false;
  name = s.substr(0, i);
  arg = i < s.size() ? s.substr(i + 1) : "";
  return true;
}

/* ---------------------------------------------------------------------- */
// One template line with its placeholders filled.
std::string render_line(const std::string &line, const Renderers &renderers,
                        const std::string &file, std::size_t lineno) {
  std::string out;
  std::size_t pos = 0;
  while (pos < line.size()) {
    const std::size_t a = line.find('@', pos);
    const std::size_t b = a == std::string::npos ? a : line.find('@', a + 1);
    if (b == std::string::npos) break;
    std::string name, arg;
    if (!parse_placeholder(line.substr(a + 1, b - a - 1), name, arg)) {
      out += line.substr(pos, b - pos); // the second '@' may open a placeholder
      pos = b;
      continue;
    }
    const auto r = renderers.find(name);
    if (r == renderers.end())
      throw ParseError(file, lineno,
                       "the template asks for @" + name +
                           "@, which this report does not fill: correct the name or add its "
                           "renderer.");
    std::string text;
    try {
      text = r->second(arg);
    } catch (const ParseError &) {
      throw;
    } catch (const InputError &e) { // still the input's fault: the same class, located
      throw InputError(file + ":" + std::to_string(lineno) + ": @" + name +
                       "@ could not be filled: " + e.what());
    } catch (const std::exception &e) {
      throw ParseError(file, lineno, "@" + name + "@ could not be filled: " + e.what());
    }
    out += line.substr(pos, a - pos) + text;
    pos = b + 1;
  }
  out += line.substr(std::min(pos, line.size()));
  if (out.empty() || out.back() != '\n') out += '\n';
  return out;
}

} // namespace

/* ---------------------------------------------------------------------- */
void render_template(std::istream &in, std::ostream &out, const Renderers &renderers,
                     const std::string &name) {
  std::string line;
  std::size_t lineno = 0;
  while (std::getline(in, line))
    out << render_line(line, renderers, name, ++lineno);
}

/* ---------------------------------------------------------------------- */
void render_template_file(const std::string &path, const std::string &out_path,
                          const Renderers &renderers) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "the template cannot be opened: check the path.");
  std::ostringstream text;
  render_template(in, text, renderers, path);
  std::ofstream out(out_path);
  if (!(out << text.str()))
    throw InputError("the report " + out_path + " cannot be written: check the directory.");
}

/* ---------------------------------------------------------------------- */
std::vector<std::string> placeholder_words(const std::string &arg) {
  std::istringstream in(arg);
  return {std::istream_iterator<std::string>(in), {}};
}

} // namespace csd
