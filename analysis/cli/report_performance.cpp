// csd report performance: docs/performance.md from the benchmark's results/performance.json
// (tests/benchmarks/silo/run.sh) and results/pair2d-identity.csv (same_series.py).
#include "report.h"

#include "csd/errors.h"
#include "csd/table.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cctype>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace csdcli {

namespace {

using nlohmann::json;

// The goals of the benchmark (ratios the plugin scene is to reach; a benchmark, not a timed test).
const std::map<std::string, double> kGoals = {
    {"speedup_vs_stock", 1.5}, {"pair_speedup", 1.8}, {"mpi_np2_speedup", 1.6}};

/* ---------------------------------------------------------------------- */
// The benchmark's json, with its numbers looked up by path and a ParseError for a missing one.
class Results {
 public:
  explicit Results(std::string path) : path_(std::move(path)) {
    std::ifstream in(path_);
    if (!in) throw csd::ParseError(path_, 0, "the file cannot be opened.");
    std::stringstream s;
    s << in.rdbuf();
    try {
      j_ = json::parse(s.str());
    } catch (const json::exception &e) {
      throw csd::ParseError(path_, 0, std::string("invalid JSON (") + e.what() + ").");
    }
  }
  const json &at(const json &in, const std::string &key) const {
    if (!in.is_object() || !in.contains(key))
      throw csd::ParseError(path_, 0,
                            "no \"" + key + "\"; is it what tests/benchmarks/silo/run.sh wrote?");
    return in.at(key);
  }
  double num(const json &in, const std::string &key) const {
    const json &v = at(in, key);
    if (!v.is_number()) throw csd::ParseError(path_, 0, "\"" + key + "\" is not a number.");
    return v.get<double>();
  }
  double num(const std::string &key) const { return num(j_, key); }
  const json &at(const std::string &key) const { return at(j_, key); }
  // The benchmark's alternating A/C/B triples.
  const json &triples() const { return at("alternating_pairs"); }

 private:
  std::string path_;
  json j_;
};

// A json name as a placeholder's: "pair_speedup" -> "PAIR_SPEEDUP".
std::string upper(std::string s) {
  for (char &c : s)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string fixed(double v, int decimals) {
  return fmt::format("{:.{}f}", v, decimals);
}

// 40000 -> "40,000"
std::string thousands(double v) {
  std::string s = fmt::format("{:.0f}", v);
  for (auto i = static_cast<std::ptrdiff_t>(s.size()) - 3; i > (s[0] == '-' ? 1 : 0); i -= 3)
    s.insert(static_cast<std::size_t>(i), ",");
  return s;
}

std::string joined(const std::vector<std::string> &parts, const std::string &sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i)
    out += (i ? sep : "") + parts[i];
  return out;
}

// "met" or "not met": the json's ratio `key` against its goal.
std::string met(const Results &r, const std::string &key) {
  return r.num(key) >= kGoals.at(key) ? "met" : "not met";
}

// One number of every triple, ", "-separated.
std::string series(const Results &r, const std::string &key, int decimals = 1) {
  std::vector<std::string> v;
  for (const auto &t : r.triples())
    v.push_back(fixed(r.num(t, key), decimals));
  return joined(v, ", ");
}

// A LAMMPS timing breakdown (% of the loop) in the report's order.
std::string breakdown(const Results &r, const json &b) {
  std::vector<std::string> v;
  for (const char *s : {"Pair", "Modify", "Neigh", "Comm", "Other"})
    v.push_back(fixed(r.num(b, s), 1));
  return joined(v, " / ");
}

std::string loads(const Results &r, const char *key) {
  std::vector<std::string> v;
  for (const auto &x : r.at(r.at("load_average"), key))
    v.push_back(fixed(x.get<double>(), 2));
  return joined(v, " / ");
}

// The 2d kernel against the stock one in inputs/in.silo: same_series.py's table.
std::string identity(const std::string &path) {
  const csd::CsvTable t = csd::read_csv(path);
  const std::size_t scene = t.column("scene"), rows = t.column("rows"),
                    same = t.column("identical_rows"), header = t.column("header_identical");
  std::vector<std::string> v;
  for (const auto &row : t.rows)
    v.push_back(row[scene] + ": " + row[same] + " of " + row[rows] + " rows identical" +
                (row[header] == "1" ? "" : " (headers differ)"));
  return joined(v, "; ");
}

// The numbers of the prose, by placeholder name, and the two tables.
std::map<std::string, std::string> numbers(const Results &r, const std::string &identity_csv) {
  std::map<std::string, std::string> n;
  n["STEPS"] = thousands(r.num("steps_per_run"));
  n["REPS"] = std::to_string(r.triples().size());
  n["ATOMS"] = fmt::format("{:.0f}", r.num("atoms"));
  n["DT"] = fmt::format("{:.4g}", r.num("dt"));
  n["PARTITIONS"] = fixed(r.num("two_partitions_throughput_vs_one_rank"), 2);
  n["NP1_COMM"] = fixed(r.num(r.at("np1_breakdown"), "Comm"), 1);
  n["NP2_COMM"] = fixed(r.num(r.at("np2_breakdown"), "Comm"), 1);
  n["GOAL_SPEEDUP"] = met(r, "speedup_vs_stock");
  n["GOAL_PAIR"] = met(r, "pair_speedup");
  n["GOAL_MPI"] = met(r, "mpi_np2_speedup");
  n["LOAD_START"] = loads(r, "start_1_5_15_min");
  n["LOAD_END"] = loads(r, "end_1_5_15_min");
  n["CORES"] = fmt::format("{:.0f}", r.num(r.at("load_average"), "cores"));
  n["FIX_SHARE"] = fixed(100 * r.num("plugin_fix_share_instructions"), 2) + " %";
  const double np1 = r.num("np1_us_per_step"), comm = r.num("np2_comm_min_us_per_step");
  n["NP1_US"] = fixed(np1, 1);
  n["NP2_US"] = fixed(r.num("np2_us_per_step"), 1);
  n["NP2_DEFAULT_US"] = fixed(r.num("np2_default_us_per_step"), 1);
  n["COMM_MIN_DEFAULT_US"] = fixed(r.num("np2_default_comm_min_us_per_step"), 1);
  n["MPI_NP2_DEFAULT"] = fixed(r.num("mpi_np2_speedup_default_mca"), 2);
  n["COMM_MIN_US"] = fixed(comm, 1);
  n["MSG8_US"] = fixed(r.num(r.at("mpi_message_us"), "8_bytes"), 2);
  n["MSG4K_US"] = fixed(r.num(r.at("mpi_message_us"), "4096_bytes"), 2);
  // 2 ranks with no imbalance and the measured halo time: half the 1-rank step plus the halo
  n["NP2_BOUND"] = fixed(np1 / (0.5 * np1 + comm), 2);
  const double goal = kGoals.at("mpi_np2_speedup"), bound = std::stod(n["NP2_BOUND"]);
  if (r.num("mpi_np2_speedup") >= goal)
    n["MPI_REASON"] = fmt::format("The measured ratio meets the goal of {}x.", goal);
  else if (bound < goal)
    n["MPI_REASON"] = fmt::format(
        "The goal of {}x is out of reach on this machine for that reason, not from the grid "
        "(each rank holds half the grains): for 1900 grains a step is too short for the halo's "
        "fixed cost. A scene with more grains per rank amortises it.",
        goal);
  else
    n["MPI_REASON"] = fmt::format("The bound is above the goal of {}x: the imbalance between the "
                                  "ranks keeps the measured ratio below it.",
                                  goal);
  n["IDENTITY"] = identity(identity_csv);
  // ratios with four decimals (a goal's verdict must not hang on the rounding), mean loads with
  // four, grain counts whole
  for (const char *key :
       {"speedup_vs_stock", "speedup_vs_stock_pair", "speedup_vs_stock_instructions",
        "pair_speedup", "pair_speedup_instructions", "mpi_np2_speedup"})
    n[upper(key)] = fixed(r.num(key), 4);
  for (const std::string scene : {"plugin", "plugin_stock_pair", "stock"}) {
    const std::string up = upper(scene);
    n[up + "_MEAN_FY"] = fixed(r.num(scene + "_mean_fy"), 4);
    n[up + "_DISCHARGED"] = fmt::format("{:.0f}", r.num(scene + "_discharged"));
  }
  return n;
}

// The measured numbers of the three scenes side by side.
std::string results_table(const Results &r, const std::map<std::string, std::string> &n) {
  const json &first = r.triples().at(0);
  return joined(
      {"| | plugin, 2d kernels (C) | plugin, stock styles (A) | stock (B) |", "|---|---|---|---|",
       fmt::format("| wall time per simulated time unit (s), each triple | {} | {} | {} |",
                   series(r, "plugin_wall_per_time_unit"),
                   series(r, "plugin_stock_pair_wall_per_time_unit"),
                   series(r, "stock_wall_per_time_unit")),
       fmt::format("| mean of the triples (s) | {:.1f} | {:.1f} | {:.1f} |",
                   r.num("plugin_wall_per_time_unit"),
                   r.num("plugin_stock_pair_wall_per_time_unit"),
                   r.num("stock_wall_per_time_unit")),
       fmt::format("| Pair time per step (us), mean | {:.1f} | {:.1f} | |",
                   1e6 * r.num("plugin_pair_seconds_per_step"),
                   1e6 * r.num("plugin_stock_pair_pair_seconds_per_step")),
       fmt::format("| Pair speed-up per triple (A / C) | {} | | |", series(r, "pair_speedup", 2)),
       fmt::format("| ns per atom-step (mean) | {:.0f} | | {:.0f} |", r.num("ns_per_atom_step"),
                   r.num("stock_ns_per_atom_step")),
       fmt::format("| loop instructions per atom-step (callgrind) | {:.0f} | | {:.0f} |",
                   r.num("plugin_instructions_per_atom_step"),
                   r.num("stock_instructions_per_atom_step")),
       fmt::format("| timing breakdown, first triple: Pair / Modify / Neigh / Comm / Other (%) "
                   "| {} | {} | {} |",
                   breakdown(r, r.at(first, "plugin_breakdown")),
                   breakdown(r, r.at(first, "plugin_stock_pair_breakdown")),
                   breakdown(r, r.at(first, "stock_breakdown"))),
       fmt::format("| grains discharged in the run | {} | {} | {} |", n.at("PLUGIN_DISCHARGED"),
                   n.at("PLUGIN_STOCK_PAIR_DISCHARGED"), n.at("STOCK_DISCHARGED")),
       fmt::format("| mean obstacle load Fy (rho d^3 g) | {} | {} | {} |", n.at("PLUGIN_MEAN_FY"),
                   n.at("PLUGIN_STOCK_PAIR_MEAN_FY"), n.at("STOCK_MEAN_FY"))},
      "\n");
}

// The benchmark's ratios against their goals.
std::string ratios_table(const std::map<std::string, std::string> &n) {
  const auto goal = [](const char *key) { return fmt::format("{}", kGoals.at(key)); };
  return joined(
      {"| ratio | value | goal |", "|---|---|---|",
       fmt::format("| `speedup_vs_stock`: whole scene, stock (B) / plugin (C), wall | {} | >= {} "
                   "({}) |",
                   n.at("SPEEDUP_VS_STOCK"), goal("speedup_vs_stock"), n.at("GOAL_SPEEDUP")),
       fmt::format("| the same in loop instructions (callgrind) | {} | |",
                   n.at("SPEEDUP_VS_STOCK_INSTRUCTIONS")),
       fmt::format("| whole scene, stock styles (A) / 2d kernels (C), wall | {} | |",
                   n.at("SPEEDUP_VS_STOCK_PAIR")),
       fmt::format("| `pair_speedup`: Pair time per step, A / C | {} | >= {} ({}) |",
                   n.at("PAIR_SPEEDUP"), goal("pair_speedup"), n.at("GOAL_PAIR")),
       fmt::format("| the same in instructions of the pair kernel (callgrind) | {} | |",
                   n.at("PAIR_SPEEDUP_INSTRUCTIONS")),
       fmt::format("| `mpi_np2_speedup`: scene C, 1 -> 2 MPI ranks | {} | >= {} on an idle machine "
                   "({}) |",
                   n.at("MPI_NP2_SPEEDUP"), goal("mpi_np2_speedup"), n.at("GOAL_MPI")),
       fmt::format("| the same with Open MPI's default shared-memory settings | {} | |",
                   n.at("MPI_NP2_DEFAULT")),
       fmt::format("| two scenes as two partitions, throughput against one scene on one rank | {} "
                   "| |",
                   n.at("PARTITIONS"))},
      "\n");
}

// The largest shares of scene C's perf profile: function, % of the samples.
std::string profile_table(const Results &r) {
  std::vector<std::string> rows{"| function | share of the samples (%) |", "|---|---|"};
  for (const json &e : r.at("plugin_profile"))
    rows.push_back(fmt::format("| `{}` | {} |", e.at("symbol").get<std::string>(),
                               fixed(r.num(e, "percent"), 1)));
  return joined(rows, "\n");
}

} // namespace

/* ---------------------------------------------------------------------- */
csd::Renderers performance_report(const ReportPaths &p) {
  const Results r(p.results + "/performance.json");
  const auto n = numbers(r, p.results + "/pair2d-identity.csv");
  csd::Renderers out;
  for (const auto &[name, value] : n)
    out[name] = [value = value](const std::string &) { return value; };
  out["RESULTS"] = [table = results_table(r, n)](const std::string &) { return table; };
  out["RATIOS"] = [table = ratios_table(n)](const std::string &) { return table; };
  out["PROFILE"] = [table = profile_table(r)](const std::string &) { return table; };
  return out;
}

} // namespace csdcli
