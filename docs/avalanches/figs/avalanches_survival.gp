# Written by csd; rerun with: gnuplot avalanches_survival.gp (in this directory)
set terminal pngcairo size 900,600 enhanced font ',10'
set output 'avalanches_survival.png'
set grid
set logscale y
set key outside right
set xlabel 'avalanche size s (grains)'
set ylabel 'P(S >= s)'
plot 'avalanches_survival.dat' index 0 u 1:2 w steps lw 2 lc 1 dt 1 t 'none, W 3', 'avalanches_survival.dat' index 1 u 1:2 w steps lw 2 lc 2 dt 1 t 'bar10, W 3, L 3.2', 'avalanches_survival.dat' index 2 u 1:2 w steps lw 2 lc 3 dt 1 t 'bar10, W 3, L 6.3', 'avalanches_survival.dat' index 3 u 1:2 w steps lw 2 lc 4 dt 1 t 'bar10, W 4, L 3.2', 'avalanches_survival.dat' index 4 u 1:2 w steps lw 2 lc 5 dt 1 t 'circle, W 3, L 1.6', 'avalanches_survival.dat' index 5 u 1:2 w steps lw 2 lc 6 dt 1 t 'circle, W 3, L 3.2', 'avalanches_survival.dat' index 6 u 1:2 w steps lw 2 lc 7 dt 1 t 'circle, W 3, L 4.7', 'avalanches_survival.dat' index 7 u 1:2 w steps lw 2 lc 8 dt 1 t 'circle, W 3, L 6.3', 'avalanches_survival.dat' index 8 u 1:2 w steps lw 2 lc 1 dt 2 t 'circle, W 3, L 9.5', 'avalanches_survival.dat' index 9 u 1:2 w steps lw 2 lc 2 dt 2 t 'triangle, W 3, L 3.2', 'avalanches_survival.dat' index 10 u 1:2 w steps lw 2 lc 3 dt 2 t 'triangle, W 3, L 6.3', 'avalanches_survival.dat' index 11 u 1:2 w steps lw 2 lc 4 dt 2 t 'triangle, W 4, L 3.2'
set terminal svg size 900,600 enhanced
set output 'avalanches_survival.svg'
set grid
set logscale y
set key outside right
set xlabel 'avalanche size s (grains)'
set ylabel 'P(S >= s)'
plot 'avalanches_survival.dat' index 0 u 1:2 w steps lw 2 lc 1 dt 1 t 'none, W 3', 'avalanches_survival.dat' index 1 u 1:2 w steps lw 2 lc 2 dt 1 t 'bar10, W 3, L 3.2', 'avalanches_survival.dat' index 2 u 1:2 w steps lw 2 lc 3 dt 1 t 'bar10, W 3, L 6.3', 'avalanches_survival.dat' index 3 u 1:2 w steps lw 2 lc 4 dt 1 t 'bar10, W 4, L 3.2', 'avalanches_survival.dat' index 4 u 1:2 w steps lw 2 lc 5 dt 1 t 'circle, W 3, L 1.6', 'avalanches_survival.dat' index 5 u 1:2 w steps lw 2 lc 6 dt 1 t 'circle, W 3, L 3.2', 'avalanches_survival.dat' index 6 u 1:2 w steps lw 2 lc 7 dt 1 t 'circle, W 3, L 4.7', 'avalanches_survival.dat' index 7 u 1:2 w steps lw 2 lc 8 dt 1 t 'circle, W 3, L 6.3', 'avalanches_survival.dat' index 8 u 1:2 w steps lw 2 lc 1 dt 2 t 'circle, W 3, L 9.5', 'avalanches_survival.dat' index 9 u 1:2 w steps lw 2 lc 2 dt 2 t 'triangle, W 3, L 3.2', 'avalanches_survival.dat' index 10 u 1:2 w steps lw 2 lc 3 dt 2 t 'triangle, W 3, L 6.3', 'avalanches_survival.dat' index 11 u 1:2 w steps lw 2 lc 4 dt 2 t 'triangle, W 4, L 3.2'
