# Beyond the paper: the seed-averaged power spectral density of z_cm per d (one panel per
# family) and the quality factor Q = omega_0 / gamma of the oscillator model against d.
# gnuplot -e 'csv1="fig5_spectra.csv"; csv2="fig5_q.csv"; nfam=2; fam1=...; ds1=...;
#             out_png=...; out_svg=...' fig5.gp
# fig5_spectra.csv: family, d, omega, psd, psd_err; fig5_q.csv: family, d, Q, Q_err, omega_0, ...
set datafile separator comma
set datafile columnheaders
colors = "#0072B2 #D55E00 #009E73 #CC79A7 #E69F00 #56B4E9 #000000 #F0E442"
famcolors = "#1F4E9C #C0392B #2CA02C #9467BD"
famtypes = "7 5 9 11"
fam(k) = value(sprintf("fam%d", k))
is(k, i) = ($1 == k - 1 && abs($2 - real(word(value(sprintf("ds%d", k)), i))) <= 1e-9 * $2)
stats csv2 using 5 nooutput
wmax = 4 * STATS_max   # the spectra are drawn up to four times the largest omega_0
do for [fmt in "png svg"] {
  reset   # each pass starts from the same state (terminal and output are kept)
  set datafile separator comma
  set datafile columnheaders
  if (fmt eq "png") {
    set terminal pngcairo size 600 * (nfam + 1), 560 font "Sans,13" enhanced
    set output out_png
  } else {
    set terminal svg size 600 * (nfam + 1), 560 font "Sans,13" enhanced dynamic
    set output out_svg
  }
  set multiplot layout 1, nfam + 1 title "Beyond the paper: z_{cm} spectra and LFO peak quality"
  set grid
  set key top right box opaque
  do for [k = 1:nfam] {
    ds = value(sprintf("ds%d", k))
    dl = value(sprintf("dl%d", k))
    set title sprintf("%s: PSD of z_{cm}", fam(k))
    set xrange [0:wmax]
    set xlabel "{/Symbol w} [(g/d_1)^{1/2}]"
    set logscale y
    set format y "10^{%T}"
    set ylabel "PSD [d_1^2 (d_1/g)^{1/2}]"
    plot for [i = 1:words(ds)] csv1 using (is(k, i) ? $3 : NaN):($4 > 0 ? $4 : NaN) \
         with lines lw 2 lc rgb word(colors, i) title sprintf("d = %s", word(dl, i))
  }
  unset logscale y
  set format y "%g"
  set xrange [*:*]
  set logscale x 2
  set format x "%g"
  set yrange [0:*]
  set offsets graph 0.05, graph 0.05, graph 0.1, 0
  set xlabel "d [d_1]"
  set ylabel "Q = {/Symbol w}_0 / {/Symbol g} (oscillator model)"
  set title "peak quality (error bars: one standard error)"
  set key below horizontal
  plot for [k = 1:nfam] csv2 using ($1 == k - 1 ? $2 : NaN):3:4 with yerrorlines lw 2 \
       pt real(word(famtypes, k)) ps 1.4 lc rgb word(famcolors, k) title fam(k)
  unset multiplot
  set output
}
