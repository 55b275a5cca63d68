# The figures of the paper study (docs/paper-study.md), each as PNG and SVG:
#   gnuplot -e "work='WORK'; keep='KEEP'; out='DOCS'" scripts/paperStudy/figures.gp
# work: the data paperStudy.py wrote (NAME-cells.dat: p tau gammadot I eta r z of the sheared
# cells; NAME-band.dat: z Rc RcErr W WErr in mm; lines.dat: name mu c); keep: the kept
# results. NAME-field.dat: r z gammadot of every cell for Fig. 9. Figure numbers are the paper's.
set datafile commentschars "#"
cell(n) = work."/".n."-cells.dat"
band(n) = work."/".n."-band.dat"
line_mu(n) = real(system("awk '$1==\"".n."\"{print $2}' ".work."/lines.dat"))
line_c(n) = real(system("awk '$1==\"".n."\"{print $3}' ".work."/lines.dat"))
# Symbol size grows with the local strain rate, as in the paper's figures.
stats cell("dry") using 3 nooutput name "G"
size(g) = 0.3 + 1.5 * g / G_max

do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 800,600 font "sans,11" noenhanced } else { set terminal svg size 800,600 font "sans,11" noenhanced }

  # Fig. 8: |tau| against p, dry, with mu_m p.
  set output out."/fig08-tau-p-dry.".fmt
  set xlabel "p [Pa]"; set ylabel "|tau| [Pa]"; set key top left; set grid
  unset logscale
  mu = line_mu("dry")
  plot cell("dry") using 1:2:(size($3)) with points pt 7 ps variable lc rgb "#1f77b4" title "dry, sheared cells (size ~ gammadot)", \
       mu * x with lines lw 2 lc rgb "#d62728" title sprintf("|tau| = %.3f p", mu)

  # Fig. 9: gammadot(r, z) with R_c and R_c -+ W.
  set output out."/fig09-strain-rate-dry.".fmt
  set xlabel "r [mm]"; set ylabel "z [mm]"; set key bottom left; unset grid
  set cblabel "gammadot [1/s]"; set palette rgbformulae 33,13,10
  plot work."/dry-field.dat" using 1:2:3 with points pt 5 ps 1.0 palette notitle, \
       band("dry") using 2:1 with linespoints lw 2 pt 7 ps 0.6 lc rgb "black" title "R_c(z)", \
       band("dry") using ($2-$4):1 with lines dt 2 lw 2 lc rgb "black" title "R_c -+ W", \
       band("dry") using ($2+$4):1 with lines dt 2 lw 2 lc rgb "black" notitle

  # Fig. 10: dry and wet |tau|(p) with mu_m p + c.
  set output out."/fig10-tau-p-wet.".fmt
  set xlabel "p [Pa]"; set ylabel "|tau| [Pa]"; set key top left; set grid
  plot cell("dry") using 1:2:(size($3)) with points pt 7 ps variable lc rgb "#1f77b4" title "dry", \
       cell("wet-4.2nl-0deg") using 1:2:(size($3)) with points pt 4 ps variable lc rgb "#2ca02c" title "V_b 4.2 nl, theta 0", \
       cell("wet-42nl-20deg") using 1:2:(size($3)) with points pt 8 ps variable lc rgb "#9467bd" title "V_b 42 nl, theta 20", \
       line_mu("dry") * x with lines lw 2 lc rgb "#1f77b4" title sprintf("dry: %.3f p", line_mu("dry")), \
       line_mu("wet-4.2nl-0deg") * x + line_c("wet-4.2nl-0deg") with lines dt 2 lw 2 lc rgb "#2ca02c" \
         title sprintf("4.2 nl: %.3f p + %.1f Pa", line_mu("wet-4.2nl-0deg"), line_c("wet-4.2nl-0deg")), \
       line_mu("wet-42nl-20deg") * x + line_c("wet-42nl-20deg") with lines dt 4 lw 2 lc rgb "#9467bd" \
         title sprintf("42 nl 20: %.3f p + %.1f Pa", line_mu("wet-42nl-20deg"), line_c("wet-42nl-20deg"))

  # Figs. 11 and 12: eta(I), dry against each wet material (two panels each).
  set xlabel "I"; set ylabel "eta [Pa s]"; set logscale xy; set format x "%.0e"; set format y "%.0e"; set key top right
  do for [fig in "11 12"] {
    if (fig eq "11") { wa = "wet-4.2nl-0deg"; la = "V_b 4.2 nl, theta 0"; wb = "wet-42nl-0deg"; lb = "V_b 42 nl, theta 0" } \
    else { wa = "wet-42nl-10deg"; la = "V_b 42 nl, theta 10"; wb = "wet-42nl-20deg"; lb = "V_b 42 nl, theta 20" }
    if (fmt eq "png") { set terminal pngcairo size 800,1000 font "sans,11" noenhanced } else { set terminal svg size 800,1000 font "sans,11" noenhanced }
    set output out."/fig".fig."-eta-I.".fmt
    set multiplot layout 2,1
    do for [w in wa." ".wb] {
      lab = (w eq wa) ? la : lb
      plot cell("dry") using 4:5:(size($3)) with points pt 7 ps variable lc rgb "#1f77b4" title "dry", \
           cell(w) using 4:5:(size($3)) with points pt 6 ps variable lc rgb "#d62728" title lab
    }
    unset multiplot
  }
  unset logscale; set format x "% h"; set format y "% h"

  # Fig. 13: the shear bands, R_c (solid) and R_c -+ W (dashed) against z; top: V_b, bottom: theta.
  if (fmt eq "png") { set terminal pngcairo size 800,1000 font "sans,11" noenhanced } else { set terminal svg size 800,1000 font "sans,11" noenhanced }
  set output out."/fig13-shear-bands.".fmt
  set xlabel "r [mm]"; set ylabel "z [mm]"; set key bottom left; set grid
  set multiplot layout 2,1
  do for [panel in "Vb theta"] {
    runs = (panel eq "Vb") ? "dry wet-4.2nl-0deg wet-42nl-0deg" : "dry wet-42nl-0deg wet-42nl-10deg wet-42nl-20deg"
    plot for [k=1:words(runs)] band(word(runs, k)) using 2:1 with linespoints lw 2 pt (k+5) lc k title word(runs, k), \
         for [k=1:words(runs)] band(word(runs, k)) using ($2-$4):1 with lines dt 2 lc k notitle, \
         for [k=1:words(runs)] band(word(runs, k)) using ($2+$4):1 with lines dt 2 lc k notitle
  }
  unset multiplot

  # R_c(z) and W(z) with their fit errors, every material side by side.
  set output out."/fig13-Rc-W.".fmt
  set multiplot layout 2,1
  all = "dry wet-4.2nl-0deg wet-42nl-0deg wet-42nl-10deg wet-42nl-20deg wet-42nl-0deg-full"
  set xlabel "z [mm]"; set ylabel "R_c [mm]"; set key top right
  plot for [k=1:words(all)] band(word(all, k)) using 1:2:3 with yerrorlines lw 2 pt (k+5) lc k title word(all, k)
  set ylabel "W [mm]"; set key top left
  plot for [k=1:words(all)] band(word(all, k)) using 1:4:5 with yerrorlines lw 2 pt (k+5) lc k title word(all, k)
  unset multiplot

  # The paper's closing question: Willett's simple form (Eq. 11) against the full one.
  if (fmt eq "png") { set terminal pngcairo size 1200,450 font "sans,11" noenhanced } else { set terminal svg size 1200,450 font "sans,11" noenhanced }
  set output out."/willett-simple-full.".fmt
  set multiplot layout 1,3
  set xlabel "p [Pa]"; set ylabel "|tau| [Pa]"; set key top left
  plot cell("wet-42nl-0deg") using 1:2 with points pt 7 ps 0.6 lc rgb "#1f77b4" title "simple (Eq. 11)", \
       cell("wet-42nl-0deg-full") using 1:2 with points pt 6 ps 0.6 lc rgb "#d62728" title "full"
  set xlabel "I"; set ylabel "eta [Pa s]"; set logscale xy; set format x "%.0e"; set format y "%.0e"
  plot cell("wet-42nl-0deg") using 4:5 with points pt 7 ps 0.6 lc rgb "#1f77b4" title "simple", \
       cell("wet-42nl-0deg-full") using 4:5 with points pt 6 ps 0.6 lc rgb "#d62728" title "full"
  unset logscale; set format x "% h"; set format y "% h"
  set xlabel "r [mm]"; set ylabel "z [mm]"; set key bottom left
  plot band("wet-42nl-0deg") using 2:1 with linespoints lw 2 lc rgb "#1f77b4" title "R_c simple", \
       band("wet-42nl-0deg-full") using 2:1 with linespoints lw 2 lc rgb "#d62728" title "R_c full", \
       band("wet-42nl-0deg") using ($2-$4):1 with lines dt 2 lc rgb "#1f77b4" notitle, \
       band("wet-42nl-0deg") using ($2+$4):1 with lines dt 2 lc rgb "#1f77b4" notitle, \
       band("wet-42nl-0deg-full") using ($2-$4):1 with lines dt 2 lc rgb "#d62728" notitle, \
       band("wet-42nl-0deg-full") using ($2+$4):1 with lines dt 2 lc rgb "#d62728" notitle
  unset multiplot

  # The checks: the dry band with another seed, at 0.01 Hz, in the 90 degree sector, and in the halves of the window.
  if (fmt eq "png") { set terminal pngcairo size 800,1000 font "sans,11" noenhanced } else { set terminal svg size 800,1000 font "sans,11" noenhanced }
  set output out."/checks-dry-band.".fmt
  set multiplot layout 2,1
  checks = "dry dry-seed2 dry-0.01Hz dry-sector90 dry-first dry-second"
  set xlabel "z [mm]"; set ylabel "R_c [mm]"; set key top right
  plot for [k=1:words(checks)] band(word(checks, k)) using 1:2:3 with yerrorlines lw 2 pt (k+5) lc k title word(checks, k)
  set ylabel "W [mm]"; set key top left
  plot for [k=1:words(checks)] band(word(checks, k)) using 1:4:5 with yerrorlines lw 2 pt (k+5) lc k title word(checks, k)
  unset multiplot
}
