# (b) of the beyond report: item (1)'s successive distances D_i of phi(z) and T*(z) and the
# differences |Delta_i| of I_d/d, T*_tot, a_0 / d^(1/2) and omega_0 between neighbouring S_d
# against the pair's geometric-mean d, log-log, with the fitted C d^p (lines) over the pairs in
# the fit (filled symbols; open: unresolved or a d above 1/2). A distance that the noise explains
# entirely (D = 0) cannot be drawn on the log axis.
# gnuplot -e 'gpdir="tools/analysis/beyond_gnuplot"; csv1="successive.csv"; nfam=2;
#             fam1="dissipative"; fam2="quasi-elastic"; np1=...; ...; np6=...;
#             out_png="successive.png"; out_svg="successive.svg"' successive.gp
# successive.csv columns: family, quantity, d_hi, d_lo, d_pair, value, err, resolved, in_fit, fit.
load gpdir . "/common.gp"
titles = "'D_i of {/Symbol f}(z)' 'D_i of T*(z)' '|{/Symbol D}_i| of I_d/d' '|{/Symbol D}_i| of T*_{tot}' '|{/Symbol D}_i| of a_0/d^{1/2}' '|{/Symbol D}_i| of {/Symbol w}_0'"
low(v, e) = (v - e > 0 ? v - e : v / 10)
sel(k, q) = ($1 == k - 1 && $2 == q && $6 > 0)
do for [fmt in "png svg"] {
  reset
  set datafile separator comma
  set datafile columnheaders
  eval term(fmt, 1700, 1000)
  set multiplot layout 2, 3 title "(b) successive distances and differences against d, with the fitted rates C d^p (filled: in the fit)"
  set grid
  set logscale xy
  set format x "%g"
  set xlabel "geometric-mean d of the pair [d_1]"
  set key below horizontal font ",11"
  set offsets graph 0.05, graph 0.05, 0, 0
  do for [q = 0:5] {
    set title word(titles, q + 1)
    if (np(q + 1) == 0) { unset logscale y; eval nodata; set logscale y } else {
      plot for [k = 1:nfam] csv1 using (sel(k, q) && $9 == 1 ? $5 : NaN):6:(low($6, $7)):($6 + $7) \
             with yerrorbars pt real(word(famtypes, k)) ps 1.3 lc rgb word(famcolors, k) \
             title sprintf("%s (in the fit)", fam(k)), \
           for [k = 1:nfam] csv1 using (sel(k, q) && $9 == 0 ? $5 : NaN):6:(low($6, $7)):($6 + $7) \
             with yerrorbars pt real(word(opentypes, k)) ps 1.3 lc rgb word(famcolors, k) \
             title sprintf("%s (not fitted)", fam(k)), \
           for [k = 1:nfam] csv1 using ($1 == k - 1 && $2 == q ? $5 : NaN):10 with lines lw 2 \
             lc rgb word(famcolors, k) title sprintf("%s: C d^p", fam(k))
    }
  }
  unset multiplot
  set output
}
