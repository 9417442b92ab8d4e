# Renders fig5.png and fig5.pdf: gnuplot fig5.gp (in this folder).
do for [format in 'png pdf'] {
reset
if (format eq 'png') {
  set terminal pngcairo enhanced font 'Sans,8' fontscale 2.083 linewidth 2.083 pointscale 2.083 size 1050,429
} else {
  set terminal pdfcairo enhanced font 'Sans,8' fontscale 1 linewidth 2 size 7in,2.86in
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
set lmargin at screen 0.10000
set rmargin at screen 0.47857
set tmargin at screen 0.90909
set bmargin at screen 0.36713
set title '(a) seeding (corridor)' noenhanced offset 0,-0.6
set xrange [0:19]
set xtics 0,5
set format x '%.0f'
set yrange [0:140]
set ytics 0,20
plot 'fig5_stage2_seeding.dat' using 1:3 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:4 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:5 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:6 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:7 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:8 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:9 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:10 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:11 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:12 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:13 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:14 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:15 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:16 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:17 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:18 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:19 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:20 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:21 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:22 with lines lw 0.6 lc rgb '#98b0e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:2 with lines lw 2.5 lc rgb '#0040c0' notitle, \
     'fig5_stage2_seeding_rough.dat' using 1:2 with points pt 9 ps 0.8 lc rgb '#0040c0' notitle, \
     100 with lines dt 2 lw 1 lc rgb '#404040' notitle
set lmargin at screen 0.60000
set rmargin at screen 0.97857
set tmargin at screen 0.90909
set bmargin at screen 0.36713
set title '(b) gt (corridor)' noenhanced offset 0,-0.6
set xrange [0:19]
set xtics 0,5
set format x '%.0f'
set yrange [0:140]
set ytics 0,20
plot 'fig5_stage2_gt.dat' using 1:3 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:4 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:5 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:6 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:7 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:8 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:9 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:10 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:11 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:12 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:13 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:14 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:15 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:16 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:17 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:18 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:19 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:20 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:21 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:22 with lines lw 0.6 lc rgb '#e8a8a8' notitle, \
     'fig5_stage2_gt.dat' using 1:2 with lines lw 2.5 lc rgb '#c02020' notitle, \
     'fig5_stage2_gt_rough.dat' using 1:2 with points pt 9 ps 0.8 lc rgb '#c02020' notitle, \
     100 with lines dt 2 lw 1 lc rgb '#404040' notitle
set lmargin at screen 0.05000
set rmargin at screen 0.97857
set tmargin at screen 0.15734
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
set arrow from 0.02,0.75 to 0.06,0.75 nohead lw 2.5 lc rgb '#0040c0'
set label 'seeding: mean of 20 runs' at 0.07,0.75 left noenhanced font ',7'
set arrow from 0.3467,0.75 to 0.3867,0.75 nohead lw 2.5 lc rgb '#c02020'
set label 'gt: mean of 20 runs' at 0.3967,0.75 left noenhanced font ',7'
set arrow from 0.6733,0.75 to 0.7133,0.75 nohead lw 0.6 lc rgb '#909090'
set label 'single runs' at 0.7233,0.75 left noenhanced font ',7'
set label '' at 0.04,0.25 point pt 9 ps 0.8 lc rgb '#404040'
set label 'rough terrain switched on' at 0.07,0.25 left noenhanced font ',7'
set arrow from 0.3467,0.25 to 0.3867,0.25 nohead lw 1 dt 2 lc rgb '#404040'
set label 'fitness 100' at 0.3967,0.25 left noenhanced font ',7'
plot NaN notitle
unset multiplot
unset output
}
