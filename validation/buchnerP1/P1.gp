set terminal png size 900,560
set output 'validation/buchnerP1/P1.png'
set datafile separator ','
set key left top
set grid
set title 'Dam break 2H x H: pressure at P1, H/dx = 40'
set xlabel 'T = t sqrt(g/H)'
set ylabel 'p / (rho g H)'
plot '< grep ^pysph_P1 /work/main/tests/validation/reference/buchner2002_zhou1999_dambreak_wall_pressure.csv' using 2:3 with points pt 7 title 'Buchner 2002 (PySPH digitisation)', \
     '< grep ^trixi_P1 /work/main/tests/validation/reference/buchner2002_zhou1999_dambreak_wall_pressure.csv' using 2:3 with points pt 6 title 'Buchner 2002 (TrixiParticles digitisation)', \
     'validation/buchnerP1/P1.csv' using 1:2 with lines title 'Sluice'
