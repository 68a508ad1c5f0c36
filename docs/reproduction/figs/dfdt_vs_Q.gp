# Written by csd; rerun with: gnuplot dfdt_vs_Q.gp (in /work/main/docs/reproduction/figs)
set terminal pngcairo size 800,600 enhanced font ',10'
set output 'dfdt_vs_Q.png'
set grid
set key left top
set xlabel 'Q (mass per time)'
set ylabel '|dF/dt|'
set xrange [0:*]
set yrange [0:*]
plot 'dfdt_vs_Q.dat' index 0 u 1:3:2:4 w xyerrorbars pt 7 lc 1 t 'bar10', 0.4245975014*x lc 1 t sprintf('C_{SD} = %.3f', 0.4245975014), 'dfdt_vs_Q.dat' index 1 u 1:3:2:4 w xyerrorbars pt 7 lc 2 t 'bar12', 0.48897261*x lc 2 t sprintf('C_{SD} = %.3f', 0.48897261), 'dfdt_vs_Q.dat' index 2 u 1:3:2:4 w xyerrorbars pt 7 lc 3 t 'bar4', 0.223837994*x lc 3 t sprintf('C_{SD} = %.3f', 0.223837994), 'dfdt_vs_Q.dat' index 3 u 1:3:2:4 w xyerrorbars pt 7 lc 4 t 'bar6', 0.2724740122*x lc 4 t sprintf('C_{SD} = %.3f', 0.2724740122), 'dfdt_vs_Q.dat' index 4 u 1:3:2:4 w xyerrorbars pt 7 lc 5 t 'bar8', 0.3424777832*x lc 5 t sprintf('C_{SD} = %.3f', 0.3424777832), 'dfdt_vs_Q.dat' index 5 u 1:3:2:4 w xyerrorbars pt 7 lc 6 t 'circle', 0.3488013922*x lc 6 t sprintf('C_{SD} = %.3f', 0.3488013922), 'dfdt_vs_Q.dat' index 6 u 1:3:2:4 w xyerrorbars pt 7 lc 7 t 'diamond', 0.3332903947*x lc 7 t sprintf('C_{SD} = %.3f', 0.3332903947), 'dfdt_vs_Q.dat' index 7 u 1:3:2:4 w xyerrorbars pt 7 lc 8 t 'ellipse1', 0.237404721*x lc 8 t sprintf('C_{SD} = %.3f', 0.237404721), 'dfdt_vs_Q.dat' index 8 u 1:3:2:4 w xyerrorbars pt 7 lc 9 t 'ellipse2', 0.2653547573*x lc 9 t sprintf('C_{SD} = %.3f', 0.2653547573), 'dfdt_vs_Q.dat' index 9 u 1:3:2:4 w xyerrorbars pt 7 lc 10 t 'itriangle', 0.361414218*x lc 10 t sprintf('C_{SD} = %.3f', 0.361414218), 'dfdt_vs_Q.dat' index 10 u 1:3:2:4 w xyerrorbars pt 7 lc 11 t 'square', 0.4364103662*x lc 11 t sprintf('C_{SD} = %.3f', 0.4364103662), 'dfdt_vs_Q.dat' index 11 u 1:3:2:4 w xyerrorbars pt 7 lc 12 t 'triangle', 0.3111011263*x lc 12 t sprintf('C_{SD} = %.3f', 0.3111011263)
set terminal svg size 800,600 enhanced
set output 'dfdt_vs_Q.svg'
set grid
set key left top
set xlabel 'Q (mass per time)'
set ylabel '|dF/dt|'
set xrange [0:*]
set yrange [0:*]
plot 'dfdt_vs_Q.dat' index 0 u 1:3:2:4 w xyerrorbars pt 7 lc 1 t 'bar10', 0.4245975014*x lc 1 t sprintf('C_{SD} = %.3f', 0.4245975014), 'dfdt_vs_Q.dat' index 1 u 1:3:2:4 w xyerrorbars pt 7 lc 2 t 'bar12', 0.48897261*x lc 2 t sprintf('C_{SD} = %.3f', 0.48897261), 'dfdt_vs_Q.dat' index 2 u 1:3:2:4 w xyerrorbars pt 7 lc 3 t 'bar4', 0.223837994*x lc 3 t sprintf('C_{SD} = %.3f', 0.223837994), 'dfdt_vs_Q.dat' index 3 u 1:3:2:4 w xyerrorbars pt 7 lc 4 t 'bar6', 0.2724740122*x lc 4 t sprintf('C_{SD} = %.3f', 0.2724740122), 'dfdt_vs_Q.dat' index 4 u 1:3:2:4 w xyerrorbars pt 7 lc 5 t 'bar8', 0.3424777832*x lc 5 t sprintf('C_{SD} = %.3f', 0.3424777832), 'dfdt_vs_Q.dat' index 5 u 1:3:2:4 w xyerrorbars pt 7 lc 6 t 'circle', 0.3488013922*x lc 6 t sprintf('C_{SD} = %.3f', 0.3488013922), 'dfdt_vs_Q.dat' index 6 u 1:3:2:4 w xyerrorbars pt 7 lc 7 t 'diamond', 0.3332903947*x lc 7 t sprintf('C_{SD} = %.3f', 0.3332903947), 'dfdt_vs_Q.dat' index 7 u 1:3:2:4 w xyerrorbars pt 7 lc 8 t 'ellipse1', 0.237404721*x lc 8 t sprintf('C_{SD} = %.3f', 0.237404721), 'dfdt_vs_Q.dat' index 8 u 1:3:2:4 w xyerrorbars pt 7 lc 9 t 'ellipse2', 0.2653547573*x lc 9 t sprintf('C_{SD} = %.3f', 0.2653547573), 'dfdt_vs_Q.dat' index 9 u 1:3:2:4 w xyerrorbars pt 7 lc 10 t 'itriangle', 0.361414218*x lc 10 t sprintf('C_{SD} = %.3f', 0.361414218), 'dfdt_vs_Q.dat' index 10 u 1:3:2:4 w xyerrorbars pt 7 lc 11 t 'square', 0.4364103662*x lc 11 t sprintf('C_{SD} = %.3f', 0.4364103662), 'dfdt_vs_Q.dat' index 11 u 1:3:2:4 w xyerrorbars pt 7 lc 12 t 'triangle', 0.3111011263*x lc 12 t sprintf('C_{SD} = %.3f', 0.3111011263)
