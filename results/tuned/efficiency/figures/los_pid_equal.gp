set terminal pngcairo size 900,560 noenhanced
set output 'los_pid_equal.png'
set title 'los_pid_equal: median best feasible objective so far'
set xlabel 'evaluation'
set ylabel 'objective (lower is better)'
set logscale y
set grid
set key top right
plot 'los_pid_equal.dat' using 1:2 with lines lw 2 title 'default', 'los_pid_equal.dat' using 1:3 with lines lw 2 title 'default_worst', 'los_pid_equal.dat' using 1:4 with lines lw 2 title 'tpe'
