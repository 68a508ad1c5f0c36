// Scene status and table merges of collect.sh.
#include "csd/collect.h"

#include "csd/errors.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace csd {

namespace {

/* ---------------------------------------------------------------------- */
// The lines of a text, without their newlines.
std::vector<std::string> text_lines(const std::string &text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    out.push_back(line);
  return out;
}

/* ---------------------------------------------------------------------- */
// A scene.done file's "key value" lines as a map (a key without a value maps to "").
std::map<std::string, std::string> key_values(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "the file cannot be opened.");
  std::map<std::string, std::string> out;
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::string k, v;
    if (s >> k) out[k] = (s >> v) ? v : "";
  }
  return out;
}

} // namespace

/* ---------------------------------------------------------------------- */
// The status row of every finished scene of the runs directories.
std::string scenes_tsv(const std::vector<std::string> &runs_dirs) {
  namespace fs = std::filesystem;
  std::string out = std::string(kScenesHeader) + "\n";
  for (const auto &runs : runs_dirs) {
    std::vector<fs::path> done;
    if (fs::is_directory(runs))
      for (const auto &d : fs::directory_iterator(runs))
        if (fs::is_regular_file(d.path() / "scene.done")) done.push_back(d.path());
    std::sort(done.begin(), done.end());
    for (const auto &dir : done) {
      auto v = key_values((dir / "scene.done").string());
      std::string wall;
      std::ifstream(dir / "scene.wall") >> wall; // none yet: an empty cell
      out += dir.filename().string() + "\t" + v["status"] + "\t" + v["time"] + "\t" + v["counted"] +
             "\t" + v["remaining"] + "\t" + v["segments"] + "\t" + wall + "\n";
    }
  }
  return out;
}

/* ---------------------------------------------------------------------- */
// Rows of update replace those of old with the same key; all sorted by key.
std::string merge_tables(const std::string &old, const std::string &update, char sep,
                         const std::string &old_path) {
  auto o = text_lines(old);
  const auto u = text_lines(update);
  // csd appends new columns at the end: older rows get them as empty cells
  if (!o.empty() && !u.empty() && u.front().size() > o.front().size() &&
      u.front().compare(0, o.front().size() + 1, o.front() + sep) == 0) {
    const std::string pad(
        std::count(u.front().begin() + static_cast<long>(o.front().size()), u.front().end(), sep),
        sep);
    for (std::size_t i = 1; i < o.size(); ++i)
      o[i] += pad;
    o.front() = u.front();
  }
  if (o.empty() || u.empty() || o.front() != u.front())
    throw InputError(old_path +
                     " has other columns than csd's table now; rerun the scenes and collect them "
                     "with --replace (rows of older analyses cannot be redone without their "
                     "series).");
  auto key = [sep](const std::string &line) { return line.substr(0, line.find(sep)); };
  std::map<std::string, bool> fresh;
  for (std::size_t i = 1; i < u.size(); ++i)
    fresh[key(u[i])] = true;
  std::vector<std::pair<std::string, std::string>> rows;
  for (std::size_t i = 1; i < o.size(); ++i)
    if (!fresh.count(key(o[i]))) rows.emplace_back(key(o[i]), o[i]);
  for (std::size_t i = 1; i < u.size(); ++i)
    rows.emplace_back(key(u[i]), u[i]);
  std::sort(rows.begin(), rows.end());
  std::string out = u.front() + "\n";
  for (const auto &r : rows)
    out += r.second + "\n";
  return out;
}

/* ---------------------------------------------------------------------- */
void clogged_from_scenes(std::vector<RunRow> &rows, const std::string &scenes_tsv_path) {
  std::ifstream in(scenes_tsv_path);
  if (!in) throw ParseError(scenes_tsv_path, 0, "the file cannot be opened.");
  std::map<std::string, std::string> status;
  std::string line;
  std::getline(in, line); // header
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    std::istringstream s(line);
    std::string scene, st;
    if (!std::getline(s, scene, '\t') || !std::getline(s, st, '\t'))
      throw ParseError(scenes_tsv_path, n, "a row needs a scene and a status (tab-separated).");
    status[scene] = st;
  }
  for (auto &r : rows) {
    const auto it = status.find(r.source);
    if (it == status.end())
      throw InputError(scenes_tsv_path + " has no scene " + r.source +
                       ", so whether it clogged is unknown: give the scenes table of its runs.");
    r.clogged = it->second == "clogged";
  }
}

} // namespace csd
