# (d) of the beyond report: item (3), the floor test. The successive distances of phi(z) and
# T*(z) of the dissipative family with the vibrating floor and with the thermal floor against the
# pair's geometric-mean d, log-log, with the rates fitted over the pairs both families resolve
# (filled: in the fit). A distance the noise explains entirely (D = 0) cannot be drawn.
# gnuplot -e 'gpdir="tools/analysis/beyond_gnuplot"; csv1="floor_test.csv"; fam1="vibrated floor";
#             fam2="thermal floor"; np1=...; np2=...; out_png="floor_test.png";
#             out_svg="floor_test.svg"' floor_test.gp
# floor_test.csv columns: family, field, d_hi, d_lo, d_pair, D, D_err, in_fit, fit.
load gpdir . "/common.gp"
titles = "'D_i of {/Symbol f}(z)' 'D_i of T*(z)'"
low(v, e) = (v - e > 0 ? v - e : v / 10)
sel(k, f) = ($1 == k - 1 && $2 == f && $6 > 0)
do for [fmt in "png svg"] {
  reset
  set datafile separator comma
  set datafile columnheaders
  eval term(fmt, 1400, 600)
  set multiplot layout 1, 2 title "(d) the floor test: successive distances with and without the floor's time scale"
  set grid
  set logscale xy
  set format x "%g"
  set xlabel "geometric-mean d of the pair [d_1]"
  set key below horizontal font ",11"
  set offsets graph 0.05, graph 0.05, 0, 0
  do for [f = 0:1] {
    set title word(titles, f + 1)
    if (np(f + 1) == 0) { unset logscale y; eval nodata; set logscale y } else {
      plot for [k = 1:2] csv1 using (sel(k, f) && $8 == 1 ? $5 : NaN):6:(low($6, $7)):($6 + $7) \
             with yerrorbars pt real(word(famtypes, k)) ps 1.3 lc rgb word(famcolors, k) \
             title sprintf("%s (in the fit)", fam(k)), \
           for [k = 1:2] csv1 using (sel(k, f) && $8 == 0 ? $5 : NaN):6:(low($6, $7)):($6 + $7) \
             with yerrorbars pt real(word(opentypes, k)) ps 1.3 lc rgb word(famcolors, k) \
             title sprintf("%s (not fitted)", fam(k)), \
           for [k = 1:2] csv1 using ($1 == k - 1 && $2 == f ? $5 : NaN):9 with lines lw 2 \
             lc rgb word(famcolors, k) title sprintf("%s: C d^p", fam(k))
    }
  }
  unset multiplot
  set output
}
