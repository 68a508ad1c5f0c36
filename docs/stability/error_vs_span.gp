# Written by csd; rerun with: gnuplot error_vs_span.gp (in this directory)
set terminal pngcairo size 900,600 enhanced font ',10'
set output 'error_vs_span.png'
set logscale xy
set grid
set xlabel 'analysed discharge span (time units sqrt(d/g); cost: steps = span / dt)' noenhanced
set ylabel 'relative standard error of dF/dt' noenhanced
plot 'error_vs_span.dat' index 0 u 1:2 w lp t 'kn2e5' noenhanced, '' index 1 u 1:2 w lp t 'kn2e5_f100' noenhanced, '' index 2 u 1:2 w lp t 'kn2e5_f15' noenhanced, '' index 3 u 1:2 w lp t 'kn2e5_f25' noenhanced, '' index 4 u 1:2 w lp t 'kn2e6' noenhanced, '' index 5 u 1:2 w lp t 'kn2e7' noenhanced, '' index 6 u 1:2 w lp t 'kn2e8' noenhanced
set terminal svg size 900,600 enhanced
set output 'error_vs_span.svg'
set logscale xy
set grid
set xlabel 'analysed discharge span (time units sqrt(d/g); cost: steps = span / dt)' noenhanced
set ylabel 'relative standard error of dF/dt' noenhanced
plot 'error_vs_span.dat' index 0 u 1:2 w lp t 'kn2e5' noenhanced, '' index 1 u 1:2 w lp t 'kn2e5_f100' noenhanced, '' index 2 u 1:2 w lp t 'kn2e5_f15' noenhanced, '' index 3 u 1:2 w lp t 'kn2e5_f25' noenhanced, '' index 4 u 1:2 w lp t 'kn2e6' noenhanced, '' index 5 u 1:2 w lp t 'kn2e7' noenhanced, '' index 6 u 1:2 w lp t 'kn2e8' noenhanced
