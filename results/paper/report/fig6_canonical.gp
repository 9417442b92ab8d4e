# Renders fig6_canonical.png and fig6_canonical.pdf: gnuplot fig6_canonical.gp (in this folder).
$p0_ends << EOD
0.035000 0.000000
7.285515 0.418182
EOD
$p0_marks << EOD
2 1.327526 -0.184889
4 2.934066 -0.084618
6 4.019224 -0.156133
8 4.198663 0.321868
10 4.549995 0.390043
12 5.695650 0.139855
14 7.120397 0.355459
EOD
$p0_labels << EOD
1.327526 -0.184889 "2"
2.934066 -0.084618 "4"
4.019224 -0.156133 "6"
4.198663 0.321868 "8"
4.549995 0.390043 "10"
5.695650 0.139855 "12"
7.120397 0.355459 "14"
EOD
do for [format in 'png pdf'] {
reset
if (format eq 'png') {
  set terminal pngcairo enhanced font 'Sans,8' fontscale 2.083 linewidth 2.083 pointscale 2.083 size 1050,350
} else {
  set terminal pdfcairo enhanced font 'Sans,8' fontscale 1 linewidth 2 size 7in,2.333in
}
set output 'fig6_canonical.'.format
set xrange [-0.100000:7.580000]
set xtics 1 out nomirror
set mxtics 2
set ytics 0.5 out nomirror
set mytics 5
set ylabel 'y (m)' offset 1.5,0
set tics front
unset key
set style textbox opaque margins 0.5,0.2 noborder
set lmargin at screen 0.100000
set rmargin at screen 0.982857
set multiplot
set yrange [-0.620000:0.620000]
set tmargin at screen 0.871429
set bmargin at screen 0.443795
set title 'canonical run-01: fitness 120.0' noenhanced offset 0,-0.6
set format x '%g'
set xlabel 'x along the corridor (m)' offset 0,0.5
unset arrow
set arrow from first 6.072500, graph 0 to first 6.072500, graph 1 nohead front lw 1.2 dt 2 lc rgb '#3cc060'
set arrow from first 7.280000, graph 0 to first 7.280000, graph 1 nohead front lw 1.5 lc rgb '#d04040'
plot 'fig6_canonical_map.dat' index 2 with filledcurves closed fc rgb '#8a6a45' fs solid noborder notitle, \
     'fig6_canonical_map.dat' index 1 with filledcurves closed fc rgb '#4a78c8' fs solid noborder notitle, \
     'fig6_canonical_map.dat' index 0 with filledcurves closed fc rgb '#9aa0a8' fs solid noborder notitle, \
     'fig6_canonical.dat' using 4:5 with lines lw 0.6 lc rgb '#2ab0a0' notitle, \
     'fig6_canonical.dat' using 2:3 with lines lw 1.6 lc rgb '#000000' notitle, \
     $p0_marks using 2:3 with points pt 7 ps 0.45 lc rgb '#000000' notitle, \
     $p0_labels using 1:2:3 with labels boxed offset 0,0.7 font ',6' tc rgb '#303030' notitle, \
     $p0_ends every ::0::0 using 1:2 with points pt 6 ps 1.2 lw 1.5 lc rgb '#e07010' notitle, \
     $p0_ends every ::1::1 using 1:2 with points pt 5 ps 1.0 lc rgb '#e07010' notitle
set tmargin at screen 0.244286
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
set object rect from 0.02,0.7667 to 0.06,0.9 fc rgb '#9aa0a8' fs solid noborder
set label 'walls' at 0.07,0.8333 left noenhanced font ',7'
set object rect from 0.265,0.7667 to 0.305,0.9 fc rgb '#4a78c8' fs solid noborder
set label 'tall boxes' at 0.315,0.8333 left noenhanced font ',7'
set object rect from 0.51,0.7667 to 0.55,0.9 fc rgb '#8a6a45' fs solid noborder
set label 'small boxes' at 0.56,0.8333 left noenhanced font ',7'
set arrow from 0.755,0.8333 to 0.795,0.8333 nohead lw 1.2 dt 2 lc rgb '#3cc060'
set label 'fitness 100' at 0.805,0.8333 left noenhanced font ',7'
set arrow from 0.02,0.5 to 0.06,0.5 nohead lw 1.5 lc rgb '#d04040'
set label 'exit (fitness 120)' at 0.07,0.5 left noenhanced font ',7'
set arrow from 0.265,0.5 to 0.305,0.5 nohead lw 1.6 lc rgb '#000000'
set label 'centre of mass' at 0.315,0.5 left noenhanced font ',7'
set arrow from 0.51,0.5 to 0.55,0.5 nohead lw 0.6 lc rgb '#2ab0a0'
set label 'central segment' at 0.56,0.5 left noenhanced font ',7'
set label '' at 0.775,0.5 point pt 6 ps 1.2 lw 1.5 lc rgb '#e07010'
set label 'start' at 0.805,0.5 left noenhanced font ',7'
set label '' at 0.04,0.1667 point pt 5 ps 1.0 lc rgb '#e07010'
set label 'end' at 0.07,0.1667 left noenhanced font ',7'
set label '' at 0.285,0.1667 point pt 7 ps 0.45 lc rgb '#000000'
set label 'every 2 s (time, s)' at 0.315,0.1667 left noenhanced font ',7'
plot NaN notitle
unset multiplot
unset output
}
