# Validation plots of one coarse-grained run (docs/validation.md):
#   gnuplot -e "run='RUN'; out='PREFIX'; mu=0.14; c=0" scripts/validation/plotFields.gp
# run: folder with cells.csv, shearBands.csv, validation-sheared.dat (analyseFields.py);
# mu, c: the fitted line |tau| = mu p + c to draw. Writes PREFIX-tau-p.png, PREFIX-band.png.
if (!exists("mu")) mu = 0.14
if (!exists("c")) c = 0.0
set terminal pngcairo size 800,600 font "sans,11" noenhanced
set datafile separator ","

set output out."-tau-p.png"
set xlabel "p [Pa]"
set ylabel "|tau| [Pa]"
set key top left
set grid
# Every unflagged cell (grey), the sheared-zone cells used in the fit (size ~ gammadot).
set datafile separator whitespace
stats run."/validation-sheared.dat" using 3 nooutput name "G"
plot run."/validation-sheared.dat" using 1:2:(0.3 + 1.5 * $3 / G_max) with points pt 7 ps variable lc rgb "#1f77b4" title "sheared zone (size ~ gammadot)", \
     mu * x + c with lines lw 2 lc rgb "#d62728" title sprintf("|tau| = %.3f p + %.2f Pa", mu, c)

set output out."-band.png"
set datafile separator ","
set xlabel "r [mm]"
set ylabel "z [mm]"
set key bottom left
unset grid
set cblabel "gammadot [1/s]"
set palette rgbformulae 33,13,10
plot run."/cells.csv" skip 1 using ($1*1e3):($2*1e3):((int($11) & 1) == 0 ? $4 : 1/0) with points pt 5 ps 1.2 palette notitle, \
     run."/shearBands.csv" skip 1 using ($2*1e3):($1*1e3):(int($12) == 0 ? 1 : 1/0) with linespoints lw 2 lc rgb "black" title "R_c(z)", \
     run."/shearBands.csv" skip 1 using (($2-$4)*1e3):($1*1e3):(int($12) == 0 ? 1 : 1/0) with lines dt 2 lc rgb "black" title "R_c - W", \
     run."/shearBands.csv" skip 1 using (($2+$4)*1e3):($1*1e3):(int($12) == 0 ? 1 : 1/0) with lines dt 2 lc rgb "black" title "R_c + W"
