set terminal pngcairo enhanced font 'Sans,10' size 1400,500
set output 'fig6_canonical.png'
set title "canonical run-04: fitness 125.0 (ok), map seed 1, trial seed 14257439550290258199" noenhanced
set xlabel 'x along the corridor (m)'
set ylabel 'y across (m)'
set xrange [-0.100000:7.632518]
set yrange [-0.620000:0.620000]
set size ratio -1
set key outside right top
plot 'fig6_canonical_map.dat' index 0 with filledcurves closed fc rgb '#404040' title 'walls', \
     '' index 1 with filledcurves closed fc rgb '#b05050' title 'tall boxes', \
     '' index 2 with filledcurves closed fc rgb '#c8b078' title 'small boxes', \
     'fig6_canonical.dat' using 2:3 with lines lw 2 lc rgb '#0050c0' title 'centre of mass', \
     '' using 4:5 with lines lw 1 lc rgb '#00a050' title 'central segment'
