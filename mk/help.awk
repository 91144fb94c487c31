# `make help`: the targets and variables of the makefiles given, in their order. A rule line
# "target [target ...]: [prerequisites] ## text" gives a target's line (the text may begin with the
# variables it reads in brackets); a line "## VAR=value text" alone gives a variable's line.
/^[A-Za-z][A-Za-z0-9_.-]*( [A-Za-z][A-Za-z0-9_.-]*)*:.*## / {
  name = $0; sub(/:.*/, "", name)
  text = $0; sub(/^[^#]*## /, "", text)
  if (!(name in seen)) { seen[name] = 1; order[++nt] = name; doc[name] = text }
  next
}
/^## [A-Z_]+=/ { v = substr($0, 4); t = v; sub(/ .*/, "", v); sub(/^[^ ]* +/, "", t); vars[++nv] = sprintf("  %-20s %s", v, t) }
END {
  print "make <target> [VARIABLE=value ...]; the default target is help. Targets:"
  for (i = 1; i <= nt; i++) printf "  %-20s %s\n", order[i], doc[order[i]]
  print "Variables (make <target> VARIABLE=value):"
  for (i = 1; i <= nv; i++) print vars[i]
}
