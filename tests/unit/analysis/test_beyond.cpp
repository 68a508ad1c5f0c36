// The studies beyond the paper's scene: the scene's size read from the series' title, the study
// a size belongs to, and C_SD per size, shape, W and L (csd beyond, docs/results/beyond.csv).
#include "csd/beyond.h"

#include "csd/errors.h"
#include "csd/run.h"

#include "helpers.h"

#include <gtest/gtest.h>

#include <sstream>

using csdtest::expect_error;

namespace {

// A run whose load falls at exactly |dF/dt| = C Q_mass (g = 1), Q = L + 2 over 100 time units.
csd::RunRow run(double C, double L, double box_w, double grain_d, double dispersity,
                const std::string &source) {
  csd::RunRow r;
  r.source = source;
  r.meta.shape = "circle";
  r.meta.W = 6;
  r.meta.L = L;
  r.meta.box_w = box_w;
  r.meta.grain_d = grain_d;
  r.meta.dispersity = dispersity;
  r.tmax = 100;
  r.Q = L + 2;
  r.Q_err = 0.1;
  r.dFdt = -C * r.Q_mass();
  r.dFdt_err = 0.1 * C * r.Q_mass();
  return r;
}

} // namespace

// in.silo's title names the size; a bad field is refused with the option's name.
TEST(Beyond, SizeFromTheTitle) {
  const csd::RunMeta m = csd::meta_from_title(
      "# SiloCSD scene shape=circle W=6 L=7.9 seed=15 ngrains=1894 box_w=68 grain_d=0.5 "
      "dispersity=0.2 grain_mass=0.5288",
      {});
  EXPECT_EQ(m.box_w, 68);
  EXPECT_EQ(m.grain_d, 0.5);
  EXPECT_EQ(m.dispersity, 0.2);
  const csd::RunMeta old = csd::meta_from_title("SiloCSD scene shape=circle W=6 L=7.9", {});
  EXPECT_EQ(old.box_w, csd::kSiloWidth); // a title from before: the paper's scene
  EXPECT_EQ(old.grain_d, 1);
  EXPECT_EQ(old.dispersity, 0);
  expect_error<csd::InputError>(
      [] { csd::meta_from_title("SiloCSD scene shape=circle box_w=0", {}); },
      {"box_w=0", "a length > 0"});
  expect_error<csd::InputError>(
      [] { csd::meta_from_title("SiloCSD scene shape=circle dispersity=2", {}); },
      {"dispersity=2", "from 0 to below 2"});
}

TEST(Beyond, StudyOfASize) {
  csd::RunMeta m;
  EXPECT_EQ(csd::study_of(m), "reference");
  m.dispersity = 0.2;
  EXPECT_EQ(csd::study_of(m), "dispersity");
  m.box_w = 68;
  EXPECT_EQ(csd::study_of(m), "width+dispersity");
  m = {};
  m.grain_d = 0.5;
  EXPECT_EQ(csd::study_of(m), "grain size");
}

// Exact loads: each group's C_SD is its C; the reference comes first, the fit over all L after
// the L it holds, and the Markdown compares a study's row with the reference's.
TEST(Beyond, TableOfExactRuns) {
  const std::vector<csd::RunRow> runs = {
      run(0.35, 7.9, 34, 1, 0.2, "p1"), run(0.35, 7.9, 34, 1, 0.2, "p2"),
      run(0.30, 7.9, 34, 1, 0, "m1"),   run(0.30, 7.9, 34, 1, 0, "m2"),
      run(0.30, 9.5, 34, 1, 0, "m3"),
  };
  const auto rows = csd::beyond_table(runs);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].study, "reference");
  EXPECT_EQ(rows[0].L, 7.9);
  EXPECT_EQ(rows[0].runs, 2u);
  EXPECT_NEAR(rows[0].csd, 0.30, 1e-12);
  EXPECT_EQ(rows[1].L, 9.5);
  EXPECT_TRUE(std::isnan(rows[2].L)); // all L of the reference
  EXPECT_EQ(rows[2].runs, 3u);
  EXPECT_NEAR(rows[2].csd, 0.30, 1e-12);
  EXPECT_EQ(rows[3].study, "dispersity");
  EXPECT_EQ(rows[3].dispersity, 0.2);
  EXPECT_NEAR(rows[3].csd, 0.35, 1e-12); // one L only: no "all" row
  std::ostringstream csv, md;
  csd::write_beyond_csv(csv, rows);
  EXPECT_EQ(csv.str().substr(0, csv.str().find('\n')),
            "study,shape,box_w,grain_d,dispersity,W,L,runs,csd,csd_err");
  EXPECT_NE(csv.str().find("\nreference,circle,34,1,0,6,all,3,0.3,"), std::string::npos)
      << csv.str();
  csd::write_beyond_markdown(md, rows);
  EXPECT_NE(md.str().find("| dispersity | circle | 34 | 1 | 0.2 | 6 | 7.9 | 2 | 0.350 ± "),
            std::string::npos)
      << md.str();
  EXPECT_NE(md.str().find("+0.050 ± "), std::string::npos) << md.str();
  // the fit over all L compares L by L: the reference's extra L (9.5) weighs nothing
  const auto all = csd::shift_from_reference(rows, rows[3]);
  ASSERT_TRUE(all.has_value());
  EXPECT_NEAR(all->diff, 0.05, 1e-12);
  EXPECT_FALSE(csd::shift_from_reference(rows, rows[0]).has_value());
  expect_error<csd::AnalysisError>([] { csd::beyond_table({}); }, {"No run enters a C_SD fit"});
}
