# (c) of the beyond report: item (2)'s floor-layer ratios R_u, R_c and E per S_d against d,
# log-log, with the weighted fits over d <= 1/2 (lines) whose exponents are tested.
# gnuplot -e 'gpdir="tools/analysis/beyond_gnuplot"; csv1="floor_layer.csv"; nfam=2;
#             fam1="dissipative"; fam2="quasi-elastic"; np1=...; np2=...; np3=...;
#             out_png="floor_layer.png"; out_svg="floor_layer.svg"' floor_layer.gp
# floor_layer.csv columns: family, d, R_u, R_u_err, R_c, R_c_err, E, E_err, R_u_fit, R_c_fit,
# E_fit, z_0, phi_0, T_0.
load gpdir . "/common.gp"
titles = "'R_u = u_b / T*_0^{1/2} (scaling: d^{1/2})' 'R_c = {/Symbol w} {/Symbol t}_c (scaling: d^{1/2})' 'E, the share of the floor per cycle (scaling: d^{3/2})'"
low(v, e) = (v - e > 0 ? v - e : v / 10)
do for [fmt in "png svg"] {
  reset
  set datafile separator comma
  set datafile columnheaders
  eval term(fmt, 1700, 560)
  set multiplot layout 1, 3 title "(c) the floor layer's ratios against d (lines: weighted fits over d <= 1/2)"
  set grid
  set logscale xy
  set format x "%g"
  set xlabel "d [d_1]"
  set key below horizontal font ",11"
  set offsets graph 0.05, graph 0.05, 0, 0
  do for [j = 1:3] {
    set title word(titles, j)
    c = 2 * j + 1
    if (np(j) == 0) { unset logscale y; eval nodata; set logscale y } else {
      plot for [k = 1:nfam] csv1 using ($1 == k - 1 && column(c) > 0 ? $2 : NaN):c:(low(column(c), column(c + 1))):(column(c) + column(c + 1)) \
             with yerrorbars pt real(word(famtypes, k)) ps 1.3 lc rgb word(famcolors, k) title fam(k), \
           for [k = 1:nfam] csv1 using ($1 == k - 1 ? $2 : NaN):(column(8 + j)) with lines lw 2 \
             lc rgb word(famcolors, k) title sprintf("%s: fit", fam(k))
    }
  }
  unset multiplot
  set output
}
