# gnuplot script: displacement profiles of the last step of the DE scenes (docs/images/dem_chain.png).
# usage: gnuplot -e "shear='out/dem_transverse_shear/particles.csv'; axial='out/dem_axial_compression/particles.csv'" tools/plot_chain.gp
set terminal pngcairo size 1000,420 font "DejaVu Sans,11"
set output 'docs/images/dem_chain.png'
set datafile separator ','
set multiplot layout 1,2 title "11-particle glued quartz chain (Hertz-Mindlin bonds), last load step"
set xlabel 'x_0 [mm]'
set grid
set key top left
set ylabel 'q_x [nm]'
set title 'axial compression (0.5 N at the right end)'
plot axial using ($4*1e3):(($1==5)?$5*1e9:1/0) with linespoints pt 7 lw 2 title 'q_x'
set ylabel 'q_y [nm],  omega [urad]'
set title 'transverse shear (right end moved 100 nm)'
plot shear using ($4*1e3):(($1==4)?$6*1e9:1/0) with linespoints pt 7 lw 2 title 'q_y', \
     shear using ($4*1e3):(($1==4)?$7*1e6:1/0) with linespoints pt 5 lw 2 title 'omega'
unset multiplot
