# Beyond the paper: convergence of the profiles. Relative L2 distance of each d's <phi(z)> and
# <T*(z)> from the smallest d's, noise floor removed, against d (log-log), every family; dashed:
# the noise floor (the distance the profiles' own errors give). Error bars: one standard error.
# gnuplot -e 'csv1="fig6.csv"; nfam=2; fam1=...; out_png=...; out_svg=...' fig6.gp
# fig6.csv columns: family, d, d_ref, dist_phi_L2, err, dist_phi_L2_raw, dist_phi_max,
#                   noise_phi_L2, dist_T_L2, err, dist_T_L2_raw, dist_T_max, noise_T_L2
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
    set terminal pngcairo size 1400, 600 font "Sans,13" enhanced
    set output out_png
  } else {
    set terminal svg size 1400, 600 font "Sans,13" enhanced dynamic
    set output out_svg
  }
  set multiplot layout 1, 2 title "Beyond the paper: distance of each profile from the smallest d's"
  set logscale xy 2
  set logscale y 10
  set format x "%g"
  set format y "%g"
  set offsets graph 0.08, graph 0.08, 0, 0
  set xlabel "d [d_1]"
  set grid
  set key below horizontal
  set ylabel "||{/Symbol f}_d - {/Symbol f}_{ref}||_2 / ||{/Symbol f}_{ref}||_2"
  set title "(a) packing fraction; dashed: noise floor"
  plot for [k = 1:nfam] csv1 using ($1 == k - 1 ? $2 : NaN):8 with lines dt 2 lw 1.5 \
         lc rgb word(famcolors, k) notitle, \
       for [k = 1:nfam] csv1 using ($1 == k - 1 && $4 > 0 ? $2 : NaN):4:5 with yerrorlines lw 2 \
         pt real(word(famtypes, k)) ps 1.4 lc rgb word(famcolors, k) title fam(k)
  set ylabel "||T*_d - T*_{ref}||_2 / ||T*_{ref}||_2"
  set title "(b) velocity fluctuations (where {/Symbol f} >= 0.01); dashed: noise floor"
  plot for [k = 1:nfam] csv1 using ($1 == k - 1 ? $2 : NaN):13 with lines dt 2 lw 1.5 \
         lc rgb word(famcolors, k) notitle, \
       for [k = 1:nfam] csv1 using ($1 == k - 1 && $9 > 0 ? $2 : NaN):9:10 with yerrorlines lw 2 \
         pt real(word(famtypes, k)) ps 1.4 lc rgb word(famcolors, k) title fam(k)
  unset multiplot
  set output
}
