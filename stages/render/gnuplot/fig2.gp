# Fig. 2 of the paper: time-averaged profiles <phi(z)>_t and <T*(z)>_t for every d, one row per
# family (left phi, right T*), bands of one standard error. One key per row, for both panels,
# outside the T* panel to its right: inside a panel it would cover data (the dense bed fills the
# top of the phi panels).
# The continuum solutions of each family's smallest d (csv2, fig2_continuum.csv: family, d, mode
# (0: floor temperature from the simulation, 1: vibrating-wall input), z, phi, T) are drawn black
# (dashed: mode 0, dotted: mode 1) when present.
# gnuplot -e 'csv1="fig2.csv"; csv2="fig2_continuum.csv"; nfam=2; fam1="dissipative"; ds1="2 1 0.5"; ...;
#             out_png="fig2.png"; out_svg="fig2.svg"' fig2.gp
# fig2.csv columns: family, d, z, phi, phi_err, T, T_err (render/figures.h).
set datafile separator comma
set datafile columnheaders
colors = "#0072B2 #D55E00 #009E73 #CC79A7 #E69F00 #56B4E9 #000000 #F0E442"
phimin = 0.01   # T* is drawn only where phi > phimin (above the bed it is noisy or undefined)
is(k, i) = ($1 == k - 1 && abs($2 - real(word(value(sprintf("ds%d", k)), i))) <= 1e-9 * $2)
hascont = exists("csv2")
if (!hascont) csv2 = csv1   # no continuum file: the continuum series below have no points
cont(k, m) = (hascont && $1 == k - 1 && $3 == m)
# (a mode without rows is skipped by gnuplot with a warning: the simulations' curves remain)
mtitle(m) = m == 0 ? "continuum (floor T)" : "continuum (wall input)"

# the height of each family's column (highest slab with phi > phimin), for the z axis
array zmax[nfam]
do for [k = 1:nfam] {
  stats csv1 using (($1 == k - 1 && $4 > phimin) ? $3 : NaN) nooutput
  zmax[k] = STATS_max
}

do for [fmt in "png svg"] {
  reset   # each pass starts from the same state (terminal and output are kept)
  set datafile separator comma
  set datafile columnheaders
  if (fmt eq "png") {
    set terminal pngcairo size 1600, 560 * nfam font "Sans,13" enhanced
    set output out_png
  } else {
    set terminal svg size 1600, 560 * nfam font "Sans,13" enhanced dynamic
    set output out_svg
  }
  set multiplot layout nfam, 2 title "Fig. 2: time-averaged profiles (bands: one standard error)"
  set style fill transparent solid 0.25 noborder
  set grid
  do for [k = 1:nfam] {
    ds = value(sprintf("ds%d", k))
    dl = value(sprintf("dl%d", k))
    fam = value(sprintf("fam%d", k))
    set xrange [0:zmax[k] * 1.03]
    set xlabel "z [d_1]"
    set ylabel "<{/Symbol f}(z)>_t"
    set title sprintf("%s: packing fraction", fam)
    set yrange [0:*]
    unset key   # the row's key stands beside the T* panel
    plot for [i = 1:words(ds)] csv1 using (is(k, i) ? $3 : NaN):($4 - $5):($4 + $5) \
           with filledcurves lc rgb word(colors, i) notitle, \
         for [i = 1:words(ds)] csv1 using (is(k, i) ? $3 : NaN):4 \
           with lines lw 2 lc rgb word(colors, i) title sprintf("d = %s", word(dl, i)), \
         csv2 using (cont(k, 0) ? $4 : NaN):5 with lines lw 2 dt 2 lc rgb "black" title mtitle(0), \
         csv2 using (cont(k, 1) ? $4 : NaN):5 with lines lw 2 dt 3 lc rgb "black" title mtitle(1)
    set ylabel "<T*(z)>_t [g d_1]"
    set title sprintf("%s: velocity fluctuations", fam)
    set key outside right top vertical box font ",11" samplen 2 title "both panels" noenhanced
    plot for [i = 1:words(ds)] csv1 using ((is(k, i) && $4 > phimin) ? $3 : NaN):($6 - $7):($6 + $7) \
           with filledcurves lc rgb word(colors, i) notitle, \
         for [i = 1:words(ds)] csv1 using ((is(k, i) && $4 > phimin) ? $3 : NaN):6 \
           with lines lw 2 lc rgb word(colors, i) title sprintf("d = %s", word(dl, i)), \
         csv2 using ((cont(k, 0) && $5 > phimin) ? $4 : NaN):6 with lines lw 2 dt 2 lc rgb "black" \
           title mtitle(0), \
         csv2 using ((cont(k, 1) && $5 > phimin) ? $4 : NaN):6 with lines lw 2 dt 3 lc rgb "black" \
           title mtitle(1)
  }
  unset multiplot
  set output
}
