# (e) of the beyond report: item (4), a_0 against N. The S_d of the three bases (one symbol per
# base, one colour per d) with the lines ln a_0 = c_d + alpha ln N of the joint fit (one per d,
# slope alpha), and the l = 5 d family along d (grey, its own fit: no verdict); black crosses mark
# the S_d that left the fit (a column not narrow or convecting).
# gnuplot -e 'gpdir="tools/analysis/beyond_gnuplot"; csv1="a0_N.csv"; csv2="a0_N_lines.csv";
#             base1="l = 5 d"; ...; dv1="1"; dv2="0.5"; dv3="0.25"; np1=...; nline=...;
#             out_png="a0_N.png"; out_svg="a0_N.svg"' a0_N.gp
# a0_N.csv columns: series, d, N, a_0, a_0_err, in_fit, fit; a0_N_lines.csv: line, N, a_0.
load gpdir . "/common.gp"
dcolors = "#1F4E9C #C0392B #2CA02C"
base(b) = value(sprintf("base%d", b))
dv(j) = real(value(sprintf("dv%d", j)))
isd(j) = (abs($2 - dv(j)) <= 1e-9 * dv(j))
low(v, e) = (v - e > 0 ? v - e : v / 10)
do for [fmt in "png svg"] {
  reset
  set datafile separator comma
  set datafile columnheaders
  eval term(fmt, 1100, 800)
  set title "(e) a_0 against N at fixed d (lines: ln a_0 = c_d + {/Symbol a} ln N, one {/Symbol a}) and along the l = 5 d family"
  set grid
  set logscale xy
  set format x "%g"
  set xlabel "N"
  set ylabel "a_0 [d_1]"
  set key below horizontal font ",11" maxrows 4
  set offsets graph 0.05, graph 0.05, 0, 0
  if (np1 == 0) { unset logscale; eval nodata } else {
    plot for [b = 1:3] for [j = 1:3] csv1 using ($1 == b - 1 && isd(j) ? $3 : NaN):4:(low($4, $5)):($4 + $5) \
           with yerrorbars pt real(word(famtypes, b)) ps 1.5 lc rgb word(dcolors, j) \
           title sprintf("%s, d = %s", base(b), value(sprintf("dv%d", j))), \
         csv1 using ($1 == 3 ? $3 : NaN):4:(low($4, $5)):($4 + $5) with yerrorbars pt 13 ps 1.2 \
           lc rgb "#7F7F7F" title "l = 5 d family along d", \
         csv1 using ($1 < 3 && $6 == 0 ? $3 : NaN):4 with points pt 2 ps 3 lw 2 lc rgb "black" \
           title "left the fit (a check failed)", \
         for [j = 1:3] csv2 using ($1 == j - 1 ? $2 : NaN):3 with lines lw 2 lc rgb word(dcolors, j) \
           title sprintf("fit, d = %s", value(sprintf("dv%d", j))), \
         csv2 using ($1 == 3 ? $2 : NaN):3 with lines lw 2 dt 2 lc rgb "#7F7F7F" title "fit along the family"
  }
  set output
}
