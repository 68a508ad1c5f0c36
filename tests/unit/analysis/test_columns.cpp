// The series columns file (inputs/series.tsv): its parser, the column defaults csd takes from
// it and in.silo's generated column block.
#include "csd/columns.h"
#include "csd/errors.h"
#include "csd/run.h"
#include "csd/series.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

using csdtest::expect_error;

namespace {

const std::string kHeader = "role\tcolumn\tnone\tunit\tmeaning\n";
// a schema with other names than in.silo's, one row a line
const std::vector<std::string> kRows = {"time\tv_t\t-\tsqrt(d/g)\ttime\n",
                                        "count\tf_n[1]\t-\tgrains\tcounted\n",
                                        "mass\tf_n[2]\t-\trho d^3\tmass\n",
                                        "force_x\tf_o[1]\tv_zx\trho d^3 g\tFx\n",
                                        "force\tf_o[2]\tv_zy\trho d^3 g\tFy\n",
                                        "torque\tf_o[3]\tv_zt\trho d^3 g d\tT\n",
                                        "contacts\tf_o[4]\tv_zc\tgrains\tcontacts\n",
                                        "surface\tv_h\t-\td\tsurface\n"};

// The fixture's rows in the order `order` (indices into kRows), `extra` appended.
std::string rows(const std::vector<std::size_t> &order, const std::string &extra = "") {
  std::string out = kHeader;
  for (const auto i : order)
    out += kRows[i];
  return out + extra;
}
const std::vector<std::size_t> kAll = {0, 1, 2, 3, 4, 5, 6, 7};

csd::SeriesSchema parse(const std::string &text) {
  std::istringstream in(text);
  return csd::parse_series_schema(in, "fixture.tsv");
}

const csd::SeriesColumn &role(const csd::SeriesSchema &s, const std::string &r) {
  for (const auto &c : s.columns)
    if (c.role == r) return c;
  throw std::out_of_range("no role " + r);
}

} // namespace

// csd's defaults are the columns of the file in the source tree: the build carries its copy.
TEST(SeriesColumns, BuiltInSchemaIsTheSourceFileAndCsdsDefaults) {
  const auto file = csd::read_series_schema(std::string(CSD_SOURCE_DIR) + "/inputs/series.tsv");
  const auto &built = csd::series_schema();
  ASSERT_EQ(built.columns.size(), file.columns.size()) << "rebuild after editing series.tsv";
  for (std::size_t i = 0; i < file.columns.size(); ++i) {
    EXPECT_EQ(built.columns[i].role, file.columns[i].role);
    EXPECT_EQ(built.columns[i].column, file.columns[i].column);
    EXPECT_EQ(built.columns[i].none, file.columns[i].none);
  }
  const csd::SeriesOptions so;
  EXPECT_EQ(so.count, role(file, "count").column);
  EXPECT_EQ(so.force, role(file, "force").column);
  EXPECT_EQ(so.surface, role(file, "surface").column);
  EXPECT_TRUE(so.mass.empty()) << "the mass column is read only for grains of several sizes";
  EXPECT_EQ(csd::time_column_names().front(), role(file, "time").column);
  // a scene of grains of several sizes is read by its mass column
  csd::SeriesOptions poly;
  csd::grains_from_title("# SiloCSD scene shape=circle dispersity=0.2", poly, false, false);
  EXPECT_EQ(poly.mass, role(file, "mass").column);
  EXPECT_EQ(csd::series_column("mass"), role(file, "mass").column);
  expect_error<csd::InputError>([] { csd::series_column("load"); },
                                {"no series column of role 'load'", "time, count, mass"});
}

TEST(SeriesColumns, ParsesAFixtureInItsOrder) {
  const auto s = parse("# comment\n" + rows(kAll));
  ASSERT_EQ(s.columns.size(), 8u);
  EXPECT_EQ(s.source, "fixture.tsv");
  EXPECT_EQ(s.columns[0].column, "v_t");
  EXPECT_EQ(s.columns[7].role, "surface");
  EXPECT_EQ(role(s, "force").none, "v_zy");
  EXPECT_EQ(role(s, "count").none, "") << "'-': the same column without obstacle";
  EXPECT_EQ(role(s, "torque").unit, "rho d^3 g d");
  // the order is the file's: in.silo writes them so
  const auto swapped = parse(rows({7, 1, 2, 3, 4, 5, 6, 0}));
  EXPECT_EQ(swapped.columns.front().role, "surface");
  EXPECT_EQ(swapped.columns.back().role, "time");
}

TEST(SeriesColumns, RefusesBadFiles) {
  expect_error<csd::ParseError>([] { parse("role\tcolumn\tunit\tmeaning\n" + kRows[0]); },
                                {"fixture.tsv:1:", "header", "role column none unit meaning"});
  expect_error<csd::ParseError>([] { parse(kHeader + "time\tv_t\t-\tsqrt(d/g)\n"); },
                                {"fixture.tsv:2:", "4 tab-separated fields, not 5"});
  expect_error<csd::ParseError>([] { parse(rows(kAll, "load\tv_l\t-\tm g\tload\n")); },
                                {"fixture.tsv:10:", "'load'", "not one csd knows", "surface"});
  expect_error<csd::ParseError>([] { parse(rows(kAll, "time\tv_u\t-\tsqrt(d/g)\tx\n")); },
                                {"'time'", "listed twice"});
  expect_error<csd::ParseError>(
      [] {
        parse(rows({0, 1, 2, 3, 4, 5, 6}));
      },
      {"no column of role surface"});
  expect_error<csd::ParseError>(
      [] {
        parse(rows({0, 1, 2, 3, 4, 5, 6}, "surface\tv_t\t-\td\ts\n"));
      },
      {"'surface'", "LAMMPS name", "no other column has"});
  expect_error<csd::ParseError>(
      [] {
        parse(rows({0, 1, 2, 3, 4, 5, 6}, "surface\tv h\t-\td\ts\n"));
      },
      {"'surface'", "LAMMPS name of one word"});
  expect_error<csd::ParseError>(
      [] {
        parse(rows({0, 1, 2, 3, 4, 5, 6}, "surface\tv_h\tzero\td\ts\n"));
      },
      {"the stand-in 'zero'", "not - or a variable v_NAME"});
  expect_error<csd::ParseError>(
      [] {
        parse(rows({0, 1, 2, 3, 4, 5, 6}, "surface\tv_h\tv_zx\td\ts\n"));
      },
      {"the stand-in 'v_zx'", "no other column has"});
  expect_error<csd::ParseError>(
      [] {
        parse(rows({0, 1, 2, 3, 4, 5, 6}, "surface\tv_h\t-\t\ts\n"));
      },
      {"'surface'", "needs a unit and a meaning"});
  expect_error<csd::ParseError>([] { csd::read_series_schema("/nonexistent/series.tsv"); },
                                {"/nonexistent/series.tsv", "cannot be opened"});
}

// The block sets the stand-ins to 0 and both column lists, in the file's order, for a scene
// with and without obstacle; the splice replaces what lies between the markers.
TEST(SeriesColumns, GeneratesInSilosColumnBlock) {
  const auto s = parse(rows(kAll));
  const auto block = csd::series_lammps(s);
  for (const char *want :
       {"\"variable zx equal 0\" &\n", "\"variable zc equal 0\" &\n",
        "\"variable obscols string 'v_zx v_zy v_zt v_zc'\" &\n",
        "\"variable seriescols string 'v_t f_n[1] f_n[2] v_zx v_zy v_zt v_zc v_h'\" &\n   else &\n",
        "\"variable obscols string 'f_o[1] f_o[2] f_o[3] f_o[4]'\" &\n",
        "\"variable seriescols string 'v_t f_n[1] f_n[2] f_o[1] f_o[2] f_o[3] f_o[4] v_h'\"\n",
        "#   torque    f_o[3]  rho d^3 g d  T\n"})
    EXPECT_NE(block.find(want), std::string::npos) << want << " in\n" << block;
  EXPECT_EQ(block.find("variable t equal"), std::string::npos) << "no stand-in for the time";
  const auto end = block.substr(block.rfind('\n', block.size() - 2) + 1);
  const auto begin = block.substr(0, block.find('\n') + 1);
  const std::string in = "before\n" + begin + "variable obscols string x\n" + end + "after\n";
  EXPECT_EQ(csd::splice_series_lammps(in, s, "in.x"), "before\n" + block + "after\n");
  expect_error<csd::InputError>([&] { csd::splice_series_lammps("before\n" + begin, s, "in.x"); },
                                {"in.x has no generated series columns"});
}
