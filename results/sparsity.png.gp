set terminal pngcairo size 1000,600 font 'sans,11' noenhanced
set output 'sparsity.png.tmp'
set multiplot layout 1,2 title 'ImIn-GAIL against the sampling rate of the expert (mean and std over seeds)'
set grid
set key top right box opaque
set xrange [0:105]
set xlabel 'sampling rate of the dense expert (%)'
set ylabel 'RMSE of travel time (s)'
set title 'travel time'
plot 'sparsity_hangzhou_4x4.dat' using 1:2:3 with yerrorlines lw 2 title 'HZ 4x4', \
     'sparsity_intersection.dat' using 1:2:3 with yerrorlines lw 2 title 'Intersection', \
     'sparsity_la_1x4.dat' using 1:2:3 with yerrorlines lw 2 title 'LA 1x4', \
     'sparsity_ring.dat' using 1:2:3 with yerrorlines lw 2 title 'Ring'
set ylabel 'RMSE of position (km)'
set title 'position'
plot 'sparsity_hangzhou_4x4.dat' using 1:4:5 with yerrorlines lw 2 title 'HZ 4x4', \
     'sparsity_intersection.dat' using 1:4:5 with yerrorlines lw 2 title 'Intersection', \
     'sparsity_la_1x4.dat' using 1:4:5 with yerrorlines lw 2 title 'LA 1x4', \
     'sparsity_ring.dat' using 1:4:5 with yerrorlines lw 2 title 'Ring'
unset multiplot
unset output
