// Reports from templates: prose written by hand with placeholders that the committed tables fill,
// so that no number in a report is typed by hand. One engine for every report of the project.
#pragma once

#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace csd {

// What fills a placeholder: the text of its argument ("" when it has none), whole lines or one
// value. A renderer that fails throws (InputError, ParseError, ...); the template's name and line
// are added to the message.
using Renderer = std::function<std::string(const std::string &arg)>;
using Renderers = std::map<std::string, Renderer>;

// Copies `in` to `out`, replacing every placeholder @NAME@ or @NAME ARG@ (NAME of capitals,
// digits and '_', ARG up to the next '@') by renderers.at(NAME)(ARG). A placeholder alone on its
// line is replaced with the line; a renderer's output that does not end in a newline gets one
// there. Text between '@'s that is not a placeholder (an e-mail address, "@ 5") is kept as it
// is. Throws ParseError naming `name` and the line for a placeholder without a renderer.
void render_template(std::istream &in, std::ostream &out, const Renderers &renderers,
                     const std::string &name);

// A placeholder's argument split at white space: the words every renderer reads.
std::vector<std::string> placeholder_words(const std::string &arg);

// The same as render_template, reading the template from the file `path` and writing the report to
// `out_path` (written whole once every placeholder is filled: a failure leaves no half report).
void render_template_file(const std::string &path, const std::string &out_path,
                          const Renderers &renderers);

} // namespace csd
