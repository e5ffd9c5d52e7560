# gnuplot accuracy-cost.gp, in its directory: accuracy-cost.png from accuracy-cost.csv
set terminal pngcairo size 1200,480 font ',10'
set output 'accuracy-cost.png'
set datafile separator ','
set logscale xy
set grid
set format x '%g'
set format y '%g'
set xlabel 'wall time (s)'
set multiplot layout 1,2 title 'Sluice: error against wall time (Pareto front: thick grey line)'
set title 'spheric2Impact: impactPeak'
set ylabel 'error'
set key bottom left font ',8'
plot '< awk -F, ''$2=="impactPeak" && $12==1'' accuracy-cost.csv' using 8:11 with lines lw 8 lc rgb '#cccccc' title 'Pareto front', \
     '< awk -F, ''$2=="impactPeak" && $3=="riemannLimiter"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#000000' pt 1 title 'Riemann, low-dissipation limiter', \
     '< awk -F, ''$2=="impactPeak" && $3=="riemannPlain"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#e41a1c' pt 2 title 'Riemann, no limiter', \
     '< awk -F, ''$2=="impactPeak" && $3=="weighted0.02"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#377eb8' pt 3 title 'WEIGHTED, alpha 0.02', \
     '< awk -F, ''$2=="impactPeak" && $3=="instant20"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#4daf4a' pt 4 title 'INSTANT filter every 20 steps', \
     '< awk -F, ''$2=="impactPeak" && $3=="incremental20"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#984ea3' pt 5 title 'INCREMENTAL filter every 20 steps', \
     '< awk -F, ''$2=="impactPeak" && $3=="eta1"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#ff7f00' pt 6 title 'Riemann, limiter eta 1', \
     '< awk -F, ''$2=="impactPeak" && $3=="eta10"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#a65628' pt 7 title 'Riemann, limiter eta 10', \
     '< awk -F, ''$2=="impactPeak" && $3=="soundSpeed1.5"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#f781bf' pt 8 title 'sound speed c0 times 1.5', \
     '< awk -F, ''$2=="impactPeak" && $3=="soundSpeed2"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#999999' pt 9 title 'sound speed c0 times 2'
set title 'spheric2Impact: impactImpulse'
set ylabel 'error'
unset key
plot '< awk -F, ''$2=="impactImpulse" && $12==1'' accuracy-cost.csv' using 8:11 with lines lw 8 lc rgb '#cccccc' title 'Pareto front', \
     '< awk -F, ''$2=="impactImpulse" && $3=="riemannLimiter"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#000000' pt 1 title 'Riemann, low-dissipation limiter', \
     '< awk -F, ''$2=="impactImpulse" && $3=="riemannPlain"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#e41a1c' pt 2 title 'Riemann, no limiter', \
     '< awk -F, ''$2=="impactImpulse" && $3=="weighted0.02"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#377eb8' pt 3 title 'WEIGHTED, alpha 0.02', \
     '< awk -F, ''$2=="impactImpulse" && $3=="instant20"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#4daf4a' pt 4 title 'INSTANT filter every 20 steps', \
     '< awk -F, ''$2=="impactImpulse" && $3=="incremental20"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#984ea3' pt 5 title 'INCREMENTAL filter every 20 steps', \
     '< awk -F, ''$2=="impactImpulse" && $3=="eta1"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#ff7f00' pt 6 title 'Riemann, limiter eta 1', \
     '< awk -F, ''$2=="impactImpulse" && $3=="eta10"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#a65628' pt 7 title 'Riemann, limiter eta 10', \
     '< awk -F, ''$2=="impactImpulse" && $3=="soundSpeed1.5"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#f781bf' pt 8 title 'sound speed c0 times 1.5', \
     '< awk -F, ''$2=="impactImpulse" && $3=="soundSpeed2"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#999999' pt 9 title 'sound speed c0 times 2'
unset multiplot
