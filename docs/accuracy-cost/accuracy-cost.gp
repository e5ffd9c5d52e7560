# gnuplot accuracy-cost.gp, in its directory: accuracy-cost.png from accuracy-cost.csv
set terminal pngcairo size 1800,960 font ',10'
set output 'accuracy-cost.png'
set datafile separator ','
set logscale xy
set grid
set format x '%g'
set format y '%g'
set xlabel 'wall time (s)'
set multiplot layout 2,3 title 'Sluice: error against wall time (Pareto front: thick grey line)'
set title 'taylorGreen: decayRate'
set ylabel 'error'
set key bottom left font ',8'
plot '< awk -F, ''$2=="decayRate" && $12==1'' accuracy-cost.csv' using 8:11 with lines lw 8 lc rgb '#cccccc' title 'Pareto front', \
     '< awk -F, ''$2=="decayRate" && $3=="riemannLimiter"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#000000' pt 1 title 'Riemann, low-dissipation limiter', \
     '< awk -F, ''$2=="decayRate" && $3=="riemannPlain"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#e41a1c' pt 2 title 'Riemann, no limiter', \
     '< awk -F, ''$2=="decayRate" && $3=="weighted0.02"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#377eb8' pt 3 title 'WEIGHTED, alpha 0.02', \
     '< awk -F, ''$2=="decayRate" && $3=="weighted0.1"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#4daf4a' pt 4 title 'WEIGHTED, alpha 0.1', \
     '< awk -F, ''$2=="decayRate" && $3=="instant20"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#984ea3' pt 5 title 'INSTANT filter every 20 steps', \
     '< awk -F, ''$2=="decayRate" && $3=="instant5"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#ff7f00' pt 6 title 'INSTANT filter every 5 steps', \
     '< awk -F, ''$2=="decayRate" && $3=="incremental20"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#a65628' pt 7 title 'INCREMENTAL filter every 20 steps', \
     '< awk -F, ''$2=="decayRate" && $3=="incremental5"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#f781bf' pt 8 title 'INCREMENTAL filter every 5 steps', \
     '< awk -F, ''$2=="decayRate" && $3=="cubicSpline"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#999999' pt 9 title 'cubic spline kernel', \
     '< awk -F, ''$2=="decayRate" && $3=="singleCriterion"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#66c2a5' pt 10 title 'single-criterion time stepping'
set title 'taylorGreen: L2velocity'
set ylabel 'error'
unset key
plot '< awk -F, ''$2=="L2velocity" && $12==1'' accuracy-cost.csv' using 8:11 with lines lw 8 lc rgb '#cccccc' title 'Pareto front', \
     '< awk -F, ''$2=="L2velocity" && $3=="riemannLimiter"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#000000' pt 1 title 'Riemann, low-dissipation limiter', \
     '< awk -F, ''$2=="L2velocity" && $3=="riemannPlain"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#e41a1c' pt 2 title 'Riemann, no limiter', \
     '< awk -F, ''$2=="L2velocity" && $3=="weighted0.02"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#377eb8' pt 3 title 'WEIGHTED, alpha 0.02', \
     '< awk -F, ''$2=="L2velocity" && $3=="weighted0.1"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#4daf4a' pt 4 title 'WEIGHTED, alpha 0.1', \
     '< awk -F, ''$2=="L2velocity" && $3=="instant20"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#984ea3' pt 5 title 'INSTANT filter every 20 steps', \
     '< awk -F, ''$2=="L2velocity" && $3=="instant5"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#ff7f00' pt 6 title 'INSTANT filter every 5 steps', \
     '< awk -F, ''$2=="L2velocity" && $3=="incremental20"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#a65628' pt 7 title 'INCREMENTAL filter every 20 steps', \
     '< awk -F, ''$2=="L2velocity" && $3=="incremental5"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#f781bf' pt 8 title 'INCREMENTAL filter every 5 steps', \
     '< awk -F, ''$2=="L2velocity" && $3=="cubicSpline"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#999999' pt 9 title 'cubic spline kernel', \
     '< awk -F, ''$2=="L2velocity" && $3=="singleCriterion"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#66c2a5' pt 10 title 'single-criterion time stepping'
set title 'hydrostatic: bottomPressure'
set ylabel 'error'
unset key
plot '< awk -F, ''$2=="bottomPressure" && $12==1'' accuracy-cost.csv' using 8:11 with lines lw 8 lc rgb '#cccccc' title 'Pareto front', \
     '< awk -F, ''$2=="bottomPressure" && $3=="riemannLimiter"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#000000' pt 1 title 'Riemann, low-dissipation limiter', \
     '< awk -F, ''$2=="bottomPressure" && $3=="riemannPlain"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#e41a1c' pt 2 title 'Riemann, no limiter', \
     '< awk -F, ''$2=="bottomPressure" && $3=="weighted0.02"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#377eb8' pt 3 title 'WEIGHTED, alpha 0.02', \
     '< awk -F, ''$2=="bottomPressure" && $3=="weighted0.1"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#4daf4a' pt 4 title 'WEIGHTED, alpha 0.1', \
     '< awk -F, ''$2=="bottomPressure" && $3=="instant20"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#984ea3' pt 5 title 'INSTANT filter every 20 steps', \
     '< awk -F, ''$2=="bottomPressure" && $3=="instant5"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#ff7f00' pt 6 title 'INSTANT filter every 5 steps', \
     '< awk -F, ''$2=="bottomPressure" && $3=="incremental20"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#a65628' pt 7 title 'INCREMENTAL filter every 20 steps', \
     '< awk -F, ''$2=="bottomPressure" && $3=="incremental5"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#f781bf' pt 8 title 'INCREMENTAL filter every 5 steps', \
     '< awk -F, ''$2=="bottomPressure" && $3=="cubicSpline"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#999999' pt 9 title 'cubic spline kernel', \
     '< awk -F, ''$2=="bottomPressure" && $3=="singleCriterion"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#66c2a5' pt 10 title 'single-criterion time stepping'
set title 'poiseuille: L2profile'
set ylabel 'error'
unset key
plot '< awk -F, ''$2=="L2profile" && $12==1'' accuracy-cost.csv' using 8:11 with lines lw 8 lc rgb '#cccccc' title 'Pareto front', \
     '< awk -F, ''$2=="L2profile" && $3=="riemannLimiter"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#000000' pt 1 title 'Riemann, low-dissipation limiter', \
     '< awk -F, ''$2=="L2profile" && $3=="riemannPlain"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#e41a1c' pt 2 title 'Riemann, no limiter', \
     '< awk -F, ''$2=="L2profile" && $3=="weighted0.02"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#377eb8' pt 3 title 'WEIGHTED, alpha 0.02', \
     '< awk -F, ''$2=="L2profile" && $3=="weighted0.1"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#4daf4a' pt 4 title 'WEIGHTED, alpha 0.1', \
     '< awk -F, ''$2=="L2profile" && $3=="instant20"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#984ea3' pt 5 title 'INSTANT filter every 20 steps', \
     '< awk -F, ''$2=="L2profile" && $3=="instant5"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#ff7f00' pt 6 title 'INSTANT filter every 5 steps', \
     '< awk -F, ''$2=="L2profile" && $3=="incremental20"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#a65628' pt 7 title 'INCREMENTAL filter every 20 steps', \
     '< awk -F, ''$2=="L2profile" && $3=="incremental5"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#f781bf' pt 8 title 'INCREMENTAL filter every 5 steps', \
     '< awk -F, ''$2=="L2profile" && $3=="cubicSpline"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#999999' pt 9 title 'cubic spline kernel', \
     '< awk -F, ''$2=="L2profile" && $3=="singleCriterion"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#66c2a5' pt 10 title 'single-criterion time stepping'
set title 'damBreakP1: P1firstPeak'
set ylabel 'error'
unset key
plot '< awk -F, ''$2=="P1firstPeak" && $12==1'' accuracy-cost.csv' using 8:11 with lines lw 8 lc rgb '#cccccc' title 'Pareto front', \
     '< awk -F, ''$2=="P1firstPeak" && $3=="riemannLimiter"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#000000' pt 1 title 'Riemann, low-dissipation limiter', \
     '< awk -F, ''$2=="P1firstPeak" && $3=="riemannPlain"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#e41a1c' pt 2 title 'Riemann, no limiter', \
     '< awk -F, ''$2=="P1firstPeak" && $3=="weighted0.02"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#377eb8' pt 3 title 'WEIGHTED, alpha 0.02', \
     '< awk -F, ''$2=="P1firstPeak" && $3=="weighted0.1"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#4daf4a' pt 4 title 'WEIGHTED, alpha 0.1', \
     '< awk -F, ''$2=="P1firstPeak" && $3=="instant20"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#984ea3' pt 5 title 'INSTANT filter every 20 steps', \
     '< awk -F, ''$2=="P1firstPeak" && $3=="instant5"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#ff7f00' pt 6 title 'INSTANT filter every 5 steps', \
     '< awk -F, ''$2=="P1firstPeak" && $3=="incremental20"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#a65628' pt 7 title 'INCREMENTAL filter every 20 steps', \
     '< awk -F, ''$2=="P1firstPeak" && $3=="incremental5"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#f781bf' pt 8 title 'INCREMENTAL filter every 5 steps', \
     '< awk -F, ''$2=="P1firstPeak" && $3=="cubicSpline"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#999999' pt 9 title 'cubic spline kernel', \
     '< awk -F, ''$2=="P1firstPeak" && $3=="singleCriterion"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#66c2a5' pt 10 title 'single-criterion time stepping'
set title 'surgeFront: frontRMS'
set ylabel 'error'
unset key
plot '< awk -F, ''$2=="frontRMS" && $12==1'' accuracy-cost.csv' using 8:11 with lines lw 8 lc rgb '#cccccc' title 'Pareto front', \
     '< awk -F, ''$2=="frontRMS" && $3=="riemannLimiter"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#000000' pt 1 title 'Riemann, low-dissipation limiter', \
     '< awk -F, ''$2=="frontRMS" && $3=="riemannPlain"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#e41a1c' pt 2 title 'Riemann, no limiter', \
     '< awk -F, ''$2=="frontRMS" && $3=="weighted0.02"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#377eb8' pt 3 title 'WEIGHTED, alpha 0.02', \
     '< awk -F, ''$2=="frontRMS" && $3=="weighted0.1"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#4daf4a' pt 4 title 'WEIGHTED, alpha 0.1', \
     '< awk -F, ''$2=="frontRMS" && $3=="instant20"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#984ea3' pt 5 title 'INSTANT filter every 20 steps', \
     '< awk -F, ''$2=="frontRMS" && $3=="instant5"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#ff7f00' pt 6 title 'INSTANT filter every 5 steps', \
     '< awk -F, ''$2=="frontRMS" && $3=="incremental20"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#a65628' pt 7 title 'INCREMENTAL filter every 20 steps', \
     '< awk -F, ''$2=="frontRMS" && $3=="incremental5"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#f781bf' pt 8 title 'INCREMENTAL filter every 5 steps', \
     '< awk -F, ''$2=="frontRMS" && $3=="cubicSpline"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#999999' pt 9 title 'cubic spline kernel', \
     '< awk -F, ''$2=="frontRMS" && $3=="singleCriterion"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#66c2a5' pt 10 title 'single-criterion time stepping'
unset multiplot
