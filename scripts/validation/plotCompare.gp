# Dry against wet (docs/validation.md, paper Fig. 10 and 13):
#   gnuplot -e "dry='RUN1'; wet='RUN2'; out='PREFIX'; mud=0.146; muw=0.15; cw=5" scripts/validation/plotCompare.gp
# Each run folder holds cells.csv, shearBands.csv and validation-sheared.dat (analyseFields.py).
# Writes PREFIX-tau-p.png (|tau| against p with the two fitted lines) and PREFIX-band.png
# (R_c(z) and R_c +- W of both).
set terminal pngcairo size 800,600 font "sans,11" noenhanced
set output out."-tau-p.png"
set xlabel "p [Pa]"
set ylabel "|tau| [Pa]"
set key top left
set grid
plot dry."/validation-sheared.dat" using 1:2 with points pt 7 ps 0.8 lc rgb "#1f77b4" title "dry", \
     wet."/validation-sheared.dat" using 1:2 with points pt 6 ps 1.0 lc rgb "#d62728" title "wet, V_b = 42 nl, theta = 0", \
     mud * x with lines lw 2 lc rgb "#1f77b4" title sprintf("dry: |tau| = %.3f p", mud), \
     muw * x + cw with lines lw 2 dt 2 lc rgb "#d62728" title sprintf("wet: |tau| = %.3f p + %.2f Pa", muw, cw)

set output out."-band.png"
set datafile separator ","
set xlabel "r [mm]"
set ylabel "z [mm]"
set key bottom left
plot dry."/shearBands.csv" skip 1 using ($2*1e3):($1*1e3):(int($12) == 0 ? 1 : 1/0) with linespoints lw 2 pt 7 lc rgb "#1f77b4" title "dry R_c", \
     dry."/shearBands.csv" skip 1 using (($2-$4)*1e3):($1*1e3):(int($12) == 0 ? 1 : 1/0) with lines dt 3 lc rgb "#1f77b4" title "dry R_c - W", \
     dry."/shearBands.csv" skip 1 using (($2+$4)*1e3):($1*1e3):(int($12) == 0 ? 1 : 1/0) with lines dt 3 lc rgb "#1f77b4" title "dry R_c + W", \
     wet."/shearBands.csv" skip 1 using ($2*1e3):($1*1e3):(int($12) == 0 ? 1 : 1/0) with linespoints lw 2 pt 6 dt 2 lc rgb "#d62728" title "wet R_c", \
     wet."/shearBands.csv" skip 1 using (($2-$4)*1e3):($1*1e3):(int($12) == 0 ? 1 : 1/0) with lines dt 3 lc rgb "#d62728" title "wet R_c - W", \
     wet."/shearBands.csv" skip 1 using (($2+$4)*1e3):($1*1e3):(int($12) == 0 ? 1 : 1/0) with lines dt 3 lc rgb "#d62728" title "wet R_c + W"
