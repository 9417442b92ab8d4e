# Renders fig5.png and fig5.pdf: gnuplot fig5.gp (in this folder).
do for [format in 'png pdf'] {
reset
if (format eq 'png') {
  set terminal pngcairo enhanced font 'Sans,8' fontscale 2.083 linewidth 2.083 pointscale 2.083 size 1050,843
} else {
  set terminal pdfcairo enhanced font 'Sans,8' fontscale 1 linewidth 2 size 7in,5.62in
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
set tmargin at screen 0.95374
set bmargin at screen 0.67794
set title '(a) canonical (corridor)' noenhanced offset 0,-0.6
set xrange [0:79]
set xtics 0,10
set format x '%.0f'
set yrange [0:120]
set ytics 0,20
atmost(y) = y > 120 ? 120 : y
unset label
plot 'fig5_stage2_canonical.dat' using 1:(atmost($7)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($8)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($9)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($10)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($11)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($12)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($13)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($14)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($15)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($16)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($17)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($18)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($19)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($20)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($21)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($22)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($23)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($24)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($25)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($26)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($27)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($28)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($29)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($30)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($31)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($32)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($33)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($34)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($35)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($36)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($37)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($38)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($39)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($40)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($41)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($42)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($43)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($44)) with lines lw 0.5 lc rgb '#d0303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($2)):(atmost($4)) with filledcurves fc rgb '#303030' fs transparent solid 0.22 noborder notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($5)) with lines lw 1.2 dt 2 lc rgb '#303030' notitle, \
     'fig5_stage2_canonical.dat' using 1:(atmost($3)) with lines lw 2.5 lc rgb '#303030' notitle, \
     'fig5_stage2_canonical_rough.dat' using 1:(atmost($2)) with points pt 9 ps 0.8 lc rgb '#303030' notitle, \
     100 with lines dt 2 lw 1 lc rgb '#404040' notitle
set lmargin at screen 0.60000
set rmargin at screen 0.96857
set tmargin at screen 0.95374
set bmargin at screen 0.67794
set title '(b) stage 1 (plain) of seeding and gt' noenhanced offset 0,-0.6
set xrange [0:39]
set xtics 0,5
set format x '%.0f'
set yrange [0:300]
set ytics 0,50
atmost(y) = y > 300 ? 300 : y
unset label
set label '6 runs above 300, drawn at 300' at graph 0.98, graph 0.05 right front font ',6' tc rgb '#404040'
plot 'fig5_stage1_shared.dat' using 1:(atmost($7)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($8)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($9)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($10)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($11)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($12)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($13)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($14)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($15)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($16)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($17)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($18)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($19)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($20)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($21)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($22)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($23)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($24)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($25)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($26)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($27)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($28)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($29)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($30)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($31)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($32)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($33)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($34)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($35)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($36)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($37)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($38)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($39)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($40)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($41)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($42)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($43)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($44)) with lines lw 0.5 lc rgb '#d06a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($2)):(atmost($4)) with filledcurves fc rgb '#6a3d9a' fs transparent solid 0.22 noborder notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($5)) with lines lw 1.2 dt 2 lc rgb '#6a3d9a' notitle, \
     'fig5_stage1_shared.dat' using 1:(atmost($3)) with lines lw 2.5 lc rgb '#6a3d9a' notitle, \
     100 with lines dt 2 lw 1 lc rgb '#404040' notitle
set lmargin at screen 0.10000
set rmargin at screen 0.46857
set tmargin at screen 0.53381
set bmargin at screen 0.25801
set title '(c) seeding: stage 2 (corridor)' noenhanced offset 0,-0.6
set xrange [0:39]
set xtics 0,5
set format x '%.0f'
set yrange [0:120]
set ytics 0,20
atmost(y) = y > 120 ? 120 : y
unset label
plot 'fig5_stage2_seeding.dat' using 1:(atmost($7)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($8)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($9)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($10)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($11)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($12)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($13)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($14)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($15)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($16)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($17)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($18)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($19)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($20)) with points pt 7 ps 0.4 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($21)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($22)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($23)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($24)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($25)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($26)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($27)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($28)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($29)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($30)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($31)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($32)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($33)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($34)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($35)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($36)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($37)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($38)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($39)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($40)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($41)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($42)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($43)) with lines lw 0.5 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($44)) with points pt 7 ps 0.4 lc rgb '#d00040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($2)):(atmost($4)) with filledcurves fc rgb '#0040c0' fs transparent solid 0.22 noborder notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($5)) with lines lw 1.2 dt 2 lc rgb '#0040c0' notitle, \
     'fig5_stage2_seeding.dat' using 1:(atmost($3)) with lines lw 2.5 lc rgb '#0040c0' notitle, \
     'fig5_stage2_seeding_rough.dat' using 1:(atmost($2)) with points pt 9 ps 0.8 lc rgb '#0040c0' notitle, \
     100 with lines dt 2 lw 1 lc rgb '#404040' notitle
set lmargin at screen 0.60000
set rmargin at screen 0.96857
set tmargin at screen 0.53381
set bmargin at screen 0.25801
set title '(d) gt: stage 2 (corridor)' noenhanced offset 0,-0.6
set xrange [0:39]
set xtics 0,5
set format x '%.0f'
set yrange [0:120]
set ytics 0,20
atmost(y) = y > 120 ? 120 : y
unset label
plot 'fig5_stage2_gt.dat' using 1:(atmost($7)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($8)) with points pt 7 ps 0.4 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($9)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($10)) with points pt 7 ps 0.4 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($11)) with points pt 7 ps 0.4 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($12)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($13)) with points pt 7 ps 0.4 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($14)) with points pt 7 ps 0.4 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($15)) with points pt 7 ps 0.4 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($16)) with points pt 7 ps 0.4 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($17)) with points pt 7 ps 0.4 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($18)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($19)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($20)) with points pt 7 ps 0.4 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($21)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($22)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($23)) with points pt 7 ps 0.4 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($24)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($25)) with points pt 7 ps 0.4 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($26)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($27)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($28)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($29)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($30)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($31)) with points pt 7 ps 0.4 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($32)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($33)) with points pt 7 ps 0.4 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($34)) with points pt 7 ps 0.4 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($35)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($36)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($37)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($38)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($39)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($40)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($41)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($42)) with lines lw 0.5 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($43)) with points pt 7 ps 0.4 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($44)) with points pt 7 ps 0.4 lc rgb '#d0c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($2)):(atmost($4)) with filledcurves fc rgb '#c02020' fs transparent solid 0.22 noborder notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($5)) with lines lw 1.2 dt 2 lc rgb '#c02020' notitle, \
     'fig5_stage2_gt.dat' using 1:(atmost($3)) with lines lw 2.5 lc rgb '#c02020' notitle, \
     'fig5_stage2_gt_rough.dat' using 1:(atmost($2)) with points pt 9 ps 0.8 lc rgb '#c02020' notitle, \
     100 with lines dt 2 lw 1 lc rgb '#404040' notitle
unset label
set lmargin at screen 0.05000
set rmargin at screen 0.96857
set tmargin at screen 0.15125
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
set arrow from 0.02,0.875 to 0.06,0.875 nohead lw 2.5 lc rgb '#303030'
set label 'canonical: 38 finished runs' at 0.07,0.875 left noenhanced font ',7'
set arrow from 0.3467,0.875 to 0.3867,0.875 nohead lw 2.5 lc rgb '#0040c0'
set label 'seeding: 38 finished runs' at 0.3967,0.875 left noenhanced font ',7'
set arrow from 0.6733,0.875 to 0.7133,0.875 nohead lw 2.5 lc rgb '#c02020'
set label 'gt: 38 finished runs' at 0.7233,0.875 left noenhanced font ',7'
set arrow from 0.02,0.625 to 0.06,0.625 nohead lw 2.5 lc rgb '#6a3d9a'
set label 'stage 1: 38 finished runs' at 0.07,0.625 left noenhanced font ',7'
set arrow from 0.3467,0.625 to 0.3867,0.625 nohead lw 2.5 lc rgb '#606060'
set label 'median of best so far' at 0.3967,0.625 left noenhanced font ',7'
set object rect from 0.6733,0.575 to 0.7133,0.675 fc rgb '#cfcfcf' fs solid noborder
set label 'interquartile band' at 0.7233,0.625 left noenhanced font ',7'
set arrow from 0.02,0.375 to 0.06,0.375 nohead lw 1.2 dt 2 lc rgb '#606060'
set label 'median best of generation' at 0.07,0.375 left noenhanced font ',7'
set arrow from 0.3467,0.375 to 0.3867,0.375 nohead lw 0.5 lc rgb '#a0a0a0'
set label 'single runs: best so far' at 0.3967,0.375 left noenhanced font ',7'
set label '' at 0.6933,0.375 point pt 9 ps 0.8 lc rgb '#404040'
set label 'rough terrain switched on' at 0.7233,0.375 left noenhanced font ',7'
set arrow from 0.02,0.125 to 0.06,0.125 nohead lw 1 dt 2 lc rgb '#404040'
set label 'fitness 100' at 0.07,0.125 left noenhanced font ',7'
plot NaN notitle
unset multiplot
unset output
}
