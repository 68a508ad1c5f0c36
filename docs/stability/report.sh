#!/usr/bin/env bash
# docs/stability.md from the study's committed results (results.csv, collision.csv,
# convergence/*.csv) and the prose in report.md.in; figures by gnuplot into docs/stability/.
#   docs/stability/report.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)

collision=$(awk -F, 'NR == 1 {next} {e[$2 "," $1] = $3; n[$2] = 1}
  END {print "| steps per contact t_c/dt | kn = 2e5 | kn = 2e8 |"; print "|---|---|---|";
       for (k = 5; k <= 200; k++) if (k in n) printf "| %d | %s | %s |\n", k, e[k ",2e5"], e[k ",2e8"]}' \
  "$here/collision.csv")

runs=$(awk -F, 'NR == 1 {next} $7 == 0.05 {
    printf "| %s | %s | %s | %.4g | %.4f | %.3g | %.1f | %.3f +- %.3f (%.3f) | %.3f +- %.3f (%.3f) | %.3f +- %.3f | %.0f-%.0f | %.0f | %.0f | %.0f |\n",
      $1, $8, $2, $3, $6, $4, $5, $9, $10, $11, $12, $13, $14, $18, $19, $16, $17, $22, $20, $21}
  BEGIN {print "| run | window | kn | gamma_n | e (v = 1) | dt | t_c/dt (v = 1) | Q (naive) | dF/dt (naive) | \\|dF/dt\\|/(g Q_mass) | analysed | discharge t | fill wall s | discharge wall s |";
         print "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"}' "$here/results.csv")

tout=$(awk -F, 'NR == 1 {next} $1 == "kn2e5" && $8 == "auto" {
    printf "| %s | %.3f +- %.3f (naive %.3f) | %.3f +- %.3f (naive %.3f) | %.3f +- %.3f |\n", $7, $9, $10, $11, $12, $13, $14, $18, $19}
  BEGIN {print "| output interval | Q | dF/dt | \\|dF/dt\\|/(g Q_mass) |"; print "|---|---|---|---|"}' "$here/results.csv")

# error of dF/dt against analysed span and wall time, every run
plots=""
for f in "$here"/convergence/*.csv; do
  [[ -s $f ]] || continue
  name=$(basename "$f" .csv)
  plots+="'$f' using 2:(abs(\$7/\$6)) skip 1 with linespoints title '$name', "
done
if [[ -n $plots ]] && command -v gnuplot >/dev/null; then
  gnuplot <<GP
set datafile separator ','
set terminal pngcairo size 900,600 noenhanced
set output '$here/error_vs_span.png'
set logscale xy
set xlabel 'analysed discharge span (time units sqrt(d/g); cost: steps = span / dt)'
set ylabel 'relative standard error of dF/dt'
set grid
plot ${plots%, }
GP
fi

# error against core time: csd fit's budget for +-0.01 and its measured curve, from the committed
# reproduction tables (the default soft grains, and the paper's stiffness kn = 2e8)
csd=${SILO_CSD:-$(command -v csd || echo "$here/../../build/analysis/csd")}
res=$here/../results
"$csd" fit "$res/runs.csv" --target-error 0.01 --walltimes "$res/scenes.tsv" --json \
  --error-curve "$here/error_vs_core.csv" > "$here/budget.json"
"$csd" fit "$res/runs-kn2e8.csv" --target-error 0.01 --walltimes "$res/scenes-kn2e8.tsv" --json \
  --error-curve "$here/error_vs_core_kn2e8.csv" > "$here/budget_kn2e8.json"
budget=$(python3 - "$here/budget.json" "$here/budget_kn2e8.json" <<'PY'
import json, sys
print("| shape | grains | runs | C_SD | error | core-hours per run | runs for +-0.01 | core-hours for +-0.01 |")
print("|---|---|---|---|---|---|---|---|")
for path, label in zip(sys.argv[1:], ("kn = 2e5", "kn = 2e8")):
    for shape, f in json.load(open(path)).items():
        if "csd" in f:
            print(f"| {shape} | {label} | {f['n']} | {f['csd']:.3f} | {f['csd_err']:.3f} | "
                  f"{f['core_hours_per_run']:.3f} | {f['runs_needed']} | {f['core_hours_needed']:.2f} |")
PY
)
shapes=$(awk -F, 'FNR > 1 && !seen[$1]++ {printf "%s ", $1}' "$here/error_vs_core.csv")
stiff=$(awk -F, 'FNR > 1 && !seen[$1]++ {printf "%s ", $1}' "$here/error_vs_core_kn2e8.csv")
if command -v gnuplot >/dev/null; then
  gnuplot <<GP
set datafile separator ','
set terminal pngcairo size 900,600 noenhanced
set output '$here/error_vs_core.png'
set logscale xy
set xlabel 'core-hours spent (runs of the shape, mean wall time each)'
set ylabel 'C_SD error of the fit'
set grid
set key outside right
plot for [s in "$shapes"] '$here/error_vs_core.csv' \
       using (strcol(1) eq s ? \$3 : NaN):4 with linespoints title s.' (kn = 2e5)', \
     for [s in "$stiff"] '$here/error_vs_core_kn2e8.csv' \
       using (strcol(1) eq s ? \$3 : NaN):4 with linespoints lw 2 dt 2 title s.' (kn = 2e8)', \
     0.01 with lines lc rgb 'black' dt 3 title '+-0.01'
GP
fi

# each placeholder stands alone on its line of the template
while IFS= read -r line; do
  case $line in
    @COLLISION@) printf '%s\n' "$collision" ;;
    @RUNS@) printf '%s\n' "$runs" ;;
    @TOUT@) printf '%s\n' "$tout" ;;
    @BUDGET@) printf '%s\n' "$budget" ;;
    *) printf '%s\n' "$line" ;;
  esac
done < "$here/report.md.in" > "$here/../stability.md"
echo "report: wrote docs/stability.md" >&2
