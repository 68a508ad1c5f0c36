# Written by csd; rerun with: gnuplot avalanches_vs_L.gp (in this directory)
set terminal pngcairo size 900,600 enhanced font ',10'
set output 'avalanches_vs_L.png'
set grid
set logscale y
set key outside right
set xlabel 'L (d)'
set ylabel '<s> (grains)'
plot 'avalanches_vs_L.dat' index 0 u 1:2:3 w yerrorlines pt 5 lc 1 t 'bar10, W = 3', 'avalanches_vs_L.dat' index 1 u 1:2:3 w yerrorlines pt 6 lc 2 t 'bar10, W = 4', 'avalanches_vs_L.dat' index 2 u 1:2:3 w yerrorlines pt 7 lc 3 t 'circle, W = 3', 'avalanches_vs_L.dat' index 3 u 1:2:3 w yerrorlines pt 8 lc 4 t 'triangle, W = 3', 'avalanches_vs_L.dat' index 4 u 1:2:3 w yerrorlines pt 9 lc 5 t 'triangle, W = 4', 74.8 dt 3 lw 2 lc rgb 'black' t 'no obstacle, W = 3'
set terminal svg size 900,600 enhanced
set output 'avalanches_vs_L.svg'
set grid
set logscale y
set key outside right
set xlabel 'L (d)'
set ylabel '<s> (grains)'
plot 'avalanches_vs_L.dat' index 0 u 1:2:3 w yerrorlines pt 5 lc 1 t 'bar10, W = 3', 'avalanches_vs_L.dat' index 1 u 1:2:3 w yerrorlines pt 6 lc 2 t 'bar10, W = 4', 'avalanches_vs_L.dat' index 2 u 1:2:3 w yerrorlines pt 7 lc 3 t 'circle, W = 3', 'avalanches_vs_L.dat' index 3 u 1:2:3 w yerrorlines pt 8 lc 4 t 'triangle, W = 3', 'avalanches_vs_L.dat' index 4 u 1:2:3 w yerrorlines pt 9 lc 5 t 'triangle, W = 4', 74.8 dt 3 lw 2 lc rgb 'black' t 'no obstacle, W = 3'
