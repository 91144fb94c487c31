#!/usr/bin/env bash
# make clean-results: removes the results folder (or one study's folder in it), after naming
# each study it removes with its size. Exit 2, removing nothing, when the study named is not a
# name or has no folder there.
#   mk/clean_results.sh RESULTS_DIR [STUDY]
set -euo pipefail
root=$1
study=${2:-}
studies() { find "$root" -mindepth 1 -maxdepth 1 -printf '%f\n' 2> /dev/null | sort | tr '\n' ' '; }
if [ -n "$study" ]; then
  if ! [[ "$study" =~ ^[A-Za-z0-9_][A-Za-z0-9_.-]*$ ]]; then
    echo "make clean-results: STUDY=$study: not a study name (letters, digits, _ . -)" >&2
    exit 2
  fi
  if [ ! -e "$root/$study" ]; then
    echo "make clean-results: STUDY=$study: there is no $root/$study to remove; in $root/: $(studies)" >&2
    exit 2
  fi
  targets=("$root/$study")
elif [ -d "$root" ]; then
  targets=("$root")
else
  echo "make clean-results: there is no $root/: nothing to remove"
  exit 0
fi
echo "make clean-results: removing ${targets[0]}/ ($(du -sh "${targets[0]}" | cut -f1))$([ -n "$study" ] || echo :)"
if [ -z "$study" ]; then
  for d in "$root"/*/ "$root"/.[!.]*/; do
    [ -d "$d" ] && printf '  %-8s %s\n' "$(du -sh "$d" | cut -f1)" "${d%/}"
  done
fi
rm -rf "${targets[@]}"
echo "make clean-results: removed ${targets[0]}/"
