set terminal pngcairo size 900,560 noenhanced
set output 'dcarc_fitted_tuned.png'
set title 'dcarc_fitted_tuned: median best feasible objective so far'
set xlabel 'evaluation'
set ylabel 'objective (lower is better)'
set logscale y
set grid
set key top right
plot 'dcarc_fitted_tuned.dat' using 1:2 with lines lw 2 title 'default_worst', 'dcarc_fitted_tuned.dat' using 1:3 with lines lw 2 title 'default_margin3', 'dcarc_fitted_tuned.dat' using 1:4 with lines lw 2 title 'default_polish2', 'dcarc_fitted_tuned.dat' using 1:5 with lines lw 2 title 'tpe'
