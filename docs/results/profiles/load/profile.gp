# Written by csd; rerun with: gnuplot profile.gp (in load)
set terminal pngcairo size 800,800 enhanced font ',10'
set output 'profile.png'
set multiplot layout 2,1
set grid
set xlabel 's/P (arc length / outline length)'
set ylabel 'normal force per bin (f.n, < 0 pressing)'
plot 'profile.0.dat' u 1:5 w lp t 'circle', 'profile.1.dat' u 1:5 w lp t 'triangle'
set ylabel 'tangential force per bin (f.t)'
plot 'profile.0.dat' u 1:6 w lp t 'circle', 'profile.1.dat' u 1:6 w lp t 'triangle'
unset multiplot

set terminal svg size 800,800 enhanced
set output 'profile.svg'
set multiplot layout 2,1
set grid
set xlabel 's/P (arc length / outline length)'
set ylabel 'normal force per bin (f.n, < 0 pressing)'
plot 'profile.0.dat' u 1:5 w lp t 'circle', 'profile.1.dat' u 1:5 w lp t 'triangle'
set ylabel 'tangential force per bin (f.t)'
plot 'profile.0.dat' u 1:6 w lp t 'circle', 'profile.1.dat' u 1:6 w lp t 'triangle'
unset multiplot

