# Renders fig5.png and fig5.pdf: gnuplot fig5.gp (in this folder).
do for [format in 'png pdf'] {
reset
if (format eq 'png') {
  set terminal pngcairo enhanced font 'Sans,8' fontscale 2.083 linewidth 2.083 pointscale 2.083 size 600,579
} else {
  set terminal pdfcairo enhanced font 'Sans,8' fontscale 1 linewidth 2 size 4in,3.86in
}
set output 'fig5.'.format
set datafile missing 'NaN'
set grid lc rgb '#e4e4e4'
unset key
set xtics out nomirror
set ytics out nomirror
set xlabel 'generation' offset 0,0.5
set ylabel offset 1.5,0
set ylabel 'best fitness'
set multiplot
set lmargin at screen 0.17500
set rmargin at screen 0.94500
set tmargin at screen 0.93264
set bmargin at screen 0.53109
set title '(a) canonical (corridor)' noenhanced offset 0,-0.6
set xrange [0:79]
set xtics 0,10
set format x '%.0f'
set yrange [0:120]
set ytics 0,20
atmost(y) = y > 120 ? 120 : y
unset label
plot 'fig5_stage2_canonical.dat' using 1:(atmost($7)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($8)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($9)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($10)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($11)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($12)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($13)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($14)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($15)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($16)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($2)):(atmost($4)) with filledcurves fc rgb '#303030' fs transparent solid 0.22 noborder notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($5)) with lines lw 1.2 dt 2 lc rgb '#303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($3)) with lines lw 2.5 lc rgb '#303030' notitle, \
     'fig5_stage2_canonical_rough.dat' using 1:(atmost($2)) with points pt 9 ps 0.8 lc rgb '#303030' notitle, \
     100 with lines dt 2 lw 1 lc rgb '#404040' notitle
unset label
set lmargin at screen 0.08750
set rmargin at screen 0.94500
set tmargin at screen 0.37565
set bmargin at screen 0.00000
unset border
unset tics
unset xlabel
unset ylabel
unset title
unset key
unset label
unset arrow
unset object
set xrange [0:1]
set yrange [0:1]
set arrow from 0.02,0.9286 to 0.11,0.9286 nohead lw 2.5 lc rgb '#303030'
set label 'canonical: 10 finished runs' at 0.12,0.9286 left noenhanced font ',7'
set arrow from 0.02,0.7857 to 0.11,0.7857 nohead lw 2.5 lc rgb '#606060'
set label 'median of best so far' at 0.12,0.7857 left noenhanced font ',7'
set object rect from 0.02,0.6143 to 0.11,0.6714 fc rgb '#cfcfcf' fs solid noborder
set label 'interquartile range of best so far' at 0.12,0.6429 left noenhanced font ',7'
set arrow from 0.02,0.5 to 0.11,0.5 nohead lw 1.2 dt 2 lc rgb '#606060'
set label 'median best of generation' at 0.12,0.5 left noenhanced font ',7'
set arrow from 0.02,0.3571 to 0.11,0.3571 nohead lw 0.5 lc rgb '#a0a0a0'
set label 'single runs: best so far' at 0.12,0.3571 left noenhanced font ',7'
set label '' at 0.065,0.2143 point pt 9 ps 0.8 lc rgb '#404040'
set label 'rough terrain switched on' at 0.12,0.2143 left noenhanced font ',7'
set arrow from 0.02,0.07143 to 0.11,0.07143 nohead lw 1 dt 2 lc rgb '#404040'
set label 'fitness 100' at 0.12,0.07143 left noenhanced font ',7'
plot NaN notitle
unset multiplot
unset output
}
