set terminal pngcairo size 900,560 noenhanced
set output 'gappc_nominal.png'
set title 'gappc_nominal: median best feasible objective so far'
set xlabel 'evaluation'
set ylabel 'objective (lower is better)'
set logscale y
set grid
set key top right
plot 'gappc_nominal.dat' using 1:2 with lines lw 2 title 'today'
