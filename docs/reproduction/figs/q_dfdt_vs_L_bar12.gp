# Written by csd; rerun with: gnuplot q_dfdt_vs_L_bar12.gp (in this directory)
set terminal pngcairo size 800,800 enhanced font ',10'
set output 'q_dfdt_vs_L_bar12.png'
set multiplot layout 2,1 title 'bar12'
set grid
set xlabel 'L'
set key outside right
set ylabel 'Q'
plot 'q_dfdt_vs_L_bar12.dat' index 0 u 1:2:3 w yerrorbars pt 7 lc 1 t 'W = 6', 6.136174516 dt 3 lc 1 t 'Q_{no}, W = 6'
set ylabel '|dF/dt|'
plot 'q_dfdt_vs_L_bar12.dat' index 0 u 1:4:5 w yerrorbars pt 7 lc 1 t 'W = 6'
unset multiplot
set terminal svg size 800,800 enhanced
set output 'q_dfdt_vs_L_bar12.svg'
set multiplot layout 2,1 title 'bar12'
set grid
set xlabel 'L'
set key outside right
set ylabel 'Q'
plot 'q_dfdt_vs_L_bar12.dat' index 0 u 1:2:3 w yerrorbars pt 7 lc 1 t 'W = 6', 6.136174516 dt 3 lc 1 t 'Q_{no}, W = 6'
set ylabel '|dF/dt|'
plot 'q_dfdt_vs_L_bar12.dat' index 0 u 1:4:5 w yerrorbars pt 7 lc 1 t 'W = 6'
unset multiplot
