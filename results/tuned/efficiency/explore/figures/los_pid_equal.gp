set terminal pngcairo size 900,560 noenhanced
set output 'los_pid_equal.png'
set title 'los_pid_equal: median best feasible objective so far'
set xlabel 'evaluation'
set ylabel 'objective (lower is better)'
set logscale y
set grid
set key top right
plot 'los_pid_equal.dat' using 1:2 with lines lw 2 title 'cobyla1', 'los_pid_equal.dat' using 1:3 with lines lw 2 title 'cobyla1_step25', 'los_pid_equal.dat' using 1:4 with lines lw 2 title 'cobyla1_step25_margin', 'los_pid_equal.dat' using 1:5 with lines lw 2 title 'cobyla2_lds_ff', 'los_pid_equal.dat' using 1:6 with lines lw 2 title 'cobyla2_lds_ff_step25', 'los_pid_equal.dat' using 1:7 with lines lw 2 title 'cobyla2_lds_ff_step25_margin', 'los_pid_equal.dat' using 1:8 with lines lw 2 title 'cobyla3_screen_step25', 'los_pid_equal.dat' using 1:9 with lines lw 2 title 'cobyla3_screen_step25_margin', 'los_pid_equal.dat' using 1:10 with lines lw 2 title 'cobyla3_screen_margin', 'los_pid_equal.dat' using 1:11 with lines lw 2 title 'cobyla3_screen_spread25_margin'
