#!/bin/bash
# Turn the function-object output of a coreBoxFilling run into
#   postProcessing/fill/fillFraction.csv   time, sand in box, fill fraction, cumulative
#                                          sand in/out, sand in domain, conservation
#                                          error, min/max alpha  (one row per time step)
#   postProcessing/fill/ventFlows.csv      time, air and sand volume flux out of each vent [m^3/s]
#   postProcessing/fill/ventPressures.csv  time, p beside each vent, in the nozzle and the blow head [Pa]
#   postProcessing/fill/summary.txt        time to fill, final fill, losses, checks
#   postProcessing/fill/fillFraction.png, ventPressures.png   (gnuplot, if installed)
# Usage: scripts/postProcessFill.sh [caseDir]   (default: the case this script is in)
set -e
case=${1:-${0%/*}/..}
cd "$case" || exit 1
[ -n "$fillThreshold" ] || . ./caseParameters
pp=postProcessing
out=$pp/fill
mkdir -p $out

# all start-time folders of one function object, in time order (restarts append)
series() { ls -d $pp/$1/*/ 2>/dev/null | sort -t/ -k3 -g | sed "s|\$|$2|"; }
need() { [ -n "$(series $1 $2)" ] || { echo "postProcessFill: no $pp/$1 output in $PWD" >&2; exit 1; }; }
need sandInBox volFieldValue.dat; need sandTotal volFieldValue.dat
need sandInflow surfaceFieldValue.dat; need alphaBounds fieldMinMax.dat
. system/geometrySummary

rule=$(sed -n 's|^ *#include *"flowRules/\([^"]*\)".*|\1|p' constant/transportProperties)
ventFiles=""
for k in $(seq 1 $nVents); do need vent${k}Flow surfaceFieldValue.dat; ventFiles="$ventFiles $(series vent${k}Flow surfaceFieldValue.dat)"; done

# sand in the domain at t = 0: the nozzle is filled for a pressure shot (Allrun: setFields)
V0=0
[ "$inletType" = pressure ] && V0=$shotVolume

# Tag every line with its source so one awk pass can join the series on time.
{
    for f in $(series sandInBox volFieldValue.dat); do sed 's/^/box /' $f; done
    for f in $(series sandTotal volFieldValue.dat); do sed 's/^/tot /' $f; done
    for f in $(series sandInflow surfaceFieldValue.dat); do sed 's/^/in /' $f; done
    for f in $(series alphaBounds fieldMinMax.dat); do sed 's/^/ab /' $f; done
    for k in $(seq 1 $nVents); do
        for f in $(series vent${k}Flow surfaceFieldValue.dat); do sed "s/^/v$k /" $f; done
    done
} | awk -v nv=$nVents -v V0=$V0 -v thr=$fillThreshold -v rule="$rule" -v csv=$out/fillFraction.csv \
        -v vcsv=$out/ventFlows.csv -v sum=$out/summary.txt '
$2 == "#" && $3 == "Volume" && $1 == "box" { Vbox = $5 + 0; next }
$2 ~ /^#/ { next }
{
    t = $2
    if ($1 == "box") { if (!(t in box)) { nt++; T[nt] = t; tv[nt] = t + 0 } box[t] = $3 }
    else if ($1 == "tot") tot[t] = $3
    else if ($1 == "in")  inflow[t] = -$3          # into the domain: negative flux
    else if ($1 == "ab")  { amin[t] = $3; amax[t] = $4 }
    else { k = substr($1, 2) + 0; vout[k, t] = $3; vphi[k, t] = $4 }
}
function abs(x) { return x < 0 ? -x : x }
END {
    if (Vbox <= 0) { print "postProcessFill: box volume not found" > "/dev/stderr"; exit 1 }
    # the shot: sand in the domain at t = 0 (reservoir and nozzle of a pressure shot)
    # plus what came in through the inlet; the error is relative to it
    print "time,sandInBox,fillFraction,sandShot,sandOut,sandInDomain,conservationError,alphaMin,alphaMax" > csv
    printf "time" > vcsv
    for (k = 1; k <= nv; k++) printf ",air_vent%d,sand_vent%d", k, k > vcsv
    printf "\n" > vcsv
    Vin = 0; Vout = 0; tp = 0; maxErr = 0; lo = 1e30; hi = -1e30; tFill = -1; last = -1
    for (n = 1; n <= nt; n++) {
        t = T[n]
        if (tv[n] <= last) continue                   # restart overlap
        dt = tv[n] - tp; tp = tv[n]; last = tv[n]
        Vin += inflow[t] * dt
        printf "%.8g", tv[n] > vcsv
        for (k = 1; k <= nv; k++) {
            Vout += vout[k, t] * dt; lost[k] += vout[k, t] * dt; air[k] += (vphi[k, t] - vout[k, t]) * dt
            printf ",%.6e,%.6e", vphi[k, t] - vout[k, t], vout[k, t] > vcsv
        }
        printf "\n" > vcsv
        f = box[t] / Vbox
        shot = V0 + Vin
        err = (shot > 0) ? (shot - Vout - tot[t]) / shot : 0
        if (box[t] > 1e-3 * Vbox && abs(err) > maxErr) maxErr = abs(err)
        if (amin[t] < lo) lo = amin[t]; if (amax[t] > hi) hi = amax[t]
        if (tFill < 0 && f >= thr) tFill = tv[n]
        printf "%.8g,%.8e,%.6f,%.8e,%.8e,%.8e,%.3e,%.6e,%.8f\n", tv[n], box[t], f, shot, Vout, tot[t], err, amin[t], amax[t] > csv
        Qin = inflow[t]
    }
    printf "flow rule                   %s\n", rule > sum
    printf "end time                    %g s  (%d time steps)\n", last, nt > sum
    printf "box volume                  %.6e m^3\n", Vbox > sum
    printf "final fill fraction         %.4f\n", f > sum
    if (tFill >= 0) printf "time to fill                %.4f s  (fill fraction >= %g)\n", tFill, thr > sum
    else            printf "time to fill                not reached (fill fraction < %g at %g s)\n", thr, last > sum
    # only an inflow that would matter over the run (a round-off flux once the shot has stopped gives none)
    if (Qin * last > 1e-6 * Vbox) printf "ideal fill time V_box/Q_in  %.4f s  (Q_in = %.4e m^3/s at the end)\n", Vbox / Qin, Qin > sum
    printf "sand shot (initial %.6e m^3 + through the inlet %.6e m^3) %.6e m^3\n", V0, Vin, shot > sum
    printf "sand out through the vents  %.6e m^3 (%.4f %% of the shot)\n", Vout, (shot > 0 ? 100 * Vout / shot : 0) > sum
    for (k = 1; k <= nv; k++) printf "  vent%d: sand %.4e m^3, air %.4e m^3\n", k, lost[k], air[k] > sum
    printf "conservation |shot - out - sand in domain|/shot: end %.3e, max %.3e\n", err, maxErr > sum
    printf "alpha bounds over the run   min %.6e, max %.10f\n", lo, hi > sum
}'

# pressures beside the vents and at the nozzle inlet (probes, in Pa)
pfiles=$(series ventProbes p)
if [ -n "$pfiles" ]; then
    { printf "time"; for k in $(seq 1 $nVents); do printf ",p_vent%d" $k; done; printf ",p_nozzle,p_blowHead\n"
      cat $pfiles | awk '/^#/ { next } { if ($1 + 0 <= last) next; last = $1 + 0; printf "%s", $1; for (i = 2; i <= NF; i++) printf ",%s", $i; printf "\n" }'
    } > $out/ventPressures.csv
    awk -F, 'NR == 1 { for (i = 2; i <= NF; i++) name[i] = $i; nf = NF; next }
             { for (i = 2; i <= NF; i++) if (NR == 2 || $i > mx[i]) { mx[i] = $i; tm[i] = $1 } }
             END { printf "peak pressure (probes inside the box beside each vent, and in the nozzle):\n";
                   for (i = 2; i <= nf; i++) printf "  %-9s %10.1f Pa at t = %.4f s\n", name[i], mx[i], tm[i] }' \
        $out/ventPressures.csv >> $out/summary.txt
fi

if command -v gnuplot > /dev/null; then
    gnuplot <<PLOT
set terminal pngcairo size 800,500 noenhanced
set datafile separator ","
set output "$out/fillFraction.png"
set title "Core box filling, flow rule $rule"
set xlabel "time [s]"; set ylabel "fill fraction of the box"; set y2label "sand lost through vents / inflow"
set ytics nomirror; set y2tics; set yrange [0:1.05]; set y2range [0:*]; set key right bottom; set grid
plot "$out/fillFraction.csv" every ::1 using 1:3 with lines lw 2 title "fill fraction", \
     "" every ::1 using 1:(\$4 > 0 ? \$5/\$4 : 0) axes x1y2 with lines lw 1 dt 2 title "vent losses (right axis)", \
     $fillThreshold with lines lt 0 title "threshold $fillThreshold"
set output "$out/ventPressures.png"
set title "Pressure beside the vents and in the nozzle, flow rule $rule"
set ylabel "p [Pa]"; unset y2label; unset y2tics; set yrange [*:*]; set key right top
set logscale y; set yrange [0.1:*]
plot for [i=2:$((nVents + 3))] "$out/ventPressures.csv" every ::1 using 1:(column(i) > 0.1 ? column(i) : 0.1) with lines title columnhead(i)
PLOT
fi
cat $out/summary.txt
