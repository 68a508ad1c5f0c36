// The fuzz targets' committed inputs (seeds and every crash the fuzzers found) replayed in every
// build, and the property that `csd run` on any prefix of a valid series gives a result or a
// clear error.
#include "fuzz_inputs.h"

#include "csd/avetime.h"
#include "csd/errors.h"
#include "csd/series.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;
using csdfuzz::Target;

namespace {

std::string slurp(const fs::path &p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string run(Target t, const std::string &bytes) {
  return csdfuzz::run_one(t, reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
}

class Corpus : public ::testing::TestWithParam<Target> {};

TEST_P(Corpus, EveryInputGivesAResultOrATypedError) {
  const fs::path dir = fs::path(CSD_FUZZ_CORPUS) / csdfuzz::name(GetParam());
  std::size_t n = 0;
  for (const auto &e : fs::directory_iterator(dir)) {
    EXPECT_EQ(run(GetParam(), slurp(e.path())), "") << e.path();
    ++n;
  }
  EXPECT_GE(n, 3u) << "the corpus of " << dir << " is missing";
}

INSTANTIATE_TEST_SUITE_P(Fuzz, Corpus,
                         ::testing::Values(Target::AveTime, Target::Dump, Target::Log, Target::Runs,
                                           Target::Avalanches),
                         [](const auto &p) { return std::string(csdfuzz::name(p.param)); });

// The shipped LAMMPS series cut at every byte of its header and first rows and at 300 random
// points: a cut inside a line is refused at that line (it would still parse, with a shortened
// last number), a cut at a line end is a shorter valid series (a result, or an error such as
// too few rows), and nothing crashes or gives non-finite numbers (run_one).
TEST(Prefix, EveryPrefixOfASeriesGivesAResultOrAClearError) {
  const std::string full = slurp(fs::path(CSD_TEST_DATA) / "series.txt");
  ASSERT_GT(full.size(), 100000u);
  std::vector<std::size_t> cuts;
  for (std::size_t i = 0; i <= 3000; ++i)
    cuts.push_back(i);
  std::mt19937_64 rng(17);
  std::uniform_int_distribution<std::size_t> pick(3001, full.size());
  for (int i = 0; i < 300; ++i)
    cuts.push_back(pick(rng));
  std::size_t results = 0, cut_lines = 0;
  const std::string path = ::testing::TempDir() + "csd_prefix_" + std::to_string(::getpid());
  for (const std::size_t n : cuts) {
    const std::string prefix = full.substr(0, n);
    ASSERT_EQ(run(Target::AveTime, prefix), "") << "prefix of " << n << " bytes";
    std::ofstream(path, std::ios::binary) << prefix;
    const bool mid_line = n > 0 && prefix.back() != '\n';
    const auto lines = static_cast<std::size_t>(std::count(prefix.begin(), prefix.end(), '\n'));
    try {
      csd::make_series(csd::merge_blocks(csd::read_avetime(path)), {}, path);
      EXPECT_FALSE(mid_line) << "a series cut inside line " << lines + 1 << " was read";
      ++results;
    } catch (const csd::ParseError &e) {
      if (mid_line) {
        EXPECT_EQ(e.line(), lines + 1) << e.what();
        EXPECT_NE(std::string(e.what()).find("cut while being written"), std::string::npos)
            << e.what();
        ++cut_lines;
      }
    } catch (const csd::AnalysisError &) { // too few rows: the series' own check
      EXPECT_FALSE(mid_line);
    }
  }
  std::remove(path.c_str());
  // Most random cuts fall inside a line, the few at line ends give series.
  EXPECT_GT(cut_lines, 250u);
  EXPECT_GT(results, 10u);
}

} // namespace
