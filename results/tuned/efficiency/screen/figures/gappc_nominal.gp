set terminal pngcairo size 900,560 noenhanced
set output 'gappc_nominal.png'
set title 'gappc_nominal: median best feasible objective so far'
set xlabel 'evaluation'
set ylabel 'objective (lower is better)'
set logscale y
set grid
set key top right
plot 'gappc_nominal.dat' using 1:2 with lines lw 2 title 'today', 'gappc_nominal.dat' using 1:3 with lines lw 2 title 'isres4_lds_polish3', 'gappc_nominal.dat' using 1:4 with lines lw 2 title 'isres2_polish3', 'gappc_nominal.dat' using 1:5 with lines lw 2 title 'cobyla8_lds', 'gappc_nominal.dat' using 1:6 with lines lw 2 title 'cobyla4_lds', 'gappc_nominal.dat' using 1:7 with lines lw 2 title 'crs2_cobyla', 'gappc_nominal.dat' using 1:8 with lines lw 2 title 'direct_l_cobyla', 'gappc_nominal.dat' using 1:9 with lines lw 2 title 'isres_bobyqa'
