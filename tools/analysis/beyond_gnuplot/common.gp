# What the figures of tools/analysis/beyond.py share (loaded by each script): the colours and
# point types of the series, the terminal of each pass, and a panel that says it has no data
# (gnuplot refuses a plot whose every point is undefined). beyond.py passes gpdir, this folder.
famcolors = "#1F4E9C #C0392B #2CA02C #9467BD"
famtypes = "7 5 9 11"
opentypes = "6 4 8 10"
fam(k) = value(sprintf("fam%d", k))
np(i) = value(sprintf("np%d", i))
# the terminal and output of one pass (fmt png or svg): eval term(fmt, width, height)
term(fmt, w, h) = (fmt eq "png") \
  ? sprintf("set terminal pngcairo size %d, %d font 'Sans,13' enhanced; set output out_png", w, h) \
  : sprintf("set terminal svg size %d, %d font 'Sans,13' enhanced dynamic; set output out_svg", w, h)
nodata = "set label 99 'no data' at graph 0.5, graph 0.5 center; plot [1:2][0:1] 1/0 notitle; unset label 99"
