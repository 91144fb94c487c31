#!/usr/bin/env bash
# make bench: single-thread collisions and events per second of `simulate`, measured here, beside
# a baseline build of it and a peer code, in interleaved repeated rounds with paired ratios.
#   [ROUNDS=3] [BASELINE=<rev>] [PEER_EDMD=<dir>] tests/bench/run_bench.sh BIN_DIR OUT.md
# (make bench passes ROUNDS, BASELINE and PEER_EDMD through.)
#   ROUNDS     rounds (default 3). A round runs every program on a case one after another, in the
#              opposite order in the next round; each ratio ours/other is from one such pair.
#   BASELINE   a git revision of this repository: its simulate is built (a git worktree in a
#              temporary folder; cmake Release, -DBUILD_TESTS=OFF, target simulate only) into
#              build-baseline/<commit>/ (ignored by git; reused when already built) and run beside
#              BIN_DIR/simulate on every case.
#   PEER_EDMD  an EDMD checkout (F. Smallenburg, github.com/FSmallenburg/EDMD; never built or
#              copied here) with its cell-list and neighbour-list programs compiled in place as
#              PEER_EDMD/Cell/md and PEER_EDMD/Single/md, e.g. `cd Cell && gcc -O3 mdCell.c -o md
#              -lm`, likewise Single (and Multi: PEER_EDMD/Multi/md runs too when it exists). They
#              run on the box cases from an init.sph written into a temporary folder, each as
#              compiled (Single's source turns its thermostat on; Cell and Multi stop at t = 10).
# Cases: elastic box (N = 10976, FCC start, kT = m = d = 1) at phi = 0.30 and 0.45 with Z +- Z_err
# of every run; Leidenfrost S_1/8 and S_1/16 of both families (params/reference), timed over
# short windows from near-steady profiles made first by untimed runs; then the cost per event
# against N. Details in tests/bench/bench.py. Numbers vary with the machine's load.
set -euo pipefail
die() { echo "run_bench.sh: $*" >&2; exit 2; }
[ $# -eq 2 ] || die "usage: [ROUNDS=3] [BASELINE=<rev>] [PEER_EDMD=<dir>] $0 BIN_DIR OUT.md"
bin=$1
out=$2
[ -f params/bench/box_phi030.json ] || die "run from the repository root (as make bench does)"
rounds=${ROUNDS:-3}
baseline=${BASELINE:-}
peer=${PEER_EDMD:-}
[[ $rounds =~ ^[1-9][0-9]*$ ]] || die "ROUNDS must be a positive integer (got '$rounds')"
for b in simulate scale coarsegrain; do
  [ -x "$bin/$b" ] || die "no executable $bin/$b (make build first)"
done
if [ -n "$peer" ]; then
  [ -d "$peer" ] || die "PEER_EDMD=$peer is not a folder"
  for p in Cell Single; do
    [ -x "$peer/$p/md" ] || die "PEER_EDMD=$peer has no executable $p/md: build EDMD's $p program" \
      "there (cd $peer/$p && gcc -O3 md$p.c -o md -lm)"
  done
fi
# The command as run, for the report.
cmd="$0 $bin $out"
# The peer checkout lies outside the repository: the report names it, not its path.
[ -n "${PEER_EDMD:-}" ] && cmd="PEER_EDMD=<EDMD checkout> $cmd"
[ -n "${BASELINE:-}" ] && cmd="BASELINE=$BASELINE $cmd"
cmd="ROUNDS=$rounds $cmd"

args=(--bin "$bin" --out "$out" --rounds "$rounds" --command "$cmd")
[ -n "$peer" ] && args+=(--peer-edmd "$peer")
if [ -n "$baseline" ]; then
  sha=$(git rev-parse --verify --quiet "$baseline^{commit}") ||
    die "BASELINE=$baseline is not a revision of this git repository"
  bdir=build-baseline/$sha
  if [ ! -x "$bdir/bin/simulate" ]; then
    echo "run_bench.sh: building simulate at $baseline ($sha) in $bdir" >&2
    tmp=$(mktemp -d)
    trap 'git worktree remove --force "$tmp/src" > /dev/null 2>&1 || true; rm -rf "$tmp"; git worktree prune' EXIT
    git worktree add --detach --quiet "$tmp/src" "$sha"
    rm -rf "$bdir"
    mkdir -p "$bdir"
    cmake -S "$tmp/src" -B "$bdir" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTS=OFF > "$bdir/cmake.log" 2>&1 ||
      { cat "$bdir/cmake.log" >&2; rm -rf "$bdir"; die "cmake of BASELINE=$baseline failed"; }
    cmake --build "$bdir" --target simulate -j2 > "$bdir/build.log" 2>&1 ||
      { tail -30 "$bdir/build.log" >&2; rm -rf "$bdir"; die "build of simulate at BASELINE=$baseline failed"; }
    [ -x "$bdir/bin/simulate" ] || { rm -rf "$bdir"; die "BASELINE=$baseline built no bin/simulate"; }
    git worktree remove --force "$tmp/src"
    rm -rf "$tmp"
    trap - EXIT
  fi
  args+=(--baseline "$bdir/bin/simulate" --baseline-rev "$baseline ($sha)")
fi
exec /usr/bin/python3 "$(dirname "$0")/bench.py" "${args[@]}"
