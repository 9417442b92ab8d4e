# Renders robust_values.png and robust_values.pdf: gnuplot robust_values.gp (in this folder).
do for [format in 'png pdf'] {
reset
if (format eq 'png') {
  set terminal pngcairo enhanced font 'Sans,8' fontscale 2.083 linewidth 2.083 pointscale 2.083 size 1050,429
} else {
  set terminal pdfcairo enhanced font 'Sans,8' fontscale 1 linewidth 2 size 7in,2.86in
}
set output 'robust_values.'.format
set datafile missing 'NaN'
set grid lc rgb '#e4e4e4'
unset key
set xtics out nomirror
set ytics out nomirror
set xlabel 'generation' offset 0,0.5
set ylabel offset 1.5,0
set multiplot
set lmargin at screen 0.10000
set rmargin at screen 0.46857
set tmargin at screen 0.90909
set bmargin at screen 0.36713
set title '(a) robust value of each run (K = 40)' noenhanced offset 0,-0.6
set xrange [-0.6:3.6]
set xtics ('canonical' 0, 'seeding' 1, 'gt' 2, 'stage-1 seeds' 3) rotate by 25 right
unset xlabel
set grid noxtics ytics
set yrange [0:60]
set ytics 0,20
set ylabel 'robust value (fitness)'
set object 1 rect from -0.32,29.9659 to 0.32,36.0539 behind fc rgb '#303030' fs transparent solid 0.15 border lc rgb '#303030'
set arrow 1 from -0.32,32.3517 to 0.32,32.3517 nohead lw 2.5 lc rgb '#303030' front
set object 2 rect from 0.68,29.2506 to 1.32,35.7891 behind fc rgb '#0040c0' fs transparent solid 0.15 border lc rgb '#0040c0'
set arrow 2 from 0.68,31.2869 to 1.32,31.2869 nohead lw 2.5 lc rgb '#0040c0' front
set object 3 rect from 1.68,24.1449 to 2.32,34.9425 behind fc rgb '#c02020' fs transparent solid 0.15 border lc rgb '#c02020'
set arrow 3 from 1.68,29.6600 to 2.32,29.6600 nohead lw 2.5 lc rgb '#c02020' front
set object 4 rect from 2.68,9.0415 to 3.32,30.7553 behind fc rgb '#6a3d9a' fs transparent solid 0.15 border lc rgb '#6a3d9a'
set arrow 4 from 2.68,19.6998 to 3.32,19.6998 nohead lw 2.5 lc rgb '#6a3d9a' front
plot 'robust_values.dat' index 0 using 2:3 with points pt 7 ps 0.45 lc rgb '#303030' notitle, \
     'robust_values.dat' index 1 using 2:3 with points pt 7 ps 0.45 lc rgb '#0040c0' notitle, \
     'robust_values.dat' index 2 using 2:3 with points pt 7 ps 0.45 lc rgb '#c02020' notitle, \
     'robust_values.dat' index 3 using 2:3 with points pt 7 ps 0.45 lc rgb '#6a3d9a' notitle
unset object
unset arrow
set grid xtics ytics
set lmargin at screen 0.60000
set rmargin at screen 0.96857
set tmargin at screen 0.90909
set bmargin at screen 0.36713
set title '(b) against best-of-run' noenhanced offset 0,-0.6
set xrange [0:124.8]
set xtics norotate 0,20
set format x '%.0f'
set xlabel 'best-of-run fitness' offset 0,0.5
set yrange [0:60]
set ytics 0,20
set ylabel 'robust value (fitness)'
plot x with lines dt 2 lw 1 lc rgb '#404040' notitle, \
     'robust_values.dat' index 0 using 4:3 with points pt 7 ps 0.45 lc rgb '#303030' notitle, \
     'robust_values.dat' index 1 using 4:3 with points pt 7 ps 0.45 lc rgb '#0040c0' notitle, \
     'robust_values.dat' index 2 using 4:3 with points pt 7 ps 0.45 lc rgb '#c02020' notitle
unset label
set lmargin at screen 0.05000
set rmargin at screen 0.96857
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
set label '' at 0.04,0.75 point pt 7 ps 0.6 lc rgb '#303030'
set label 'canonical: 38 runs' at 0.07,0.75 left noenhanced font ',7'
set label '' at 0.3667,0.75 point pt 7 ps 0.6 lc rgb '#0040c0'
set label 'seeding: 38 runs' at 0.3967,0.75 left noenhanced font ',7'
set label '' at 0.6933,0.75 point pt 7 ps 0.6 lc rgb '#c02020'
set label 'gt: 38 runs' at 0.7233,0.75 left noenhanced font ',7'
set label '' at 0.04,0.25 point pt 7 ps 0.6 lc rgb '#6a3d9a'
set label 'stage-1 seeds: 38 runs' at 0.07,0.25 left noenhanced font ',7'
set arrow from 0.3467,0.25 to 0.3867,0.25 nohead lw 1 dt 2 lc rgb '#404040'
set label 'robust = best-of-run' at 0.3967,0.25 left noenhanced font ',7'
set object rect from 0.6733,0.15 to 0.7133,0.35 fc rgb '#cfcfcf' fs solid noborder
set label 'box: quartiles, bar: median' at 0.7233,0.25 left noenhanced font ',7'
plot NaN notitle
unset multiplot
unset output
}
