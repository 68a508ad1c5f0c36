// The bad inputs of issue 17, one test each: every one is refused with a message naming the file
// and line (or the option), or handled correctly, where csd used to accept it silently.
#include "csd/avetime.h"
#include "csd/beverloo.h"
#include "csd/convergence.h"
#include "csd/csdfit.h"
#include "csd/dump.h"
#include "csd/run.h"
#include "csd/series.h"
#include "csd/table.h"
#include "helpers.h"
#include "silo/contact.h"
#include "silo/gsl_guard.h"

#include <gsl/gsl_sf_gamma.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <fstream>

using csdtest::data;
using csdtest::expect_error;
using csdtest::TempFile;

namespace {

const std::string kHeader = "# Time-averaged data for fix series\n"
                            "# TimeStep v_time f_out[1] f_out[2] f_obs[1] f_obs[2]\n";

csd::Series series_of(const std::string &path) {
  return csd::make_series(csd::merge_blocks(csd::read_avetime(path)), {}, path);
}

// `text` gzip-compressed, the last `cut` bytes removed (8: exactly the CRC/size trailer).
std::string gzip_cut(const std::string &text, std::size_t cut) {
  const std::string p = ::testing::TempDir() + "csd_gz_" + std::to_string(::getpid()) + ".gz";
  gzFile gz = gzopen(p.c_str(), "wb");
  gzwrite(gz, text.data(), static_cast<unsigned>(text.size()));
  gzclose(gz);
  std::ifstream in(p, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::remove(p.c_str());
  return bytes.substr(0, bytes.size() - cut);
}

} // namespace

// Within a block (make_series) and across blocks (merge_blocks): the repeated step 20 with
// another count is two runs sharing the step; the identical repeat is dropped.
TEST(BadInput, RepeatedStepWithOtherValuesIsRefused) {
  TempFile same(kHeader + "0 0 0 0 0 -5\n10 1 2 1.04 0 -4\n10 1 2 1.04 0 -4\n20 2 4 2.09 0 -3\n");
  const auto s = series_of(same.path());
  EXPECT_EQ(s.t, (std::vector<double>{0, 1, 2}));
  TempFile other(kHeader + "0 0 0 0 0 -5\n10 1 2 1.04 0 -4\n10 1 3 1.57 0 -4\n20 2 4 2.09 0 -3\n");
  expect_error<csd::ParseError>([&] { series_of(other.path()); },
                                {other.path() + ":5:", "repeats the output step of line 4",
                                 "f_out[1]: 3 here, 2 there", "two runs share the step"});
  TempFile blocks(kHeader + "0 0 0 0 0 -5\n10 1 2 1.04 0 -4\n" + kHeader +
                  "10 1 2 1.04 0 -3.5\n20 2 4 2.09 0 -3\n");
  expect_error<csd::ParseError>([&] { series_of(blocks.path()); },
                                {blocks.path() + ":7:", "line 4", "f_obs[2]: -3.5 here, -4 there"});
  // the last digit of a 6-digit %g may differ between the two writes of one step
  TempFile digit(kHeader + "0 0 0 0 0 -5\n10 1 2 1.04 0 -4.00001\n10 1 2 1.04 0 -4.00002\n"
                           "20 2 4 2.09 0 -3\n");
  EXPECT_EQ(series_of(digit.path()).t.size(), 3u);
}

TEST(BadInput, DecreasingCountIsRefused) {
  TempFile tf(kHeader + "0 0 0 0 0 -5\n10 1 5 2.6 0 -4\n20 2 4 2.09 0 -3\n30 3 6 3.1 0 -2\n");
  expect_error<csd::ParseError>([&] { series_of(tf.path()); },
                                {tf.path() + ":5:", "f_out[1]", "decreases from 5", "line 4"});
}

// Cut at the trailer (the data complete, CRC and size missing) and in the middle of the stream.
TEST(BadInput, GzipWithoutTrailerIsRefused) {
  std::string text = kHeader;
  for (int i = 0; i < 200; ++i)
    text +=
        std::to_string(10 * i) + " " + std::to_string(i) + " " + std::to_string(i) + " 0 0 -5\n";
  for (const std::size_t cut : {std::size_t{8}, std::size_t{300}}) {
    TempFile gz(gzip_cut(text, cut), ".gz");
    expect_error<csd::ParseError>([&] { csd::read_avetime(gz.path()); },
                                  {gz.path() + ": ", "gzip stream ends early", "truncated"});
  }
  TempFile whole(gzip_cut(text, 0), ".gz");
  EXPECT_EQ(csd::read_avetime(whole.path()).blocks[0].table.rows(), 200u);
}

// The NUL used to end the printed message at the offending byte, so nothing said what was wrong.
TEST(BadInput, NulByteIsReportedInFull) {
  TempFile tf(kHeader + "0 0 0 0 0 -5\n10 1 2" + std::string(1, '\0') + "x 1.04 0 -4\n");
  try {
    csd::read_avetime(tf.path());
    ADD_FAILURE() << "no exception";
  } catch (const csd::ParseError &e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\0'), std::string::npos);
    EXPECT_NE(msg.find(tf.path() + ":4: column 3 holds a NUL byte ('2\\x00x')"), std::string::npos)
        << msg;
    EXPECT_NE(msg.find("delete the line"), std::string::npos) << msg;
  }
}

TEST(BadInput, LineCutWhileWrittenIsRefused) {
  // "-4" is a valid number: without the check the cut line would be read as Fy = -4, not -4.25
  TempFile tf(kHeader + "0 0 0 0 0 -5\n10 1 2 1.04 0 -4");
  expect_error<csd::ParseError>([&] { csd::read_avetime(tf.path()); },
                                {tf.path() + ":4:", "cut while being written"});
}

TEST(BadInput, DumpWithoutTheObstacleTypeIsRefused) {
  csd::DumpSeriesOptions d;
  d.obstacle_types = {9};
  expect_error<csd::ParseError>([&] { csd::dump_series({data("dump.txt.gz")}, d); },
                                {data("dump.txt.gz") + ":1:", "no atom of the obstacle",
                                 "--obstacle-type 9", "atom types are 1, 2, 3"});
}

TEST(BadInput, DumpAtomCountBeyondTheFileIsAnErrorNotAnAllocation) {
  TempFile tf("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1000000000000000\nITEM: BOX BOUNDS ff "
              "ff pp\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y\n1 1 0 0\n");
  expect_error<csd::ParseError>([&] { csd::read_dump(tf.path(), [](const csd::DumpFrame &) {}); },
                                {tf.path() + ":10:", "the file ends where an atom line"});
  TempFile huge("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1e300\n");
  expect_error<csd::ParseError>([&] { csd::read_dump(huge.path(), [](const csd::DumpFrame &) {}); },
                                {huge.path() + ":4:", "not a count"});
}

// std::stol used to escape as "stol" with neither file nor line.
TEST(BadInput, NonIntegerSeedInARunTableNamesFileLineAndColumn) {
  TempFile tf("source,shape,W,L,seed,tmin,tmax,Q,Q_err\nrun1,circle,6,3,x1,1,2,3,0.1\n", ".csv");
  expect_error<csd::ParseError>([&] { csd::read_runs(tf.path()); },
                                {tf.path() + ":2:", "column 5 holds 'x1'", "not an integer"});
  TempFile big("source,shape,W,L,seed,tmin,tmax,Q,Q_err\nrun1,circle,6,3,1" + std::string(30, '0') +
                   ",1,2,3,0.1\n",
               ".csv");
  expect_error<csd::ParseError>([&] { csd::read_runs(big.path()); },
                                {big.path() + ":2:", "not an integer in range"});
}

// A title without shape= gives the named shape "unknown", which neither the C_SD fit nor the
// Beverloo fit (the no-obstacle runs, shape none) takes.
TEST(BadInput, TitleWithoutShapeIsUnknownNotNone) {
  const auto m =
      csd::meta_from_title("Time-averaged data for fix series SiloCSD scene W=6 L=3", {});
  EXPECT_EQ(m.shape, csd::kUnknownShape);
  EXPECT_EQ(m.W, 6);
  EXPECT_EQ(csd::meta_from_title("Time-averaged data for fix series", {}).shape,
            csd::kUnknownShape);
  csd::RunRow r;
  r.meta = m;
  r.source = "run1";
  r.Q = 10, r.Q_err = 0.5, r.dFdt = -2, r.dFdt_err = 0.1, r.tmin = 0, r.tmax = 100;
  expect_error<csd::AnalysisError>([&] { csd::qno_points({r}); }, {"No run with shape \"none\""});
  const auto fits = csd::fit_by_shape({r});
  ASSERT_EQ(fits.size(), 1u);
  EXPECT_TRUE(fits[0].sources.empty());
  ASSERT_EQ(fits[0].excluded.size(), 1u);
  EXPECT_NE(fits[0].excluded[0].reason.find("shape is unknown"), std::string::npos);
  expect_error<csd::InputError>(
      [&] { csd::meta_from_title("SiloCSD scene shape=circle W=6abc", {}); },
      {"W=6abc", "not a length"});
  EXPECT_EQ(m.ngrains, 0) << "a title without ngrains leaves the count unknown";
  EXPECT_EQ(csd::meta_from_title("SiloCSD scene shape=circle W=6 ngrains=1900 kn=2e5", {}).ngrains,
            1900);
  expect_error<csd::InputError>(
      [&] { csd::meta_from_title("SiloCSD scene shape=circle ngrains=0", {}); },
      {"ngrains=0", "not an integer >= 1", "--ngrains"});
}

TEST(BadInput, ConvergenceStepsAreLimited) {
  const auto s = series_of(data("series.txt"));
  const auto w = csd::find_window(s, {}, 0);
  expect_error<csd::InputError>(
      [&] { csd::convergence(s, w, {}, csd::kMaxSpans + 1, std::nullopt); },
      {"--steps must be 1 to 100, not 101"});
  EXPECT_EQ(csd::convergence(s, w, {}, csd::kMaxSpans, std::nullopt).size(), csd::kMaxSpans);
}

// gamma_n = 1e12 used to integrate for minutes; the cap refuses it and names the largest
// accepted value, which itself still integrates.
TEST(BadInput, StiffHertzDampingIsRefusedWithTheLimit) {
  silo::ContactInput in;
  in.gamma_n = 1e12;
  expect_error<csd::InputError>([&] { silo::contact(in); },
                                {"overdamps the Hertz contact", "lower --gamma-n below"});
  in.gamma_n = 0;
  const silo::ContactResult undamped = silo::contact(in);
  in.gamma_n = 0.99 * silo::kMaxHertzDamping / silo::hertz_damping_number(1.0, undamped);
  const silo::ContactResult r = silo::contact(in);
  EXPECT_LT(r.restitution, 1e-6); // as the cap's comment says: no rebound left
  EXPECT_GT(r.contact_time, r.contact_time_undamped);
}

namespace {
int handler_calls = 0;
void counting_handler(const char *, const char *, int, int) {
  ++handler_calls;
}
} // namespace

// Inside the scope GSL returns its status (here an overflow) instead of calling the handler,
// which would be abort() by default; the caller's handler is back afterwards.
TEST(BadInput, GslErrorsBecomeTypedExceptionsAndTheHandlerIsRestored) {
  gsl_error_handler_t *const before = gsl_set_error_handler(&counting_handler);
  gsl_sf_result res;
  {
    const silo::GslStatusScope scope;
    const int status = gsl_sf_gamma_e(200.0, &res);
    EXPECT_EQ(status, GSL_EOVRFLW);
    try {
      silo::check_gsl(status, "Gamma(200)", "use lngamma.");
      ADD_FAILURE() << "no exception";
    } catch (const csd::NumericalError &e) {
      EXPECT_EQ(e.status(), GSL_EOVRFLW);
      EXPECT_NE(std::string(e.what()).find("Gamma(200) failed: overflow"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(handler_calls, 0);
  gsl_sf_gamma_e(200.0, &res); // outside the scope: the caller's handler again
  EXPECT_EQ(handler_calls, 1);
  gsl_set_error_handler(before);
}

// Found by the runs fuzzer: nlohmann's parser reports a number beyond the double range as
// out_of_range, not parse_error, and it escaped without the file.
TEST(BadInput, JsonNumberBeyondTheDoubleRangeNamesTheFile) {
  TempFile tf("{\"source\":\"a\",\"shape\":\"none\",\"n\":1e3100,\"Q\":3,\"Q_err\":0.1}\n",
              ".json");
  expect_error<csd::ParseError>([&] { csd::read_runs(tf.path()); },
                                {tf.path() + ": invalid JSON", "number overflow"});
}
