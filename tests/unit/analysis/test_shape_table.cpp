// The shapes file (inputs/shapes.tsv): its parser, the table csd carries, in.silo's shape table.
#include "csd/shapes.h"

#include "csd/table.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using csdtest::expect_error;

namespace {

const std::string kHeader = "name\tstyle\twidth\theight\tpaper\tlabel\ttable1\texp\texp_err\tsim\t"
                            "sim_err\n";

csd::ShapeTable parse(const std::string &text) {
  std::istringstream in(text);
  return csd::parse_shapes(in, "fixture.tsv");
}

} // namespace

TEST(ShapeTable, BuiltInTableIsTheSourceFile) {
  const auto file = csd::read_shapes(std::string(CSD_SOURCE_DIR) + "/inputs/shapes.tsv");
  const auto &built = csd::shapes();
  ASSERT_EQ(built.shapes.size(), file.shapes.size()) << "rebuild after editing shapes.tsv";
  for (std::size_t i = 0; i < file.shapes.size(); ++i) {
    EXPECT_EQ(built.shapes[i].name, file.shapes[i].name);
    EXPECT_EQ(built.shapes[i].label, file.shapes[i].label);
  }
  const csd::Shape *e = built.find("ellipse2");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->style, "ellipse");
  EXPECT_EQ(e->height, "4.62*3.146+${ell_centres}");
  EXPECT_EQ(e->table1, 5);
  EXPECT_TRUE(std::isnan(e->csd.experiment));
  EXPECT_EQ(e->csd.simulation, 0.302);
  EXPECT_FALSE(built.find("unknown"));
  EXPECT_EQ(csd::shape_names(built),
            "circle, triangle, itriangle, bar6, bar8, bar10, ellipse1, ellipse2, none (the "
            "paper's) or bar4, bar12, square, diamond");
}

TEST(ShapeTable, ParsesAFixtureWithANewShape) {
  const auto t = parse("# a comment\n" + kHeader +
                       "circle\tcircle\t8\t8\tyes\tCircle\t1\t0.353\t0.005\t0.361\t0.0097\n\n"
                       "disc6\tcircle\t6\t6\tno\tDisc ($6d$)\t-\t-\t-\t-\t-\n");
  ASSERT_EQ(t.shapes.size(), 2u);
  EXPECT_EQ(t.shapes[0].csd.simulation_err, 0.0097);
  EXPECT_EQ(t.shapes[1].label, "Disc ($6d$)");
  EXPECT_EQ(t.shapes[1].table1, 0);
  EXPECT_EQ(csd::shape_names(t), "circle (the paper's) or disc6");
  const auto lmp = csd::shapes_lammps(t);
  EXPECT_NE(lmp.find("if \"${shape} == disc6\"  then \"variable ostyle string circle\" "
                     "\"variable ow equal 6\" \"variable oh equal 6\"\n"),
            std::string::npos)
      << lmp;
  EXPECT_LT(lmp.find("== circle"), lmp.find("# beyond the paper\n"));
  EXPECT_LT(lmp.find("# beyond the paper\n"), lmp.find("== disc6"));
  EXPECT_NE(lmp.find("'ERROR: unknown shape ${shape} (circle; beyond the paper: disc6)'"),
            std::string::npos)
      << lmp;
}

TEST(ShapeTable, RefusesBadFiles) {
  const std::string row = "circle\tcircle\t8\t8\tyes\tCircle\t1\t0.353\t0.005\t0.361\t0.0097\n";
  expect_error<csd::ParseError>([] { parse("name\tstyle\n"); }, {"fixture.tsv:1:", "header"});
  expect_error<csd::ParseError>([] { parse(kHeader); }, {"no shape"});
  expect_error<csd::ParseError>([&] { parse(kHeader + "circle\tcircle\t8\n"); },
                                {"fixture.tsv:2:", "3 tab-separated fields, not 11"});
  expect_error<csd::ParseError>([&] { parse(kHeader + row + row); },
                                {"fixture.tsv:3:", "'circle' is listed twice"});
  expect_error<csd::ParseError>(
      [&] { parse(kHeader + "unknown\tcircle\t8\t8\tno\tU\t-\t-\t-\t-\t-\n"); }, {"not a name"});
  expect_error<csd::ParseError>(
      [&] { parse(kHeader + "a\tcircle\t8 + 1\t8\tno\tA\t-\t-\t-\t-\t-\n"); }, {"one word"});
  expect_error<csd::ParseError>(
      [&] { parse(kHeader + "a\tcircle\t8\t8\tmaybe\tA\t-\t-\t-\t-\t-\n"); }, {"yes or no"});
  expect_error<csd::ParseError>(
      [&] { parse(kHeader + "a\tcircle\t8\t8\tno\tA\t1\t-\t-\t0.3\t-\n"); }, {"without its error"});
  expect_error<csd::ParseError>(
      [&] { parse(kHeader + "a\tcircle\t8\t8\tno\tA\t-\t-\t-\t0.3\t0.01\n"); },
      {"exactly when it has a Table I row"});
  expect_error<csd::ParseError>(
      [&] { parse(kHeader + row + "a\tcircle\t8\t8\tno\tA\t1\t-\t-\t0.3\t0.01\n"); },
      {"Table I row 1 of another shape"});
  expect_error<csd::ParseError>(
      [&] { parse(kHeader + "a\tcircle\t8\t8\tno\tA\t1\t-\t-\tx\t0.01\n"); }, {"neither a number"});
  expect_error<csd::ParseError>([] { csd::read_shapes("/nonexistent/shapes.tsv"); },
                                {"/nonexistent/shapes.tsv", "cannot be opened"});
}

TEST(ShapeTable, SplicesTheTableIntoAnInput) {
  const auto t = parse(kHeader + "circle\tcircle\t8\t8\tyes\tCircle\t-\t-\t-\t-\t-\n");
  const auto table = csd::shapes_lammps(t);
  const auto end = table.substr(table.rfind('\n', table.size() - 2) + 1);
  const auto begin = table.substr(0, table.find('\n') + 1);
  const std::string in = "before\n" + begin + "stale line\n" + end + "after\n";
  EXPECT_EQ(csd::splice_lammps(in, t, "in.x"), "before\n" + table + "after\n");
  EXPECT_EQ(csd::splice_lammps(csd::splice_lammps(in, t, "in.x"), t, "in.x"),
            "before\n" + table + "after\n");
  expect_error<csd::InputError>([&] { csd::splice_lammps("before\n" + begin, t, "in.x"); },
                                {"in.x has no generated shape table"});
  expect_error<csd::InputError>([&] { csd::splice_lammps(end + begin, t, "in.x"); },
                                {"in.x has no generated shape table"});
}
