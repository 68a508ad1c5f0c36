// collect.sh's steps: the merge of a new table into a committed one, and the scenes' status.
#include "csd/collect.h"

#include "csd/errors.h"

#include "helpers.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using csdtest::expect_error;

// New rows replace those of the same key, others stay, all sorted by key after the header.
TEST(Collect, MergeTables) {
  EXPECT_EQ(csd::merge_tables("k,v\nb,1\na,2\nc,3\n", "k,v\nc,9\nab,5\n", ',', "old.csv"),
            "k,v\na,2\nab,5\nb,1\nc,9\n");
  EXPECT_EQ(csd::merge_tables("k\tv\nx\t1\n", "k\tv\nx\t2\n", '\t', "old.tsv"), "k\tv\nx\t2\n");
  expect_error<csd::InputError>([] { csd::merge_tables("k,v\n", "k,w\n", ',', "old.csv"); },
                                {"old.csv has other columns", "--replace"});
  // columns added at the end: empty cells in the old rows; a column added inside is refused
  EXPECT_EQ(csd::merge_tables("k,v\nb,1\na,2\n", "k,v,w,x\na,3,4,5\n", ',', "old.csv"),
            "k,v,w,x\na,3,4,5\nb,1,,\n");
  expect_error<csd::InputError>([] { csd::merge_tables("k,v\n", "k,w,v\n", ',', "old.csv"); },
                                {"old.csv has other columns"});
  expect_error<csd::InputError>([] { csd::merge_tables("k,v\n", "k,vw\n", ',', "old.csv"); },
                                {"old.csv has other columns"});
}

// One row per scene.done, its keys in the header's order, the wall time from scene.wall.
TEST(Collect, ScenesTsv) {
  namespace fs = std::filesystem;
  const fs::path runs = fs::path(testing::TempDir()) / "collect_runs";
  fs::remove_all(runs);
  fs::create_directories(runs / "b_W6");
  fs::create_directories(runs / "a_W4");
  fs::create_directories(runs / "c_unfinished");
  std::ofstream(runs / "b_W6" / "scene.done")
      << "status empty\ntime 99\ncounted 1700\nremaining 200\nsegments 1\n";
  std::ofstream(runs / "b_W6" / "scene.wall") << "77.5 s\n";
  std::ofstream(runs / "a_W4" / "scene.done") << "status clogged\n";
  EXPECT_EQ(csd::scenes_tsv({runs.string()}), std::string(csd::kScenesHeader) +
                                                  "\na_W4\tclogged\t\t\t\t\t\n" +
                                                  "b_W6\tempty\t99\t1700\t200\t1\t77.5\n");
  fs::remove_all(runs);
}

// clogged from the scenes' statuses: only "clogged" is a clog; a scene not in the table is an
// error that names it.
TEST(Collect, CloggedFromScenes) {
  csdtest::TempFile tsv(std::string(csd::kScenesHeader) + "\n" +
                            "a_W6_L1.6_s1\tclogged\t3.5\t10\t1890\t1\t12\n"
                            "b_W6_L7.9_s2\tempty\t200\t1700\t200\t3\t90\n",
                        ".tsv");
  std::vector<csd::RunRow> rows(2);
  rows[0].source = "a_W6_L1.6_s1";
  rows[1].source = "b_W6_L7.9_s2";
  rows[1].clogged = true; // the old rule's verdict on a silo that ran empty
  csd::clogged_from_scenes(rows, tsv.path());
  EXPECT_TRUE(rows[0].clogged);
  EXPECT_FALSE(rows[1].clogged);
  rows.resize(3);
  rows[2].source = "c_W4_L3.2_s3";
  expect_error<csd::InputError>([&] { csd::clogged_from_scenes(rows, tsv.path()); },
                                {"has no scene c_W4_L3.2_s3"});
}
