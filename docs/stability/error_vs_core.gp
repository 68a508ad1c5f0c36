# Written by csd; rerun with: gnuplot error_vs_core.gp (in this directory)
set terminal pngcairo size 900,600 enhanced font ',10'
set output 'error_vs_core.png'
set logscale xy
set grid
set key outside right
set xlabel 'core-hours spent (runs of the shape, mean wall time each)' noenhanced
set ylabel 'C_SD error of the fit' noenhanced
plot 'error_vs_core.dat' index 0 u 1:2 w lp t 'bar10 (kn = 2e5)' noenhanced, '' index 1 u 1:2 w lp t 'bar12 (kn = 2e5)' noenhanced, '' index 2 u 1:2 w lp t 'bar4 (kn = 2e5)' noenhanced, '' index 3 u 1:2 w lp t 'bar6 (kn = 2e5)' noenhanced, '' index 4 u 1:2 w lp t 'bar8 (kn = 2e5)' noenhanced, '' index 5 u 1:2 w lp t 'circle (kn = 2e5)' noenhanced, '' index 6 u 1:2 w lp t 'diamond (kn = 2e5)' noenhanced, '' index 7 u 1:2 w lp t 'ellipse1 (kn = 2e5)' noenhanced, '' index 8 u 1:2 w lp t 'ellipse2 (kn = 2e5)' noenhanced, '' index 9 u 1:2 w lp t 'itriangle (kn = 2e5)' noenhanced, '' index 10 u 1:2 w lp t 'square (kn = 2e5)' noenhanced, '' index 11 u 1:2 w lp t 'triangle (kn = 2e5)' noenhanced, '' index 12 u 1:2 w lp lw 2 dt 2 t 'bar10 (kn = 2e8)' noenhanced, '' index 13 u 1:2 w lp lw 2 dt 2 t 'circle (kn = 2e8)' noenhanced, '' index 14 u 1:2 w lp lw 2 dt 2 t 'ellipse1 (kn = 2e8)' noenhanced, '' index 15 u 1:2 w lp lw 2 dt 2 t 'ellipse2 (kn = 2e8)' noenhanced, '' index 16 u 1:2 w lp lw 2 dt 2 t 'triangle (kn = 2e8)' noenhanced, 0.01 w l lc rgb 'black' dt 3 t '+-0.01' noenhanced
set terminal svg size 900,600 enhanced
set output 'error_vs_core.svg'
set logscale xy
set grid
set key outside right
set xlabel 'core-hours spent (runs of the shape, mean wall time each)' noenhanced
set ylabel 'C_SD error of the fit' noenhanced
plot 'error_vs_core.dat' index 0 u 1:2 w lp t 'bar10 (kn = 2e5)' noenhanced, '' index 1 u 1:2 w lp t 'bar12 (kn = 2e5)' noenhanced, '' index 2 u 1:2 w lp t 'bar4 (kn = 2e5)' noenhanced, '' index 3 u 1:2 w lp t 'bar6 (kn = 2e5)' noenhanced, '' index 4 u 1:2 w lp t 'bar8 (kn = 2e5)' noenhanced, '' index 5 u 1:2 w lp t 'circle (kn = 2e5)' noenhanced, '' index 6 u 1:2 w lp t 'diamond (kn = 2e5)' noenhanced, '' index 7 u 1:2 w lp t 'ellipse1 (kn = 2e5)' noenhanced, '' index 8 u 1:2 w lp t 'ellipse2 (kn = 2e5)' noenhanced, '' index 9 u 1:2 w lp t 'itriangle (kn = 2e5)' noenhanced, '' index 10 u 1:2 w lp t 'square (kn = 2e5)' noenhanced, '' index 11 u 1:2 w lp t 'triangle (kn = 2e5)' noenhanced, '' index 12 u 1:2 w lp lw 2 dt 2 t 'bar10 (kn = 2e8)' noenhanced, '' index 13 u 1:2 w lp lw 2 dt 2 t 'circle (kn = 2e8)' noenhanced, '' index 14 u 1:2 w lp lw 2 dt 2 t 'ellipse1 (kn = 2e8)' noenhanced, '' index 15 u 1:2 w lp lw 2 dt 2 t 'ellipse2 (kn = 2e8)' noenhanced, '' index 16 u 1:2 w lp lw 2 dt 2 t 'triangle (kn = 2e8)' noenhanced, 0.01 w l lc rgb 'black' dt 3 t '+-0.01' noenhanced
