# (a) of the beyond report: the limit profiles phi_0(z) and T*_0(z) of item (1) beside the
# smallest S_d's profiles, per family (thin: the smallest d; thick: the limit, band: one standard
# error of the limit).
# gnuplot -e 'gpdir="tools/analysis/beyond_gnuplot"; csv1="limits.csv"; nfam=2; fam1="dissipative"; dmin1="0.03125"; ...; np1=...; np2=...;
#             out_png="limits.png"; out_svg="limits.svg"' limits.gp
# limits.csv columns: family, d, z, phi, phi_err, phi_0, phi_0_err, T, T_err, T_0, T_0_err.
load gpdir . "/common.gp"
set datafile separator comma
set datafile columnheaders
zmax = 1
if (np2 > 0) {
  stats csv1 using ($8 == $8 ? $3 : NaN) nooutput
  zmax = STATS_max
}
do for [fmt in "png svg"] {
  reset
  set datafile separator comma
  set datafile columnheaders
  eval term(fmt, 1600, 560)
  set multiplot layout 1, 2 title "(a) the d -> 0 limit of the profiles beside the smallest S_d (band: one standard error of the limit)"
  set grid
  set key below horizontal
  set style fill transparent solid 0.25 noborder
  set xlabel "z [d_1]"
  set xrange [0:zmax * 1.03]
  set ylabel "{/Symbol f}(z)"
  set title "packing fraction"
  if (np1 == 0) { eval nodata } else {
    plot for [k = 1:nfam] csv1 using ($1 == k - 1 ? $3 : NaN):($6 - $7):($6 + $7) with filledcurves \
           lc rgb word(famcolors, k) notitle, \
         for [k = 1:nfam] csv1 using ($1 == k - 1 ? $3 : NaN):4 with lines lw 1 dt 2 \
           lc rgb word(famcolors, k) title sprintf("%s, d = %s", fam(k), value(sprintf("dmin%d", k))), \
         for [k = 1:nfam] csv1 using ($1 == k - 1 ? $3 : NaN):6 with lines lw 3 \
           lc rgb word(famcolors, k) title sprintf("%s, limit", fam(k))
  }
  set ylabel "T*(z) [g d_1]"
  set title "velocity fluctuations (where phi >= 0.01)"
  if (np2 == 0) { eval nodata } else {
    plot for [k = 1:nfam] csv1 using ($1 == k - 1 ? $3 : NaN):($10 - $11):($10 + $11) with filledcurves \
           lc rgb word(famcolors, k) notitle, \
         for [k = 1:nfam] csv1 using ($1 == k - 1 ? $3 : NaN):8 with lines lw 1 dt 2 \
           lc rgb word(famcolors, k) title sprintf("%s, d = %s", fam(k), value(sprintf("dmin%d", k))), \
         for [k = 1:nfam] csv1 using ($1 == k - 1 ? $3 : NaN):10 with lines lw 3 \
           lc rgb word(famcolors, k) title sprintf("%s, limit", fam(k))
  }
  unset multiplot
  set output
}
