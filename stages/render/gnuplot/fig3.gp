# Fig. 3 of the paper: (a) I_d/d, (b) T*_tot, (c) I_d/(d T*_tot) against d, every family, with
# error bars of one standard error.
# gnuplot -e 'csv1="fig3.csv"; nfam=2; fam1="dissipative"; ...; out_png=...; out_svg=...' fig3.gp
# fig3.csv columns: family, d, N_per_area, I_d_over_d, err, T_tot, err, I_d_over_dT, err, ...
set datafile separator comma
set datafile columnheaders
famcolors = "#1F4E9C #C0392B #2CA02C #9467BD"
famtypes = "7 5 9 11"
fam(k) = value(sprintf("fam%d", k))
do for [fmt in "png svg"] {
  reset   # each pass starts from the same state (terminal and output are kept)
  set datafile separator comma
  set datafile columnheaders
  if (fmt eq "png") {
    set terminal pngcairo size 1600, 520 font "Sans,13" enhanced
    set output out_png
  } else {
    set terminal svg size 1600, 520 font "Sans,13" enhanced dynamic
    set output out_svg
  }
  set multiplot layout 1, 3 title "Fig. 3: dissipation and temperature against particle size (error bars: one standard error)"
  set logscale x 2
  set format x "%g"
  set xrange [*:*]
  set offsets graph 0.05, graph 0.05, graph 0.08, 0
  set xlabel "d [d_1]"
  set grid
  set key below horizontal
  set ylabel "I_d / d [m_1 g^{3/2} d_1^{-3/2}]"
  set title "(a) dissipation rate per area / d"
  plot for [k = 1:nfam] csv1 using ($1 == k - 1 ? $2 : NaN):4:5 with yerrorlines lw 2 \
       pt real(word(famtypes, k)) ps 1.3 lc rgb word(famcolors, k) title fam(k)
  set ylabel "T*_{tot} [g d_1]"
  set title "(b) total velocity fluctuations"
  plot for [k = 1:nfam] csv1 using ($1 == k - 1 ? $2 : NaN):6:7 with yerrorlines lw 2 \
       pt real(word(famtypes, k)) ps 1.3 lc rgb word(famcolors, k) title fam(k)
  set ylabel "I_d / (d T*_{tot}) [m_1 g^{1/2} d_1^{-5/2}]"
  set title "(c) ratio"
  plot for [k = 1:nfam] csv1 using ($1 == k - 1 ? $2 : NaN):8:9 with yerrorlines lw 2 \
       pt real(word(famtypes, k)) ps 1.3 lc rgb word(famcolors, k) title fam(k)
  unset multiplot
  set output
}
