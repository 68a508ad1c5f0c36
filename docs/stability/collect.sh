#!/usr/bin/env bash
# Collect the study's runs into docs/stability/results.csv (one row per run and output interval)
# and docs/stability/convergence/*.csv (error against analysed span and wall time).
#   docs/stability/collect.sh BUILD_DIR RUN_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$1
runs=$2
csd=$build/analysis/csd
mkdir -p "$here/convergence"
out=$here/results.csv
echo "run,kn,gamma_n,dt,tc_over_dt,restitution,tout,window,Q,Q_err,Q_err_naive,dFdt,dFdt_err,dFdt_err_naive,r_F,tmin,tmax,csd_ratio,csd_ratio_err,fill_wall_s,discharge_wall_s,discharge_time,fill_steps,discharge_steps" > "$out"
for d in "$runs"/*/; do
  name=$(basename "$d")
  [[ -f $d/scene.series.txt ]] || { echo "collect: $name has no series yet, left out" >&2; continue; }
  # key=value of the scene's own report lines (the echoed print commands start with "print")
  val() { awk -v key="$2" -v pat="$1" '$0 ~ pat {for (i = 1; i <= NF; i++) if (index($i, key "=") == 1) {
    sub(/^[^=]*=/, "", $i); sub(/;$/, "", $i); print $i; exit}}' "$d/scene.log"; }
  kn=$(val '^SiloCSD: kn=' kn)
  gamma=$(val '^SiloCSD: kn=' gamma_n)
  dt=$(val '^SiloCSD: t_contact=' dt)
  e=$("$csd" stability --model hertz --kn "$kn" --gamma-n "$gamma" --v 1 --json |
    awk -F: '/"restitution"/ {gsub(/[ ,]/, "", $2); print $2}')
  tc=$("$csd" stability --model hertz --kn "$kn" --gamma-n "$gamma" --v 1 --json |
    awk -F: '/"contact_time"/ {gsub(/[ ,]/, "", $2); print $2}')
  # wall time: runs before the opening (fill) and after it (discharge), from the log
  read -r fill dis < <(awk '/^reset_timestep/ {open = 1} /^Loop time of/ {if (open) d += $4; else f += $4}
    END {printf "%.1f %.1f\n", f, d}' "$d/scene.log")
  # simulated discharge time: the series' last time (the run may have been stopped at tmax)
  tdis=$(awk '!/^#/ {t = $2} END {print t}' "$d/scene.series.txt")
  tfill=$(awk '/^SiloCSD: settled at t =/ {print $6; exit}' "$d/scene.log")
  # output interval 0.05, 0.1, 0.2, 0.5 (every k-th row of the series) in the automatic window,
  # and the first 30 time units at 0.05 (the window every run of the study reached)
  for spec in 1:auto 2:auto 4:auto 10:auto 1:30; do
    every=${spec%%:*}
    window=${spec##*:}
    series=$d/series.every$every.txt
    awk -v k=$every '/^#/ {print; next} {if (n++ % k == 0) print}' "$d/scene.series.txt" > "$series"
    range=()
    [[ $window != auto ]] && range=(--tmin 0 --tmax "$window")
    json=$("$csd" run -q "$series" "${range[@]}" --shape circle --W 6 --L 6.3 --json)
    get() { echo "$json" | awk -F: -v key="\"$1\"" '$1 ~ key {gsub(/[ ,]/, "", $2); print $2; exit}'; }
    tout=$(awk -v k=$every 'BEGIN {printf "%g", 0.05 * k}')
    Q=$(get Q); dQ=$(get Q_err); dQn=$(get Q_err_ols); Qm=$(get Q_mass); dQm=$(get Q_mass_err)
    F=$(get dFdt); dF=$(get dFdt_err); dFn=$(get dFdt_err_ols)
    awk -v n=$name -v kn=$kn -v g=$gamma -v dt=$dt -v tc=$tc -v e=$e -v tout=$tout -v Q=$Q -v dQ=$dQ \
      -v dQn=$dQn -v Qm=$Qm -v dQm=$dQm -v F=$F -v dF=$dF -v dFn=$dFn -v r="$(get r_F)" -v a="$(get tmin)" -v b="$(get tmax)" \
      -v fill=$fill -v dis=$dis -v td=$tdis -v w=$window -v tf=$tfill 'BEGIN {
        c = -F / Qm; ce = (c < 0 ? -c : c) * sqrt((dF / F)^2 + (dQm / Qm)^2)    # |dF/dt| / (g Q_mass), g = 1
        printf "%s,%s,%s,%s,%.2f,%.4f,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%.4f,%.4f,%s,%s,%s,%.0f,%.0f\n",
          n, kn, g, dt, tc / dt, e, tout, w, Q, dQ, dQn, F, dF, dFn, r, a, b, c, ce, fill, dis, td,
          tf / dt, td / dt}' >> "$out"
  done
  "$csd" convergence -q "$d/scene.series.txt" --log "$d/scene.log" --csv > "$here/convergence/$name.csv" || true
done
echo "collect: $(($(wc -l < "$out") - 1)) rows in $out" >&2
