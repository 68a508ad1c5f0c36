# Written by csd; rerun with: gnuplot exit.gp (in circle-exit)
set terminal pngcairo size 800,600 enhanced font ',10'
set output 'exit.png'
set grid
set xlabel '2x/W'
set ylabel 'normalised by the centre'
set xrange [-1:1]
set yrange [0:1.3]
set key bottom center
plot 'exit.dat' u 1:2 w p pt 7 t 'v/v(0)', sqrt(1-x*x) t 'sqrt(1-(2x/W)^2)', 'exit.dat' u 1:3 w p pt 5 t 'phi/phi(0)', (1-x*x)**(1.0/-39.4009) t '(1-(2x/W)^2)^{1/nu}, nu = -39.4009'

set terminal svg size 800,600 enhanced
set output 'exit.svg'
set grid
set xlabel '2x/W'
set ylabel 'normalised by the centre'
set xrange [-1:1]
set yrange [0:1.3]
set key bottom center
plot 'exit.dat' u 1:2 w p pt 7 t 'v/v(0)', sqrt(1-x*x) t 'sqrt(1-(2x/W)^2)', 'exit.dat' u 1:3 w p pt 5 t 'phi/phi(0)', (1-x*x)**(1.0/-39.4009) t '(1-(2x/W)^2)^{1/nu}, nu = -39.4009'

