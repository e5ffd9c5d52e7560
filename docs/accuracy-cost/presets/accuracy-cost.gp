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
     '< awk -F, ''$2=="decayRate" && $3=="presetFast"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#e41a1c' pt 2 title 'preset fast', \
     '< awk -F, ''$2=="decayRate" && $3=="presetBalanced"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#377eb8' pt 3 title 'preset balanced', \
     '< awk -F, ''$2=="decayRate" && $3=="presetAccurate"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#4daf4a' pt 4 title 'preset accurate'
set title 'taylorGreen: L2velocity'
set ylabel 'error'
unset key
plot '< awk -F, ''$2=="L2velocity" && $12==1'' accuracy-cost.csv' using 8:11 with lines lw 8 lc rgb '#cccccc' title 'Pareto front', \
     '< awk -F, ''$2=="L2velocity" && $3=="riemannLimiter"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#000000' pt 1 title 'Riemann, low-dissipation limiter', \
     '< awk -F, ''$2=="L2velocity" && $3=="presetFast"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#e41a1c' pt 2 title 'preset fast', \
     '< awk -F, ''$2=="L2velocity" && $3=="presetBalanced"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#377eb8' pt 3 title 'preset balanced', \
     '< awk -F, ''$2=="L2velocity" && $3=="presetAccurate"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#4daf4a' pt 4 title 'preset accurate'
set title 'hydrostatic: bottomPressure'
set ylabel 'error'
unset key
plot '< awk -F, ''$2=="bottomPressure" && $12==1'' accuracy-cost.csv' using 8:11 with lines lw 8 lc rgb '#cccccc' title 'Pareto front', \
     '< awk -F, ''$2=="bottomPressure" && $3=="riemannLimiter"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#000000' pt 1 title 'Riemann, low-dissipation limiter', \
     '< awk -F, ''$2=="bottomPressure" && $3=="presetFast"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#e41a1c' pt 2 title 'preset fast', \
     '< awk -F, ''$2=="bottomPressure" && $3=="presetBalanced"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#377eb8' pt 3 title 'preset balanced', \
     '< awk -F, ''$2=="bottomPressure" && $3=="presetAccurate"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#4daf4a' pt 4 title 'preset accurate'
set title 'poiseuille: L2profile'
set ylabel 'error'
unset key
plot '< awk -F, ''$2=="L2profile" && $12==1'' accuracy-cost.csv' using 8:11 with lines lw 8 lc rgb '#cccccc' title 'Pareto front', \
     '< awk -F, ''$2=="L2profile" && $3=="riemannLimiter"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#000000' pt 1 title 'Riemann, low-dissipation limiter', \
     '< awk -F, ''$2=="L2profile" && $3=="presetFast"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#e41a1c' pt 2 title 'preset fast', \
     '< awk -F, ''$2=="L2profile" && $3=="presetBalanced"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#377eb8' pt 3 title 'preset balanced', \
     '< awk -F, ''$2=="L2profile" && $3=="presetAccurate"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#4daf4a' pt 4 title 'preset accurate'
set title 'damBreakP1: P1firstPeak'
set ylabel 'error'
unset key
plot '< awk -F, ''$2=="P1firstPeak" && $12==1'' accuracy-cost.csv' using 8:11 with lines lw 8 lc rgb '#cccccc' title 'Pareto front', \
     '< awk -F, ''$2=="P1firstPeak" && $3=="riemannLimiter"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#000000' pt 1 title 'Riemann, low-dissipation limiter', \
     '< awk -F, ''$2=="P1firstPeak" && $3=="presetFast"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#e41a1c' pt 2 title 'preset fast', \
     '< awk -F, ''$2=="P1firstPeak" && $3=="presetBalanced"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#377eb8' pt 3 title 'preset balanced', \
     '< awk -F, ''$2=="P1firstPeak" && $3=="presetAccurate"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#4daf4a' pt 4 title 'preset accurate'
set title 'surgeFront: frontRMS'
set ylabel 'error'
unset key
plot '< awk -F, ''$2=="frontRMS" && $12==1'' accuracy-cost.csv' using 8:11 with lines lw 8 lc rgb '#cccccc' title 'Pareto front', \
     '< awk -F, ''$2=="frontRMS" && $3=="riemannLimiter"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#000000' pt 1 title 'Riemann, low-dissipation limiter', \
     '< awk -F, ''$2=="frontRMS" && $3=="presetFast"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#e41a1c' pt 2 title 'preset fast', \
     '< awk -F, ''$2=="frontRMS" && $3=="presetBalanced"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#377eb8' pt 3 title 'preset balanced', \
     '< awk -F, ''$2=="frontRMS" && $3=="presetAccurate"'' accuracy-cost.csv' using 8:11 with linespoints lc rgb '#4daf4a' pt 4 title 'preset accurate'
unset multiplot
