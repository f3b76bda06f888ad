set terminal pngcairo size 900,560 noenhanced
set output 'ppc_equal.png'
set title 'ppc_equal: median best feasible objective so far'
set xlabel 'evaluation'
set ylabel 'objective (lower is better)'
set logscale y
set grid
set key top right
plot 'ppc_equal.dat' using 1:2 with lines lw 2 title 'default_worst', 'ppc_equal.dat' using 1:3 with lines lw 2 title 'default_each', 'ppc_equal.dat' using 1:4 with lines lw 2 title 'default_each_polish', 'ppc_equal.dat' using 1:5 with lines lw 2 title 'tpe'
