# Renders fig5.png and fig5.pdf: gnuplot fig5.gp (in this folder).
do for [format in 'png pdf'] {
reset
if (format eq 'png') {
  set terminal pngcairo enhanced font 'Sans,8' fontscale 2.083 linewidth 2.083 pointscale 2.083 size 1050,1062
} else {
  set terminal pdfcairo enhanced font 'Sans,8' fontscale 1 linewidth 2 size 7in,7.08in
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
set rmargin at screen 0.46857
set tmargin at screen 0.96328
set bmargin at screen 0.74435
set title '(a) canonical (corridor)' noenhanced offset 0,-0.6
set xrange [0:39]
set xtics 0,5
set format x '%.0f'
set yrange [0:120]
set ytics 0,20
atmost(y) = y > 120 ? 120 : y
unset label
set label '11 runs above 120 (open exit), drawn at 120' at graph 0.98, graph 0.05 right front font ',6' tc rgb '#404040'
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
     'fig5_stage2_canonical.dat' using 1:(atmost($17)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($18)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($19)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($20)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($21)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($22)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($23)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($24)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($25)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($26)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($27)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($28)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($29)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($30)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($31)) with lines lw 0.5 lc rgb '#b0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($2)):(atmost($4)) with filledcurves fc rgb '#303030' fs transparent solid 0.22 noborder notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($5)) with lines lw 1.2 dt 2 lc rgb '#303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($3)) with lines lw 2.5 lc rgb '#303030' notitle, \
     'fig5_stage2_canonical_rough.dat' using 1:(atmost($2)) with points pt 9 ps 0.8 lc rgb '#303030' notitle, \
     100 with lines dt 2 lw 1 lc rgb '#404040' notitle
set lmargin at screen 0.60000
set rmargin at screen 0.96857
set tmargin at screen 0.96328
set bmargin at screen 0.74435
set title '(b) stage 1 (plain, sensorless)' noenhanced offset 0,-0.6
set xrange [0:19]
set xtics 0,5
set format x '%.0f'
set yrange [0:120]
set ytics 0,20
atmost(y) = y > 120 ? 120 : y
unset label
set label '7 runs above 120, drawn at 120' at graph 0.98, graph 0.05 right front font ',6' tc rgb '#404040'
plot 'fig5_stage1_seeding.dat' using 1:(atmost($7)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($8)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($9)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($10)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($11)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($12)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($13)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($14)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($15)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($16)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($17)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($18)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($19)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($20)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($21)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($22)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($23)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($24)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($25)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($26)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($27)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($28)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($29)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($30)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($31)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($7)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($8)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($9)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($10)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($11)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($12)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($13)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($14)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($15)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($16)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($17)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($18)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($19)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($20)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($21)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($22)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($23)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($24)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($25)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($26)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($27)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($28)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($29)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($30)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($31)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($7)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($8)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($9)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($10)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($11)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($12)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($13)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($14)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($15)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($16)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($17)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($18)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($19)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($20)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($21)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($22)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($23)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($24)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($25)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($26)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($27)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($28)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($29)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($30)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($31)) with lines lw 0.5 lc rgb '#d0208020' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($2)):(atmost($4)) with filledcurves fc rgb '#0040c0' fs transparent solid 0.22 noborder notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($2)):(atmost($4)) with filledcurves fc rgb '#c02020' fs transparent solid 0.22 noborder notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($2)):(atmost($4)) with filledcurves fc rgb '#208020' fs transparent solid 0.22 noborder notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($5)) with lines lw 1.2 dt 2 lc rgb '#0040c0' notitle, \
     'fig5_stage1_seeding.dat' using 1:(atmost($3)) with lines lw 2.5 lc rgb '#0040c0' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($5)) with lines lw 1.2 dt 2 lc rgb '#c02020' notitle, \
     'fig5_stage1_gt.dat' using 1:(atmost($3)) with lines lw 2.5 lc rgb '#c02020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($5)) with lines lw 1.2 dt 2 lc rgb '#208020' notitle, \
     'fig5_stage1_gt-literal.dat' using 1:(atmost($3)) with lines lw 2.5 lc rgb '#208020' notitle, \
     100 with lines dt 2 lw 1 lc rgb '#404040' notitle
set lmargin at screen 0.10000
set rmargin at screen 0.46857
set tmargin at screen 0.62994
set bmargin at screen 0.41102
set title '(c) seeding: stage 2 (corridor)' noenhanced offset 0,-0.6
set xrange [0:19]
set xtics 0,5
set format x '%.0f'
set yrange [0:120]
set ytics 0,20
atmost(y) = y > 120 ? 120 : y
unset label
set label '8 runs above 120 (open exit), drawn at 120' at graph 0.98, graph 0.05 right front font ',6' tc rgb '#404040'
plot 'fig5_stage2_seeding.dat' using 1:(atmost($7)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($8)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($9)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($10)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($11)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($12)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($13)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($14)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($15)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($16)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($17)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($18)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($19)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($20)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($21)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($22)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($23)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($24)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($25)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($26)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($27)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($28)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($29)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($30)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($31)) with lines lw 0.5 lc rgb '#b00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($2)):(atmost($4)) with filledcurves fc rgb '#0040c0' fs transparent solid 0.22 noborder notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($5)) with lines lw 1.2 dt 2 lc rgb '#0040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($3)) with lines lw 2.5 lc rgb '#0040c0' notitle, \
     'fig5_stage2_seeding_rough.dat' using 1:(atmost($2)) with points pt 9 ps 0.8 lc rgb '#0040c0' notitle, \
     100 with lines dt 2 lw 1 lc rgb '#404040' notitle
set lmargin at screen 0.60000
set rmargin at screen 0.96857
set tmargin at screen 0.62994
set bmargin at screen 0.41102
set title '(d) gt: stage 2 (corridor)' noenhanced offset 0,-0.6
set xrange [0:19]
set xtics 0,5
set format x '%.0f'
set yrange [0:120]
set ytics 0,20
atmost(y) = y > 120 ? 120 : y
unset label
set label '3 runs above 120 (open exit), drawn at 120' at graph 0.98, graph 0.05 right front font ',6' tc rgb '#404040'
plot 'fig5_stage2_gt.dat' using 1:(atmost($7)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($8)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($9)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($10)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($11)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($12)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($13)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($14)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($15)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($16)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($17)) with points pt 7 ps 0.4 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($18)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($19)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($20)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($21)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($22)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($23)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($24)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($25)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($26)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($27)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($28)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($29)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($30)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($31)) with lines lw 0.5 lc rgb '#b0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($2)):(atmost($4)) with filledcurves fc rgb '#c02020' fs transparent solid 0.22 noborder notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($5)) with lines lw 1.2 dt 2 lc rgb '#c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($3)) with lines lw 2.5 lc rgb '#c02020' notitle, \
     'fig5_stage2_gt_rough.dat' using 1:(atmost($2)) with points pt 9 ps 0.8 lc rgb '#c02020' notitle, \
     100 with lines dt 2 lw 1 lc rgb '#404040' notitle
set lmargin at screen 0.10000
set rmargin at screen 0.46857
set tmargin at screen 0.29661
set bmargin at screen 0.07768
set title '(e) gt-literal: stage 2 (corridor)' noenhanced offset 0,-0.6
set xrange [0:19]
set xtics 0,5
set format x '%.0f'
set yrange [0:120]
set ytics 0,20
atmost(y) = y > 120 ? 120 : y
unset label
plot 'fig5_stage2_gt-literal.dat' using 1:(atmost($7)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($8)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($9)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($10)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($11)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($12)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($13)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($14)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($15)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($16)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($17)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($18)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($19)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($20)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($21)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($22)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($23)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($24)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($25)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($26)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($27)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($28)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($29)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($30)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($31)) with lines lw 0.5 lc rgb '#b0208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($2)):(atmost($4)) with filledcurves fc rgb '#208020' fs transparent solid 0.22 noborder notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($5)) with lines lw 1.2 dt 2 lc rgb '#208020' notitle, \
     'fig5_stage2_gt-literal.dat' using 1:(atmost($3)) with lines lw 2.5 lc rgb '#208020' notitle, \
     'fig5_stage2_gt-literal_rough.dat' using 1:(atmost($2)) with points pt 9 ps 0.8 lc rgb '#208020' notitle, \
     100 with lines dt 2 lw 1 lc rgb '#404040' notitle
unset label
set lmargin at screen 0.53571
set rmargin at screen 0.96857
set tmargin at screen 0.31073
set bmargin at screen 0.04944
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
set arrow from 0.02,0.95 to 0.11,0.95 nohead lw 2.5 lc rgb '#303030'
set label 'canonical: 25 finished runs' at 0.12,0.95 left noenhanced font ',7'
set arrow from 0.02,0.85 to 0.11,0.85 nohead lw 2.5 lc rgb '#0040c0'
set label 'seeding: 25 finished runs' at 0.12,0.85 left noenhanced font ',7'
set arrow from 0.02,0.75 to 0.11,0.75 nohead lw 2.5 lc rgb '#c02020'
set label 'gt: 25 finished runs' at 0.12,0.75 left noenhanced font ',7'
set arrow from 0.02,0.65 to 0.11,0.65 nohead lw 2.5 lc rgb '#208020'
set label 'gt-literal: 25 finished runs' at 0.12,0.65 left noenhanced font ',7'
set arrow from 0.02,0.55 to 0.11,0.55 nohead lw 2.5 lc rgb '#606060'
set label 'median of best so far' at 0.12,0.55 left noenhanced font ',7'
set object rect from 0.02,0.43 to 0.11,0.47 fc rgb '#cfcfcf' fs solid noborder
set label 'interquartile range of best so far' at 0.12,0.45 left noenhanced font ',7'
set arrow from 0.02,0.35 to 0.11,0.35 nohead lw 1.2 dt 2 lc rgb '#606060'
set label 'median best of generation' at 0.12,0.35 left noenhanced font ',7'
set arrow from 0.02,0.25 to 0.11,0.25 nohead lw 0.5 lc rgb '#a0a0a0'
set label 'single runs: best so far' at 0.12,0.25 left noenhanced font ',7'
set label '' at 0.065,0.15 point pt 9 ps 0.8 lc rgb '#404040'
set label 'rough terrain switched on' at 0.12,0.15 left noenhanced font ',7'
set arrow from 0.02,0.05 to 0.11,0.05 nohead lw 1 dt 2 lc rgb '#404040'
set label 'fitness 100' at 0.12,0.05 left noenhanced font ',7'
plot NaN notitle
unset multiplot
unset output
}
