// The report engine: placeholders filled, the rest of the template copied byte for byte, and
// errors that name the template's line.
#include "csd/report.h"

#include "csd/errors.h"

#include "helpers.h"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

using csdtest::expect_error;

namespace {

std::string render(const std::string &text, const csd::Renderers &r) {
  std::istringstream in(text);
  std::ostringstream out;
  csd::render_template(in, out, r, "t.md.in");
  return out.str();
}

} // namespace

// A whole-line placeholder becomes its lines, an inline one its value; the argument is passed;
// '@' that opens no placeholder stays.
TEST(Report, FillsPlaceholders) {
  const csd::Renderers r = {
      {"TABLE", [](const std::string &) { return std::string("| a |\n|---|\n"); }},
      {"N", [](const std::string &) { return std::string("12"); }},
      {"ECHO", [](const std::string &a) { return "<" + a + ">"; }}};
  EXPECT_EQ(render("# T\n@TABLE@\n", r), "# T\n| a |\n|---|\n");
  EXPECT_EQ(render("n = @N@ runs, @N@ again\n", r), "n = 12 runs, 12 again\n");
  EXPECT_EQ(render("@ECHO kn2e8@\n", r), "<kn2e8>\n");
  EXPECT_EQ(render("mail a@b.c or @ 5 @N@\n", r), "mail a@b.c or @ 5 12\n");
  EXPECT_EQ(render("x @lower@ y\n", r), "x @lower@ y\n"); // not a name: left as text
  EXPECT_EQ(render("no newline at the end", r), "no newline at the end\n");
  EXPECT_EQ(render("\n\n", r), "\n\n");
}

TEST(Report, UnknownPlaceholderNamesLine) {
  expect_error<csd::ParseError>([] { render("a\nb @MISSING@\n", {}); },
                                {"t.md.in:2: ", "@MISSING@", "does not fill"});
}

// A renderer's failure carries the template's place; a bad input (InputError, csd's exit
// status 2) stays one.
TEST(Report, RendererErrorNamesLine) {
  const csd::Renderers r = {
      {"BAD", [](const std::string &) -> std::string { throw std::runtime_error("no table."); }},
      {"INPUT", [](const std::string &) -> std::string { throw csd::InputError("no such."); }}};
  expect_error<csd::ParseError>([&] { render("x\ny\n@BAD@\n", r); },
                                {"t.md.in:3: ", "@BAD@ could not be filled: no table."});
  expect_error<csd::InputError>([&] { render("@INPUT a@\n", r); },
                                {"t.md.in:1: ", "@INPUT@ could not be filled: no such."});
}
