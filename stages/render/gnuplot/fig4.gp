# Fig. 4 of the paper: (a) LFO amplitude a_0 = sigma(z_cm) against d, log-log, with the
# one-parameter fits a_0 = C d^(1/2) (gray), the free fits C d^beta over every d (dashed) and
# over the small d of the a_0 ~ d^(1/2) claim (dotted, drawn over those d only); (b) the LFO
# frequency omega_0 of the oscillator model against d with the weighted mean (dashed) and, where
# FIELDS.h5 records them (hastheory=1), the theory's sqrt(g rho_g / m_s) (open circles) and the
# dense-gas spring (open triangles) from the measured phi(z); (c) its
# damping rate gamma, log-log, with the fit C_g d^slope (dashed). Error bars: one standard error.
# gnuplot -e 'csv1="fig4.csv"; nfam=2; fam1=...; out_png=...; out_svg=...' fig4.gp
# fig4.csv columns: family, d, a_0, a_0_err, a_0_fit_half, a_0_fit_beta, omega_0, omega_0_err,
#                   omega_0_mean, omega_0_fit_slope, a_0_fit_small_d, in_small_d_fit, gamma,
#                   gamma_err, gamma_fit, omega_t_sqrt, omega_t_sqrt_err, omega_t_spring,
#                   omega_t_spring_err (a fit or estimate column 0: none, e.g. one diameter)
set datafile separator comma
set datafile columnheaders
famcolors = "#1F4E9C #C0392B #2CA02C #9467BD"
famtypes = "7 5 9 11"
fam(k) = value(sprintf("fam%d", k))
if (!exists("hastheory")) hastheory = 0
do for [fmt in "png svg"] {
  reset   # each pass starts from the same state (terminal and output are kept)
  set datafile separator comma
  set datafile columnheaders
  if (fmt eq "png") {
    set terminal pngcairo size 1800, 600 font "Sans,13" enhanced
    set output out_png
  } else {
    set terminal svg size 1800, 600 font "Sans,13" enhanced dynamic
    set output out_svg
  }
  set multiplot layout 1, 3 title "Fig. 4: low-frequency oscillations (error bars: one standard error)"
  set logscale x 2
  set format x "%g"
  set offsets graph 0.05, graph 0.05, 0, 0
  set xlabel "d [d_1]"
  set grid
  set key below horizontal
  set logscale y
  set format y "%g"
  set ylabel "a_0 = {/Symbol s}(z_{cm}) [d_1]"
  set title "(a) amplitude; gray: C d^{1/2}; C d^{/Symbol b}: dashed all d, dotted small d"
  plot for [k = 1:nfam] csv1 using ($1 == k - 1 && $5 > 0 ? $2 : NaN):5 with lines lw 3 \
         lc rgb "#999999" title (k == 1 ? "C d^{1/2} fits" : ""), \
       for [k = 1:nfam] csv1 using ($1 == k - 1 && $6 > 0 ? $2 : NaN):6 with lines lw 1.5 dt 2 \
         lc rgb word(famcolors, k) notitle, \
       for [k = 1:nfam] csv1 using ($1 == k - 1 && $12 == 1 ? $2 : NaN):11 with lines lw 2.5 \
         dt 3 lc rgb word(famcolors, k) notitle, \
       for [k = 1:nfam] csv1 using ($1 == k - 1 ? $2 : NaN):3:4 with yerrorbars \
         pt real(word(famtypes, k)) ps 1.4 lw 2 lc rgb word(famcolors, k) title fam(k)
  unset logscale y
  set ylabel "{/Symbol w}_0 [(g/d_1)^{1/2}]"
  set title (hastheory ? "(b) frequency; dashed: weighted mean; open: theory from {/Symbol f}(z)" \
                       : "(b) frequency (oscillator model); dashed: weighted mean")
  set yrange [0:*]
  # the theory's series only where FIELDS.h5 has it (a series without points makes gnuplot warn)
  if (hastheory) {
    plot for [k = 1:nfam] csv1 using ($1 == k - 1 ? $2 : NaN):9 with lines lw 1.5 dt 2 \
           lc rgb word(famcolors, k) notitle, \
         for [k = 1:nfam] csv1 using ($1 == k - 1 ? $2 : NaN):7:8 with yerrorlines lw 2 \
           pt real(word(famtypes, k)) ps 1.4 lc rgb word(famcolors, k) title fam(k), \
         for [k = 1:nfam] csv1 using ($1 == k - 1 && $16 > 0 ? $2 : NaN):16:17 with yerrorbars \
           pt 6 ps 1.6 lw 1.5 lc rgb word(famcolors, k) \
           title (k == 1 ? "(g {/Symbol r}_g/m_s)^{1/2}" : ""), \
         for [k = 1:nfam] csv1 using ($1 == k - 1 && $18 > 0 ? $2 : NaN):18:19 with yerrorbars \
           pt 8 ps 1.6 lw 1.5 lc rgb word(famcolors, k) title (k == 1 ? "dense-gas spring" : "")
  } else {
    plot for [k = 1:nfam] csv1 using ($1 == k - 1 ? $2 : NaN):9 with lines lw 1.5 dt 2 \
           lc rgb word(famcolors, k) notitle, \
         for [k = 1:nfam] csv1 using ($1 == k - 1 ? $2 : NaN):7:8 with yerrorlines lw 2 \
           pt real(word(famtypes, k)) ps 1.4 lc rgb word(famcolors, k) title fam(k)
  }
  set yrange [*:*]
  set logscale y
  set ylabel "{/Symbol g} [(g/d_1)^{1/2}]"
  set title "(c) damping rate; dashed: C_{/Symbol g} d^{slope}"
  plot for [k = 1:nfam] csv1 using ($1 == k - 1 && $15 > 0 ? $2 : NaN):15 with lines lw 1.5 \
         dt 2 lc rgb word(famcolors, k) notitle, \
       for [k = 1:nfam] csv1 using ($1 == k - 1 ? $2 : NaN):13:14 with yerrorbars \
         pt real(word(famtypes, k)) ps 1.4 lw 2 lc rgb word(famcolors, k) title fam(k)
  unset multiplot
  set output
}
