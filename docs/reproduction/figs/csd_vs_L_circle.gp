# Written by csd; rerun with: gnuplot csd_vs_L_circle.gp (in this directory)
set terminal pngcairo size 800,600 enhanced font ',10'
set output 'csd_vs_L_circle.png'
set grid
set key outside right
set xlabel 'L'
set ylabel 'per-run C_{SD} = |dF/dt| / (g Q)'
set title 'circle: L trend model, chi2/ndof 1.28'
plot 'csd_vs_L_circle.dat' index 0 u 1:2:3 w yerrorbars lc rgb '#1f77b4' pt 7 t 'W = 4', 0.3308481373+(0.009240800393)*(x-7.9) lc rgb '#1f77b4' t 'model, W = 4', 'csd_vs_L_circle.dat' index 1 u 1:2:3 w yerrorbars lc rgb '#ff7f0e' pt 7 t 'W = 6', 0.3308481373+(0.009240800393)*(x-7.9) lc rgb '#ff7f0e' t 'model, W = 6', 'csd_vs_L_circle.dat' index 2 u 1:2:3 w yerrorbars lc rgb '#2ca02c' pt 7 t 'W = 10', 0.3308481373+(0.009240800393)*(x-7.9) lc rgb '#2ca02c' t 'model, W = 10'
set terminal svg size 800,600 enhanced
set output 'csd_vs_L_circle.svg'
set grid
set key outside right
set xlabel 'L'
set ylabel 'per-run C_{SD} = |dF/dt| / (g Q)'
set title 'circle: L trend model, chi2/ndof 1.28'
plot 'csd_vs_L_circle.dat' index 0 u 1:2:3 w yerrorbars lc rgb '#1f77b4' pt 7 t 'W = 4', 0.3308481373+(0.009240800393)*(x-7.9) lc rgb '#1f77b4' t 'model, W = 4', 'csd_vs_L_circle.dat' index 1 u 1:2:3 w yerrorbars lc rgb '#ff7f0e' pt 7 t 'W = 6', 0.3308481373+(0.009240800393)*(x-7.9) lc rgb '#ff7f0e' t 'model, W = 6', 'csd_vs_L_circle.dat' index 2 u 1:2:3 w yerrorbars lc rgb '#2ca02c' pt 7 t 'W = 10', 0.3308481373+(0.009240800393)*(x-7.9) lc rgb '#2ca02c' t 'model, W = 10'
