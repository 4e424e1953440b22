# Written by testbed report; run `gnuplot report.gp` in this directory to redraw.
set terminal pngcairo size 900,540 font 'sans,11'
set grid ytics lc rgb '#dddddd'
set key top left box opaque
set style fill solid 0.35 border -1
set output '../learning-generations.png'
set xlabel 'generation (all phases)'
set ylabel "best host's mean episode duration (s)"
set title 'Learning curves: median and quartiles over runs'
plot 'curve-sbb-diversity.tsv' using 1:3:5 with filledcurves fs transparent solid 0.2 lc rgb '#1f5fbf' notitle, '' using 1:4 with lines lw 2 lc rgb '#1f5fbf' title 'sbb-diversity (12 runs)', 'curve-sbb-no-diversity.tsv' using 1:3:5 with filledcurves fs transparent solid 0.2 lc rgb '#c0392b' notitle, '' using 1:4 with lines lw 2 lc rgb '#c0392b' title 'sbb-no-diversity (12 runs)', 'curve-sbb-sharing-both.tsv' using 1:3:5 with filledcurves fs transparent solid 0.2 lc rgb '#27ae60' notitle, '' using 1:4 with lines lw 2 lc rgb '#27ae60' title 'sbb-sharing-both (12 runs)'
set output '../learning-hours.png'
set xlabel 'simulated hours (median over runs)'
plot 'curve-sbb-diversity.tsv' using 2:3:5 with filledcurves fs transparent solid 0.2 lc rgb '#1f5fbf' notitle, '' using 2:4 with lines lw 2 lc rgb '#1f5fbf' title 'sbb-diversity (12 runs)', 'curve-sbb-no-diversity.tsv' using 2:3:5 with filledcurves fs transparent solid 0.2 lc rgb '#c0392b' notitle, '' using 2:4 with lines lw 2 lc rgb '#c0392b' title 'sbb-no-diversity (12 runs)', 'curve-sbb-sharing-both.tsv' using 2:3:5 with filledcurves fs transparent solid 0.2 lc rgb '#27ae60' notitle, '' using 2:4 with lines lw 2 lc rgb '#27ae60' title 'sbb-sharing-both (12 runs)'
set output '../champions-box.png'
set xlabel ''
set ylabel 'champion test mean (s)'
set title 'Champion test games at each reporting point (one box per run set)'
set boxwidth 0.24 absolute
set xrange [0.4:6.6]
set xtics ("phase 1\ngen 1" 1, "phase 1\ngen 125" 2, "phase 1\ngen 250" 3, "phase 2\ngen 1" 4, "phase 2\ngen 125" 5, "phase 2\ngen 250" 6)
set bmargin 6
plot 'champions-sbb-diversity.tsv' using 1:3:2:6:5 with candlesticks whiskerbars lc rgb '#1f5fbf' title 'sbb-diversity', '' using 1:4:4:4:4 with candlesticks lw 2 lc rgb 'black' notitle, 'champions-sbb-no-diversity.tsv' using 1:3:2:6:5 with candlesticks whiskerbars lc rgb '#c0392b' title 'sbb-no-diversity', '' using 1:4:4:4:4 with candlesticks lw 2 lc rgb 'black' notitle, 'champions-sbb-sharing-both.tsv' using 1:3:2:6:5 with candlesticks whiskerbars lc rgb '#27ae60' title 'sbb-sharing-both', '' using 1:4:4:4:4 with candlesticks lw 2 lc rgb 'black' notitle
set xtics autofreq
set xrange [*:*]
unset bmargin
set output '../fields.png'
set xlabel 'field side (m)'
set ylabel 'mean episode duration (s)'
set xrange [13:32]
set title 'Final champions on other field sizes, without retraining'
plot 'fields-sbb-diversity.tsv' using 1:3:2:4 with yerrorlines lw 2 lc rgb '#1f5fbf' title 'sbb-diversity (median, quartiles)', 'fields-sbb-no-diversity.tsv' using 1:3:2:4 with yerrorlines lw 2 lc rgb '#c0392b' title 'sbb-no-diversity (median, quartiles)', 'fields-sbb-sharing-both.tsv' using 1:3:2:4 with yerrorlines lw 2 lc rgb '#27ae60' title 'sbb-sharing-both (median, quartiles)', 'fields-baseline-always-hold.tsv' using 1:2:3 with yerrorlines dt 2 lc rgb '#555555' pt 4 title 'always-hold', 'fields-baseline-hand-coded.tsv' using 1:2:3 with yerrorlines dt 2 lc rgb '#999999' pt 6 title 'hand-coded', 'fields-baseline-random.tsv' using 1:2:3 with yerrorlines dt 2 lc rgb '#333333' pt 8 title 'random'
