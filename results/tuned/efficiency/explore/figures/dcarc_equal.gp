set terminal pngcairo size 900,560 noenhanced
set output 'dcarc_equal.png'
set title 'dcarc_equal: median best feasible objective so far'
set xlabel 'evaluation'
set ylabel 'objective (lower is better)'
set logscale y
set grid
set key top right
plot 'dcarc_equal.dat' using 1:2 with lines lw 2 title 'cobyla1', 'dcarc_equal.dat' using 1:3 with lines lw 2 title 'cobyla1_step25', 'dcarc_equal.dat' using 1:4 with lines lw 2 title 'cobyla1_step25_margin', 'dcarc_equal.dat' using 1:5 with lines lw 2 title 'cobyla2_lds_ff', 'dcarc_equal.dat' using 1:6 with lines lw 2 title 'cobyla2_lds_ff_step25', 'dcarc_equal.dat' using 1:7 with lines lw 2 title 'cobyla2_lds_ff_step25_margin', 'dcarc_equal.dat' using 1:8 with lines lw 2 title 'cobyla3_screen_step25', 'dcarc_equal.dat' using 1:9 with lines lw 2 title 'cobyla3_screen_step25_margin', 'dcarc_equal.dat' using 1:10 with lines lw 2 title 'cobyla3_screen_step18_margin', 'dcarc_equal.dat' using 1:11 with lines lw 2 title 'cobyla3_screen_margin', 'dcarc_equal.dat' using 1:12 with lines lw 2 title 'cobyla3_screen_spread25_margin'
