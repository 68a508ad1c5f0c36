# Written by csd; rerun with: gnuplot csd_vs_L_beyond.gp (in this directory)
set terminal pngcairo size 900,650 enhanced font ',10'
set output 'csd_vs_L_beyond.png'
set grid
set key outside below
set xlabel 'L (d)'
set ylabel 'C_{SD}'
plot 'csd_vs_L_beyond.dat' index 0 u 1:2:3 w yerrorlines lc rgb '#1f77b4' pt 1 t 'circle, dispersity (box\_w 34, grain\_d 1, dispersity 0.2), W 6', 'csd_vs_L_beyond.dat' index 1 u 1:2:3 w yerrorlines lc rgb '#ff7f0e' pt 2 t 'circle, grain size (box\_w 34, grain\_d 0.5, dispersity 0), W 6', 'csd_vs_L_beyond.dat' index 2 u 1:2:3 w yerrorlines lc rgb '#2ca02c' pt 3 t 'circle, reference (box\_w 34, grain\_d 1, dispersity 0), W 6', 'csd_vs_L_beyond.dat' index 3 u 1:2:3 w yerrorlines lc rgb '#d62728' pt 4 t 'circle, width (box\_w 68, grain\_d 1, dispersity 0), W 6', 'csd_vs_L_beyond.dat' index 4 u 1:2:3 w yerrorlines lc rgb '#9467bd' pt 5 t 'triangle, dispersity (box\_w 34, grain\_d 1, dispersity 0.2), W 6', 'csd_vs_L_beyond.dat' index 5 u 1:2:3 w yerrorlines lc rgb '#8c564b' pt 6 t 'triangle, grain size (box\_w 34, grain\_d 0.5, dispersity 0), W 6', 'csd_vs_L_beyond.dat' index 6 u 1:2:3 w yerrorlines lc rgb '#e377c2' pt 7 t 'triangle, reference (box\_w 34, grain\_d 1, dispersity 0), W 6', 'csd_vs_L_beyond.dat' index 7 u 1:2:3 w yerrorlines lc rgb '#7f7f7f' pt 8 t 'triangle, width (box\_w 68, grain\_d 1, dispersity 0), W 6'
set terminal svg size 900,650 enhanced
set output 'csd_vs_L_beyond.svg'
set grid
set key outside below
set xlabel 'L (d)'
set ylabel 'C_{SD}'
plot 'csd_vs_L_beyond.dat' index 0 u 1:2:3 w yerrorlines lc rgb '#1f77b4' pt 1 t 'circle, dispersity (box\_w 34, grain\_d 1, dispersity 0.2), W 6', 'csd_vs_L_beyond.dat' index 1 u 1:2:3 w yerrorlines lc rgb '#ff7f0e' pt 2 t 'circle, grain size (box\_w 34, grain\_d 0.5, dispersity 0), W 6', 'csd_vs_L_beyond.dat' index 2 u 1:2:3 w yerrorlines lc rgb '#2ca02c' pt 3 t 'circle, reference (box\_w 34, grain\_d 1, dispersity 0), W 6', 'csd_vs_L_beyond.dat' index 3 u 1:2:3 w yerrorlines lc rgb '#d62728' pt 4 t 'circle, width (box\_w 68, grain\_d 1, dispersity 0), W 6', 'csd_vs_L_beyond.dat' index 4 u 1:2:3 w yerrorlines lc rgb '#9467bd' pt 5 t 'triangle, dispersity (box\_w 34, grain\_d 1, dispersity 0.2), W 6', 'csd_vs_L_beyond.dat' index 5 u 1:2:3 w yerrorlines lc rgb '#8c564b' pt 6 t 'triangle, grain size (box\_w 34, grain\_d 0.5, dispersity 0), W 6', 'csd_vs_L_beyond.dat' index 6 u 1:2:3 w yerrorlines lc rgb '#e377c2' pt 7 t 'triangle, reference (box\_w 34, grain\_d 1, dispersity 0), W 6', 'csd_vs_L_beyond.dat' index 7 u 1:2:3 w yerrorlines lc rgb '#7f7f7f' pt 8 t 'triangle, width (box\_w 68, grain\_d 1, dispersity 0), W 6'
