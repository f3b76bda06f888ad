set terminal pngcairo size 900,560 noenhanced
set output 'gappc_robust.png'
set title 'gappc_robust: median best feasible objective so far'
set xlabel 'evaluation'
set ylabel 'objective (lower is better)'
set logscale y
set grid
set key top right
plot 'gappc_robust.dat' using 1:2 with lines lw 2 title 'default', 'gappc_robust.dat' using 1:3 with lines lw 2 title 'default_worst', 'gappc_robust.dat' using 1:4 with lines lw 2 title 'tpe'
