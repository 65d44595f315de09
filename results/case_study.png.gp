set terminal pngcairo size 1000,600 font 'sans,11' noenhanced
set output 'case_study.png.tmp'
set title 'Case study: vehicle placed_0 on the ring, each method driving every vehicle (seed 1)'
set xlabel 'time (s)'
set ylabel 'distance travelled along the route (m)'
set key top left box opaque
set grid
plot 'case_study_expert.dat' using 1:2 with points pt 7 ps 0.5 lc rgb '#999999' title 'expert (dense, unobserved)', \
     'case_study_cfm-rs.dat' using 1:2 with lines lw 2 title 'CFM-RS', \
     'case_study_cfm-ts.dat' using 1:2 with lines lw 2 title 'CFM-TS', \
     'case_study_bc.dat' using 1:2 with lines lw 2 title 'BC', \
     'case_study_gail.dat' using 1:2 with lines lw 2 title 'GAIL', \
     'case_study_imin-gail.dat' using 1:2 with lines lw 2 title 'ImIn-GAIL', \
     'case_study_observed.dat' using 1:2 with points pt 9 ps 2.2 lc rgb '#d62728' title 'observed by a camera'
unset output
