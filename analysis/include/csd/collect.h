// Collecting finished sweeps into the committed tables (docs/reproduction/collect.sh): the
// status of each scene, and tables merged by their key so that runs over several sessions add up.
#pragma once

#include "csd/run.h"

#include <string>
#include <vector>

namespace csd {

// The header of scenes_tsv's table (tab-separated).
constexpr const char *kScenesHeader =
    "scene\tstatus\tdischarge_time\tcounted\tremaining\tsegments\twall_s";

// One row of that table per finished scene under the runs directories (inputs/sweep --runs; a
// scene is a subdirectory with a scene.done of "key value" lines, and scene.wall whose first field
// is its wall time in s), by directory name within each runs directory; the header first. A key
// the file lacks is an empty cell.
std::string scenes_tsv(const std::vector<std::string> &runs_dirs);

// The committed table `old` with the rows of `update` merged in: rows are keyed by their first
// field (sep-separated), update's win, and the rows come sorted by key after the header. When
// update's header is old's with columns added at the end, old's rows get those as empty cells;
// any other difference of the headers throws InputError naming `old_path`.
std::string merge_tables(const std::string &old, const std::string &update, char sep,
                         const std::string &old_path);

// Sets the `clogged` of each row from its scene's status in a scenes_tsv table (in.silo's own
// verdict: "clogged", else the silo ran empty or the run was stopped), the rows keyed by their
// source (the scene's name, as collect.sh writes it). collect.sh takes every table's clogged from
// there: in.silo also calls a stall a clog when grains rest over the exit gap (an arch holding
// the last grains), which the series does not show; and the committed rows of tables written
// before csd told a clog from an empty silo have no series left to decide from.
// Throws InputError naming a row whose scene the table does not hold.
void clogged_from_scenes(std::vector<RunRow> &rows, const std::string &scenes_tsv_path);

} // namespace csd
