# Written by csd; rerun with: gnuplot q_dfdt_vs_L_ellipse1.gp (in this directory)
set terminal pngcairo size 800,800 enhanced font ',10'
set output 'q_dfdt_vs_L_ellipse1.png'
set multiplot layout 2,1 title 'ellipse1'
set grid
set xlabel 'L'
set key outside right
set ylabel 'Q'
plot 'q_dfdt_vs_L_ellipse1.dat' index 0 u 1:2:3 w yerrorbars pt 7 lc 1 t 'W = 4', 2.846032522 dt 3 lc 1 t 'Q_{no}, W = 4', 'q_dfdt_vs_L_ellipse1.dat' index 1 u 1:2:3 w yerrorbars pt 7 lc 2 t 'W = 6', 6.136174516 dt 3 lc 2 t 'Q_{no}, W = 6', 'q_dfdt_vs_L_ellipse1.dat' index 2 u 1:2:3 w yerrorbars pt 7 lc 3 t 'W = 10', 15.75948062 dt 3 lc 3 t 'Q_{no}, W = 10'
set ylabel '|dF/dt|'
plot 'q_dfdt_vs_L_ellipse1.dat' index 0 u 1:4:5 w yerrorbars pt 7 lc 1 t 'W = 4', 'q_dfdt_vs_L_ellipse1.dat' index 1 u 1:4:5 w yerrorbars pt 7 lc 2 t 'W = 6', 'q_dfdt_vs_L_ellipse1.dat' index 2 u 1:4:5 w yerrorbars pt 7 lc 3 t 'W = 10'
unset multiplot
set terminal svg size 800,800 enhanced
set output 'q_dfdt_vs_L_ellipse1.svg'
set multiplot layout 2,1 title 'ellipse1'
set grid
set xlabel 'L'
set key outside right
set ylabel 'Q'
plot 'q_dfdt_vs_L_ellipse1.dat' index 0 u 1:2:3 w yerrorbars pt 7 lc 1 t 'W = 4', 2.846032522 dt 3 lc 1 t 'Q_{no}, W = 4', 'q_dfdt_vs_L_ellipse1.dat' index 1 u 1:2:3 w yerrorbars pt 7 lc 2 t 'W = 6', 6.136174516 dt 3 lc 2 t 'Q_{no}, W = 6', 'q_dfdt_vs_L_ellipse1.dat' index 2 u 1:2:3 w yerrorbars pt 7 lc 3 t 'W = 10', 15.75948062 dt 3 lc 3 t 'Q_{no}, W = 10'
set ylabel '|dF/dt|'
plot 'q_dfdt_vs_L_ellipse1.dat' index 0 u 1:4:5 w yerrorbars pt 7 lc 1 t 'W = 4', 'q_dfdt_vs_L_ellipse1.dat' index 1 u 1:4:5 w yerrorbars pt 7 lc 2 t 'W = 6', 'q_dfdt_vs_L_ellipse1.dat' index 2 u 1:4:5 w yerrorbars pt 7 lc 3 t 'W = 10'
unset multiplot
