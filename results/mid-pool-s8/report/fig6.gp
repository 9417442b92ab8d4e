# Renders fig6.png and fig6.pdf: gnuplot fig6.gp (in this folder).
$p0_ends << EOD
0.035000 0.000000
7.810029 0.467186
EOD
$p0_marks << EOD
2 0.725818 0.361686
4 1.609369 0.432347
6 2.881082 0.024973
8 3.450266 -0.010140
10 4.622093 0.314581
12 5.103714 0.381418
14 6.567087 0.381105
EOD
$p1_ends << EOD
0.035000 -0.000000
7.476735 -0.328128
EOD
$p1_marks << EOD
2 0.835144 -0.134520
4 1.128172 -0.356682
6 1.358117 -0.410591
8 3.311196 -0.458163
10 4.890816 -0.413721
12 5.835956 0.415752
14 7.061062 -0.015038
EOD
do for [format in 'png pdf'] {
reset
if (format eq 'png') {
  set terminal pngcairo enhanced font 'Sans,8' fontscale 2.083 linewidth 2.083 pointscale 2.083 size 1050,539
} else {
  set terminal pdfcairo enhanced font 'Sans,8' fontscale 1 linewidth 2 size 7in,3.592in
}
set output 'fig6.'.format
set xrange [-0.100000:7.913902]
set xtics 1 out nomirror
set mxtics 2
set ytics 0.5 out nomirror
set mytics 5
set ylabel 'y (m)' offset 1.5,0
set tics front
unset key
set lmargin at screen 0.100000
set rmargin at screen 0.982857
set multiplot
set yrange [-0.620000:0.620000]
set tmargin at screen 0.922059
set bmargin at screen 0.655881
set title '(a) seeding run-04: fitness 128.8' noenhanced offset 0,-0.6
plot 'fig6_seeding_map.dat' index 2 with filledcurves closed fc rgb '#b89858' fs solid noborder notitle, \
     'fig6_seeding_map.dat' index 1 with filledcurves closed fc rgb '#b05050' fs solid noborder notitle, \
     'fig6_seeding_map.dat' index 0 with filledcurves closed fc rgb '#505050' fs solid noborder notitle, \
     'fig6_seeding.dat' using 4:5 with lines lw 0.6 lc rgb '#00a050' notitle, \
     'fig6_seeding.dat' using 2:3 with lines lw 1.6 lc rgb '#0050c0' notitle, \
     $p0_marks using 2:3 with points pt 7 ps 0.45 lc rgb '#0050c0' notitle, \
     $p0_marks using 2:3:(sprintf('%g', $1)) with labels offset 0,0.7 font ',6' tc rgb '#0050c0' notitle, \
     $p0_ends every ::0::0 using 1:2 with points pt 6 ps 1.2 lw 1.5 lc rgb '#000000' notitle, \
     $p0_ends every ::1::1 using 1:2 with points pt 5 ps 1.0 lc rgb '#000000' notitle
set yrange [-0.620000:0.620000]
set tmargin at screen 0.505567
set bmargin at screen 0.239389
set title '(b) gt run-07: fitness 123.3' noenhanced offset 0,-0.6
set xlabel 'x along the corridor (m)' offset 0,0.5
plot 'fig6_gt_map.dat' index 2 with filledcurves closed fc rgb '#b89858' fs solid noborder notitle, \
     'fig6_gt_map.dat' index 1 with filledcurves closed fc rgb '#b05050' fs solid noborder notitle, \
     'fig6_gt_map.dat' index 0 with filledcurves closed fc rgb '#505050' fs solid noborder notitle, \
     'fig6_gt.dat' using 4:5 with lines lw 0.6 lc rgb '#00a050' notitle, \
     'fig6_gt.dat' using 2:3 with lines lw 1.6 lc rgb '#0050c0' notitle, \
     $p1_marks using 2:3 with points pt 7 ps 0.45 lc rgb '#0050c0' notitle, \
     $p1_marks using 2:3:(sprintf('%g', $1)) with labels offset 0,0.7 font ',6' tc rgb '#0050c0' notitle, \
     $p1_ends every ::0::0 using 1:2 with points pt 6 ps 1.2 lw 1.5 lc rgb '#000000' notitle, \
     $p1_ends every ::1::1 using 1:2 with points pt 5 ps 1.0 lc rgb '#000000' notitle
set tmargin at screen 0.111344
set bmargin at screen 0.000000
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
set object rect from 0.02,0.65 to 0.06,0.85 fc rgb '#505050' fs solid noborder
set label 'walls' at 0.07,0.75 left noenhanced font ',7'
set object rect from 0.265,0.65 to 0.305,0.85 fc rgb '#b05050' fs solid noborder
set label 'tall boxes' at 0.315,0.75 left noenhanced font ',7'
set object rect from 0.51,0.65 to 0.55,0.85 fc rgb '#b89858' fs solid noborder
set label 'small boxes' at 0.56,0.75 left noenhanced font ',7'
set arrow from 0.755,0.75 to 0.795,0.75 nohead lw 1.6 lc rgb '#0050c0'
set label 'centre of mass' at 0.805,0.75 left noenhanced font ',7'
set arrow from 0.02,0.25 to 0.06,0.25 nohead lw 0.6 lc rgb '#00a050'
set label 'central segment' at 0.07,0.25 left noenhanced font ',7'
set label '' at 0.285,0.25 point pt 6 ps 1.2 lw 1.5 lc rgb '#000000'
set label 'start' at 0.315,0.25 left noenhanced font ',7'
set label '' at 0.53,0.25 point pt 5 ps 1.0 lc rgb '#000000'
set label 'end' at 0.56,0.25 left noenhanced font ',7'
set label '' at 0.775,0.25 point pt 7 ps 0.45 lc rgb '#0050c0'
set label 'every 2 s (time, s)' at 0.805,0.25 left noenhanced font ',7'
plot NaN notitle
unset multiplot
unset output
}
