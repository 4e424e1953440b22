# Written by testbed report; run `gnuplot report.gp` in this directory to redraw.
set terminal pngcairo size 900,540 font 'sans,11'
set grid ytics lc rgb '#dddddd'
set key top left box opaque
set style fill solid 0.35 border -1
set output '../learning-generations.png'
set xlabel 'generation (all phases)'
set ylabel "best host's fitness"
set title 'Learning curves: median and quartiles over runs'
plot 'curve-sbb-case2.tsv' using 1:3:5 with filledcurves fs transparent solid 0.2 lc rgb '#1f5fbf' notitle, '' using 1:4 with lines lw 2 lc rgb '#1f5fbf' title 'sbb-case2 (10 runs)', 'curve-neat-case2.tsv' using 1:3:5 with filledcurves fs transparent solid 0.2 lc rgb '#c0392b' notitle, '' using 1:4 with lines lw 2 lc rgb '#c0392b' title 'neat-case2 (10 runs)'
set output '../learning-hours.png'
set xlabel 'simulated hours (median over runs)'
plot 'curve-sbb-case2.tsv' using 2:3:5 with filledcurves fs transparent solid 0.2 lc rgb '#1f5fbf' notitle, '' using 2:4 with lines lw 2 lc rgb '#1f5fbf' title 'sbb-case2 (10 runs)', 'curve-neat-case2.tsv' using 2:3:5 with filledcurves fs transparent solid 0.2 lc rgb '#c0392b' notitle, '' using 2:4 with lines lw 2 lc rgb '#c0392b' title 'neat-case2 (10 runs)'
set output '../acrobot-time-to-goal.png'
set boxwidth 0.5 absolute
set xrange [0.4:2.6]
set xtics ('sbb-case2' 1, 'neat-case2' 2) rotate by -20
set xlabel ''
unset key
set ylabel 'time to goal from hanging (s)'
set title 'Champions: time to reach the goal from hanging (runs that reached it)'
plot 'acrobot-time.tsv' using 1:3:2:6:5 with candlesticks whiskerbars lc rgb '#1f5fbf', '' using 1:4:4:4:4 with candlesticks lw 2 lc rgb 'black'
set output '../acrobot-generalisation.png'
set boxwidth 0.5 absolute
set xrange [0.4:2.6]
set xtics ('sbb-case2' 1, 'neat-case2' 2) rotate by -20
set xlabel ''
unset key
set ylabel 'generalisation starts solved (%)'
set title 'Champions: share of the 100 generalisation starts solved within 20 s'
plot 'acrobot-generalisation.tsv' using 1:3:2:6:5 with candlesticks whiskerbars lc rgb '#1f5fbf', '' using 1:4:4:4:4 with candlesticks lw 2 lc rgb 'black'
set key top left box opaque
set xtics autofreq norotate
set xrange [*:*]
