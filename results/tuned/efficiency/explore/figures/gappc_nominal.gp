set terminal pngcairo size 900,560 noenhanced
set output 'gappc_nominal.png'
set title 'gappc_nominal: median best feasible objective so far'
set xlabel 'evaluation'
set ylabel 'objective (lower is better)'
set logscale y
set grid
set key top right
plot 'gappc_nominal.dat' using 1:2 with lines lw 2 title 'cobyla1_step25_margin', 'gappc_nominal.dat' using 1:3 with lines lw 2 title 'cobyla2_lds_ff_step25', 'gappc_nominal.dat' using 1:4 with lines lw 2 title 'cobyla2_lds_ff_step25_margin', 'gappc_nominal.dat' using 1:5 with lines lw 2 title 'cobyla3_screen_step25', 'gappc_nominal.dat' using 1:6 with lines lw 2 title 'cobyla3_screen_step25_margin', 'gappc_nominal.dat' using 1:7 with lines lw 2 title 'cobyla3_screen_step18_margin', 'gappc_nominal.dat' using 1:8 with lines lw 2 title 'cobyla3_screen_margin', 'gappc_nominal.dat' using 1:9 with lines lw 2 title 'cobyla3_screen_spread25_margin'
