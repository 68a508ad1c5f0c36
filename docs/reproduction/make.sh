#!/usr/bin/env bash
# docs/reproduction.md and its figures from the committed results, without LAMMPS:
#   bash docs/reproduction/make.sh [path/to/csd]
# Reads docs/results/runs.csv (one row per scene of the grid, `csd table --format csv`),
# docs/results/runs-NAME.csv (some scenes with one setting changed, optional; the names in
# `variants` below, from collect.sh --variant) and docs/results/snapshots/*.png;
# writes docs/results/csd.csv (shape,csd,csd_err,runs,...), docs/results/csd.md, the figures in
# docs/reproduction/figs/ and docs/reproduction.md from the prose in report.md.in.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
res=$(cd "$here/../results" && pwd)
csd=${1:-${SILO_CSD:-csd}}
command -v "$csd" >/dev/null || { echo "make.sh: no csd ($csd); give its path" >&2; exit 2; }
figs=$here/figs
mkdir -p "$figs"
rm -f "$figs"/*.dat "$figs"/*.gp "$figs"/*.png "$figs"/*.svg # only what these results draw
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

runs=$res/runs.csv
# the shapes in the report's order (inputs/shapes.tsv's, or $SILO_SHAPES's): the paper's, then
# those beyond it; the tables leave out the no-obstacle scene, the snapshots show it
all_shapes=$("$csd" shapes)
shapes=$(grep -vx none <<< "$all_shapes" | tr '\n' ' ')
"$csd" fit "$runs" --csv -o "$res/csd.csv"
"$csd" fit "$runs" --markdown -o "$res/csd.md"
"$csd" fit "$runs" > "$tmp/fit.txt"
"$csd" plot "$runs" --out "$figs" > /dev/null
# (fewer than two widths of no-obstacle runs: the report says why instead)
"$csd" beverloo "$runs" --plot "$figs" > "$tmp/beverloo.txt" 2> "$tmp/beverloo.err" ||
  grep -v '^/' "$tmp/beverloo.err" > "$tmp/beverloo.txt"

# column of a header name in a CSV file
col() { head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }

# C_SD per exit width: the same fit over the runs of one W
cw=$(col "$runs" W)
# the exit widths with obstacle runs (the no-obstacle runs enter only the Beverloo fit)
widths=$(awk -F, -v c="$cw" 'NR > 1 && $c > 0 && $2 != "none" {print $c}' "$runs" | sort -nu)
perw="| shape | $(printf '%s\n' $widths |
  awk '{printf "%sW = %s d", (NR > 1 ? " | " : ""), $1}') |"$'\n'
nw=$(printf '%s\n' $widths | wc -l)
perw+="|---|$(printf '%.0s---|' $(seq "$nw"))"$'\n'
declare -A cell
for W in $widths; do
  awk -F, -v c="$cw" -v w="$W" 'NR == 1 || $c == w' "$runs" > "$tmp/w.csv"
  if "$csd" fit "$tmp/w.csv" --csv -o "$tmp/w.fit.csv" 2> /dev/null; then
    while IFS=, read -r shape c e n rest; do
      [[ $shape == shape ]] && continue
      cell[$shape,$W]=$([[ -n $c ]] && printf '%.3f ± %.3f (%s)' "$c" "$e" "$n" || echo "- (0)")
    done < "$tmp/w.fit.csv"
  fi
done
for shape in $shapes; do
  row="| $shape |"
  for W in $widths; do
    row+=" ${cell[$shape,$W]:--} |"
  done
  perw+="$row"$'\n'
done

# |dF/dt| / (g Q_mass) run by run, by L, one table per W: how constant C_SD is
ratio=""
cl=$(col "$runs" L); cq=$(col "$runs" Q); cqm=$(col "$runs" Q_mass); cqme=$(col "$runs" Q_mass_err)
cf=$(col "$runs" dFdt); cfe=$(col "$runs" dFdt_err); ct0=$(col "$runs" tmin); ct1=$(col "$runs" tmax)
cols=(-v cw="$cw" -v cl="$cl" -v cq="$cq" -v cqm="$cqm" -v cqme="$cqme" -v cf="$cf" -v cfe="$cfe"
  -v c0="$ct0" -v c1="$ct1" -v cqe="$(col "$runs" Q_err)")
# awk: one run's |dF/dt| / (g Q_mass) with its error to p decimals, * if the fits leave it out
ratio_fn='function ratio(p,   r, e) {r = -$cf / $cqm; e = (r > 0 ? r : -r) * sqrt(($cfe / $cf) ^ 2 + ($cqme / $cqm) ^ 2)
  return sprintf("%." p "f ± %." p "f%s", r, e, $cq * ($c1 - $c0) < 200 ? "*" : "")}'
for W in $widths; do
  ratio+="W = $W d (runs left out of the fits marked *):"$'\n\n'
  ratio+=$(awk -F, -v w="$W" -v shapes="$shapes" "${cols[@]}" "$ratio_fn"'
    NR == 1 || $cw != w || $2 == "none" {next}
    {v[$2, $cl] = ratio(2); L[$cl] = 1; S[$2] = 1}
    END {n = 0; for (l in L) ls[++n] = l + 0
         for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (ls[j] < ls[i]) {t = ls[i]; ls[i] = ls[j]; ls[j] = t}
         printf "| shape |"; for (i = 1; i <= n; i++) printf " L = %g |", ls[i]; print ""
         printf "|---|"; for (i = 1; i <= n; i++) printf "---|"; print ""
         ns = split(shapes, order, " ")
         for (k = 1; k <= ns; k++) {s = order[k]; if (!(s in S)) continue
           printf "| %s |", s
           for (i = 1; i <= n; i++) {x = v[s, ls[i]]; if (x == "") for (l in L) if (l + 0 == ls[i] && v[s, l] != "") x = v[s, l]
             printf " %s |", (x == "" ? "-" : x)}
           print ""}}' "$runs")$'\n\n'
done

# loading-band width W_band = C_SD * W_flow, W_flow = the silo width (34 d; the paper's 210 mm)
wband=$(awk -F, 'NR == 1 {next} $2 != "" {printf "| %s | %.3f ± %.3f | %.1f ± %.1f | %.0f ± %.0f |\n",
    $1, $2, $3, 34 * $2, 34 * $3, 34 * $2 * 6.35, 34 * $3 * 6.35}
  BEGIN {print "| shape | C_SD | W_band (d) | W_band (mm, d = 6.35 mm) |"; print "|---|---|---|---|"}' \
  "$res/csd.csv")

# free-intercept check and scatter, per shape
check=$(awk -F, 'NR == 1 {next} $2 != "" {
    printf "| %s | %s | %s | %.1f/%s | %s | %s |\n", $1, $4, $5, $7, $8,
      ($9 == "" ? "-" : sprintf("%.3f ± %.3f", $11, $12)),
      ($9 == "" ? "-" : sprintf("%.2f ± %.2f", $9, $10))}
  BEGIN {print "| shape | runs | left out | chi2/ndof | free-intercept slope | intercept |";
         print "|---|---|---|---|---|---|"}' "$res/csd.csv")

# A variant (runs-NAME.csv: the same scenes with one setting changed) beside the default runs
# of the same scenes (shape, W, L): their fits over those scenes and over all default runs, and
# run by run |dF/dt| / (g Q_mass) and Q.
variant() { # name, the variant's label, the defaults' label
  local file=$res/runs-$1.csv new=$2 old=$3
  if [[ ! -s $file ]]; then echo "(no runs-$1.csv committed yet)"; return; fi
  [[ $(head -1 "$file") == "$(head -1 "$runs")" ]] ||
    { echo "make.sh: $file and $runs have different columns" >&2; exit 2; }
  awk -F, -v cw="$cw" -v cl="$cl" 'NR == FNR {if (FNR > 1) s[$2, $cw, $cl + 0] = 1; next}
    FNR == 1 || (($2, $cw, $cl + 0) in s)' "$file" "$runs" > "$tmp/same.csv"
  "$csd" fit "$file" --csv -o "$tmp/variant.fit.csv"
  "$csd" fit "$tmp/same.csv" --csv -o "$tmp/same.fit.csv"
  awk -F, -v new="$new" -v old="$old" '
      FILENAME == ARGV[1] {if (FNR > 1) all[$1] = sprintf("%.3f ± %.3f (%s runs)", $2, $3, $4); next}
      FILENAME == ARGV[2] {if (FNR > 1 && $2 != "") same[$1] = sprintf("%.3f ± %.3f (%s runs)", $2, $3, $4); next}
      FNR > 1 && $2 != "" {printf "| %s | %.3f ± %.3f (%s runs) | %s | %s |\n", $1, $2, $3, $4, same[$1], all[$1]}
      BEGIN {printf "| shape | %s | %s, the same scenes | %s, all runs |\n", new, old, old; print "|---|---|---|---|"}' \
    "$res/csd.csv" "$tmp/same.fit.csv" "$tmp/variant.fit.csv"
  printf '\nRun by run, |dF/dt| / (g Q_mass) and Q (grains per time unit; * = left out of the fits):\n\n'
  printf '| shape | W | L | C_SD, %s | Q, %s | C_SD, %s | Q, %s |\n' "$new" "$new" "$old" "$old"
  echo "|---|---|---|---|---|---|---|"
  awk -F, "${cols[@]}" "$ratio_fn"'
    FNR == 1 {next}
    {q = sprintf("%.2f ± %.2f", $cq, $cqe)}
    NR == FNR {same[$2, $cw, $cl + 0] = ratio(3) " | " q; next}
    {printf "| %s | %g | %g | %s | %s | %s |\n", $2, $cw, $cl, ratio(3), q, same[$2, $cw, $cl + 0]}' \
    "$tmp/same.csv" "$file" | LC_ALL=C sort -t'|' -k2,2 -k3,3n -k4,4n
}
# the variants the report shows (@VARIANT NAME@): the variant's label|the defaults' label
declare -A variants=([kn2e8]="kn = 2e8|kn = 2e5" [thick2]="2 d thick|1 d thick"
  [thick4]="4 d thick|1 d thick" [ellcentres]="centres 4.62 d|envelope 4.62 d"
  [seeds]="other seeds|the grid's seed" [pair2d]="2d kernel, in.silo now|stock kernel, earlier")

# C_SD of the bars against their width, from the series of csd plot's csd_vs_width.dat
width="(fewer than two bar widths fitted)"
if [[ -s $figs/csd_vs_width.dat ]]; then
  width=$(awk '/^# / && NR > 1 {k++; name[k] = substr($0, 3); next} /^#/ || NF == 0 {next}
      {v[k, $1] = sprintf("%.3f ± %.3f", $2, $3); w[$1] = 1}
      END {printf "| bar width (d) |"; for (i = 1; i <= k; i++) printf " %s |", name[i]; print ""
           printf "|---|"; for (i = 1; i <= k; i++) printf "---|"; print ""
           n = 0; for (x in w) ws[++n] = x + 0
           for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (ws[j] < ws[i]) {t = ws[i]; ws[i] = ws[j]; ws[j] = t}
           for (j = 1; j <= n; j++) {printf "| %g |", ws[j]
             for (i = 1; i <= k; i++) {x = ""; for (y in w) if (y + 0 == ws[j]) x = v[i, y]
               printf " %s |", (x == "" ? "-" : x)}
             print ""}}' "$figs/csd_vs_width.dat")
  width+=$'\n\n![C_SD against bar width](reproduction/figs/csd_vs_width.png)'
fi

shots=""
for s in $all_shapes; do
  if [[ -e $res/snapshots/$s.png ]]; then shots+="![$s](results/snapshots/$s.png) "; fi
done

# the figures of one csd plot stem, one image link per shape
figures() { # stem
  local f s out=""
  for f in "$figs"/"$1"_*.png; do
    [[ -e $f ]] || continue
    s=$(basename "$f" .png); s=${s#"$1"_}
    out+="![$s](reproduction/figs/$(basename "$f"))"$'\n'
  done
  printf '%s' "$out"
}
figlist=$(figures q_dfdt_vs_L)$'\n'
csdlist=$(figures csd_vs_L)$'\n'

excluded=$(grep "left out" "$tmp/fit.txt" | sed 's|^|    |' || true)
[[ -n $excluded ]] || excluded="    (none)"

while IFS= read -r line; do
  case $line in
    @CSD_TABLE@) cat "$res/csd.md" ;;
    @CHECK@) printf '%s\n' "$check" ;;
    @PERW@) printf '%s' "$perw" ;;
    @RATIO@) printf '%s' "$ratio" ;;
    @WBAND@) printf '%s\n' "$wband" ;;
    @BEVERLOO@) sed 's|^|    |' "$tmp/beverloo.txt" ;;
    @VARIANT\ *@)
      v=${line#@VARIANT }; v=${v%@}
      [[ -n ${variants[$v]:-} ]] ||
        { echo "make.sh: report.md.in shows an unknown variant $v (add it to variants)" >&2
          exit 2; }
      variant "$v" "${variants[$v]%%|*}" "${variants[$v]#*|}" ;;
    @WIDTH@) printf '%s\n' "$width" ;;
    @REPLICAS@)
      if [[ -s $res/runs-replicas.csv ]]; then
        "$csd" replicas "$res/runs-replicas.csv" --csv -o "$res/replicas.csv"
        "$csd" replicas "$res/runs-replicas.csv"
      else echo "(no runs-replicas.csv committed yet)"; fi ;;
    @PAIR2D_IDENTITY@) awk -F, 'FNR > 1 {printf "* %s: %d of %d rows identical%s\n", $1, $3, $2,
        ($4 ? ", and the header" : "; the headers differ")}' "$res/pair2d-identity.csv" ;;
    @SNAPSHOTS@) printf '%s\n' "$shots" ;;
    @FIGS_VS_L@) printf '%s' "$figlist" ;;
    @FIGS_CSD_VS_L@) printf '%s' "$csdlist" ;;
    @EXCLUDED@) printf '%s\n' "$excluded" ;;
    @NRUNS@) echo "$(($(wc -l < "$runs") - 1)) runs in docs/results/runs.csv." ;;
    *) printf '%s\n' "$line" ;;
  esac
done < "$here/report.md.in" > "$here/../reproduction.md"
echo "make.sh: wrote docs/reproduction.md, docs/results/csd.{csv,md}, docs/reproduction/figs/" >&2
