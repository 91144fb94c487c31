# Fig. 1 of the paper: side views (x-z) of the last snapshot of each fig1 run, every sphere a
# circle of radius d/2, equal scales on both axes and in every panel, coloured by speed. Only the
# front slice y < depth d (depth = 3 layers) is drawn, back to front (the CSV is sorted by
# decreasing y): the spheres behind it are hidden anyway, and at d = 1/4 all 19200 of them made
# a 38 MB SVG. fig1.csv keeps every particle.
# gnuplot -e 'csv1="fig1.csv"; npanel=3; title1="d = 0.25, N = 19200"; ...;
#             out_png=...; out_svg=...' fig1.gp
# fig1.csv columns: panel, d, l, x, y, z, radius, speed (render/figures.h).
set datafile separator comma
set datafile columnheaders
stats csv1 using 3 nooutput
L = STATS_max                       # the base side (the same in every panel)
stats csv1 using ($6 + $7) nooutput
ztop = STATS_max + 0.5
stats csv1 using ($6 - $7) nooutput
zbot = (STATS_min < 0 ? STATS_min : 0) - 0.2
stats csv1 using 8 nooutput
vmax = STATS_max
depth = 3                           # the drawn slice y < depth d

# Layout in pixels: panels of equal size with x and z at the same scale.
H = 1200.0
top = 100.0; bottom = 70.0; left = 70.0; gap = 40.0; cbspace = 150.0
ph = H - top - bottom
pw = ph * (L + 0.4) / (ztop - zbot)
W = left + npanel * (pw + gap) + cbspace
do for [fmt in "png svg"] {
  reset   # each pass starts from the same state (terminal and output are kept)
  set datafile separator comma
  set datafile columnheaders
  if (fmt eq "png") {
    set terminal pngcairo size W, H font "Sans,13" enhanced
    set output out_png
  } else {
    set terminal svg size W, H font "Sans,13" enhanced dynamic
    set output out_svg
  }
  set multiplot title sprintf("Fig. 1: side views x-z of the front slice y < %g d (spheres to scale, colour = speed)", depth)
  set palette defined (0 "#000040", 0.25 "#2050C0", 0.5 "#20A0A0", 0.75 "#F0C020", 1 "#D02000")
  set logscale cb
  set cbrange [vmax / 50:vmax]
  set cblabel "|v| [(g d_1)^{1/2}]"
  set format cb "%g"
  set xrange [-0.2:L + 0.2]
  set yrange [zbot:ztop]
  set size ratio -1
  set xlabel "x [d_1]"
  set style fill solid 1.0 noborder
  do for [i = 1:npanel] {
    x0 = left + (i - 1) * (pw + gap)
    set lmargin at screen x0 / W
    set rmargin at screen (x0 + pw) / W
    set tmargin at screen 1 - top / H
    set bmargin at screen bottom / H
    if (i == 1) { set ylabel "z [d_1]"; set format y "%g" } else { unset ylabel; set format y "" }
    if (i == npanel) {
      set colorbox user origin screen (x0 + pw + 30) / W, screen bottom / H size screen 25 / W, screen ph / H
    } else {
      unset colorbox
    }
    set title value(sprintf("title%d", i))
    plot csv1 using (($1 == i && $5 < depth * $2) ? $4 : NaN):6:7:($8 > vmax / 50 ? $8 : vmax / 50) with circles lc palette notitle, \
         0 with lines dt 2 lc rgb "#808080" notitle
  }
  unset multiplot
  set output
}
