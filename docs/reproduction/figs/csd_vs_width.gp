# Written by csd; rerun with: gnuplot csd_vs_width.gp (in this directory)
set terminal pngcairo size 800,600 enhanced font ',10'
set output 'csd_vs_width.png'
set grid
set key left top
set xlabel 'bar width (d)'
set ylabel 'C_{SD}'
set xrange [3:13]
plot 'csd_vs_width.dat' index 0 u ($1+-0.2):2:3 w yerrorlines pt 7 lc 1 t 'W = 4 d', 'csd_vs_width.dat' index 1 u ($1+-0.1):2:3 w yerrorlines pt 7 lc 2 t 'W = 6 d', 'csd_vs_width.dat' index 2 u ($1+0):2:3 w yerrorlines pt 7 lc 3 t 'W = 10 d', 'csd_vs_width.dat' index 3 u ($1+0.1):2:3 w yerrorlines pt 7 lc 4 t 'all W', 'csd_vs_width.dat' index 4 u ($1+0.2):2:3 w yerrorlines pt 6 lc 5 t 'paper (simulation)'
set terminal svg size 800,600 enhanced
set output 'csd_vs_width.svg'
set grid
set key left top
set xlabel 'bar width (d)'
set ylabel 'C_{SD}'
set xrange [3:13]
plot 'csd_vs_width.dat' index 0 u ($1+-0.2):2:3 w yerrorlines pt 7 lc 1 t 'W = 4 d', 'csd_vs_width.dat' index 1 u ($1+-0.1):2:3 w yerrorlines pt 7 lc 2 t 'W = 6 d', 'csd_vs_width.dat' index 2 u ($1+0):2:3 w yerrorlines pt 7 lc 3 t 'W = 10 d', 'csd_vs_width.dat' index 3 u ($1+0.1):2:3 w yerrorlines pt 7 lc 4 t 'all W', 'csd_vs_width.dat' index 4 u ($1+0.2):2:3 w yerrorlines pt 6 lc 5 t 'paper (simulation)'
