set terminal pngcairo enhanced font 'Sans,10' size 1200,840
set output 'fig5.png'
set datafile missing 'NaN'
set key top left
set grid
set xlabel 'generation'
set ylabel 'best fitness'
set yrange [0:*]
set multiplot layout 2,2 title 'Figure 5: fitness convergence (thin: runs, thick: mean of finished runs, dashed: unfinished)'
set title 'canonical (corridor)'
plot for [c=3:6] 'fig5_stage2_canonical.dat' using 1:c with lines lw 0.7 lc rgb '#a0a0a0' notitle, \
     'fig5_stage2_canonical.dat' using 1:2 with lines lw 3 lc rgb '#303030' title 'canonical mean (4 runs)'
set title 'Stage 1 (sensorless, plain)'
plot for [c=3:6] 'fig5_stage1_seeding.dat' using 1:c with lines lw 0.7 lc rgb '#90a8e0' notitle, \
     'fig5_stage1_seeding.dat' using 1:2 with lines lw 3 lc rgb '#0040c0' title 'seeding mean (4 runs)', \
     for [c=3:6] 'fig5_stage1_gt.dat' using 1:c with lines lw 0.7 lc rgb '#e8a0a0' notitle, \
     'fig5_stage1_gt.dat' using 1:2 with lines lw 3 lc rgb '#c02020' title 'gt mean (4 runs)'
set title 'seeding: stage 2 (corridor)'
plot for [c=3:6] 'fig5_stage2_seeding.dat' using 1:c with lines lw 0.7 lc rgb '#90a8e0' notitle, \
     'fig5_stage2_seeding.dat' using 1:2 with lines lw 3 lc rgb '#0040c0' title 'seeding mean (4 runs)'
set title 'gt: stage 2 (corridor)'
plot for [c=3:6] 'fig5_stage2_gt.dat' using 1:c with lines lw 0.7 lc rgb '#e8a0a0' notitle, \
     'fig5_stage2_gt.dat' using 1:2 with lines lw 3 lc rgb '#c02020' title 'gt mean (4 runs)'
unset multiplot
