#!/usr/bin/env bash
# FORCE=1 passes --force to scale, and makes scale run even when the manifests are up to date;
# without it, a RUN.json edited by hand is not overwritten. In a scratch tree (tree.sh), scale
# behind a script that logs its arguments:
#   1. make scale: scale once per family, no --force; again: scale does not run;
#   2. make scale FORCE=1 with the manifests up to date: scale runs, once per family (make's
#      restart after the manifests changed does not run it again), with --force;
#   3. make -n scale FORCE=1: scale not forced (no run, the manifests being up to date);
#   4. scale refusing (exit 2, a stand-in): make exits 2, names FORCE=1, keeps the manifest;
#   5. with a scale that has --force (scale --help says so): a RUN.json edited by hand (r) and
#      the study touched: make scale exits 2, names FORCE=1, the edit is kept; make scale FORCE=1
#      overwrites it with scale's value. (Skipped, and said so, while scale has no --force: the
#      logging script then drops --force before it runs scale.)
# usage: force.sh BIN_DIR SOURCE_DIR
set -euo pipefail
TEST_NAME=make_force
source "$(dirname "$0")/tree.sh"
make_tree "$1" "$2"

has_force=0
"$BIN/scale" --help 2>&1 | grep -q -- '--force' && has_force=1
cat > build/bin/scale <<EOF
#!/usr/bin/env bash
echo "scale \$*" >> "$W/scale.calls"
args=()
for a in "\$@"; do [ "\$a" = --force ] && [ $has_force = 0 ] || args+=("\$a"); done
exec "$BIN/scale" "\${args[@]}"
EOF
chmod +x build/bin/scale
calls() { if [ -e scale.calls ]; then cat scale.calls; fi; }

# ---- 1. without FORCE
mk STUDY=tiny scale > /dev/null || fail "1. make scale: $(cat make.out)"
[ "$(calls | wc -l)" -eq 1 ] || fail "1. scale calls: $(calls)"
calls | grep -q -- --force && fail "1. --force without FORCE: $(calls)"
rm -f scale.calls
mk STUDY=tiny scale > /dev/null || fail "1. make scale again: $(cat make.out)"
[ -z "$(calls)" ] || fail "1. up to date, scale ran: $(calls)"
echo "$TEST_NAME: 1. make scale: scale once, then not again"

# ---- 2. FORCE=1
mk STUDY=tiny FORCE=1 scale > /dev/null || fail "2. make scale FORCE=1: $(cat make.out)"
[ "$(calls | wc -l)" -eq 1 ] || fail "2. scale calls: $(calls)"
calls | grep -q -- ' --force' || fail "2. FORCE=1 without --force: $(calls)"
echo "$TEST_NAME: 2. make scale FORCE=1: $(calls)"

# ---- 3. -n
rm -f scale.calls
mk -n STUDY=tiny FORCE=1 scale > /dev/null || fail "3. make -n scale FORCE=1: $(cat make.out)"
[ -z "$(calls)" ] || fail "3. scale forced under make -n: $(calls)"
echo "$TEST_NAME: 3. make -n scale FORCE=1: scale not run"

# ---- 4. scale refuses (exit 2): make exits 2, says how to force it, keeps the manifest
cp build/bin/scale scale.logging
printf '#!/bin/sh\necho "scale: RUN.json differs from the one scale wrote" >&2\nexit 2\n' > build/bin/scale
touch params/study/tiny.json
manifest=$(md5sum < "$R/dissipative/runs.mk")
rc=0
mk STUDY=tiny scale > /dev/null || rc=$?
[ $rc -eq 2 ] || fail "4. scale exit 2: make exit $rc: $(cat make.out)"
grep -q '^make: scale refused (above); a RUN.json edited by hand is overwritten with FORCE=1' make.out ||
  fail "4. no hint of FORCE=1: $(cat make.out)"
[ "$(md5sum < "$R/dissipative/runs.mk")" = "$manifest" ] || fail "4. the manifest changed"
mv -f scale.logging build/bin/scale
echo "$TEST_NAME: 4. scale refusing: make exit 2, '$(grep '^make: scale' make.out)'"

# ---- 5. a hand edit kept, then overwritten with FORCE=1
if [ $has_force = 0 ]; then
  echo "$TEST_NAME: 5. SKIPPED: $BIN/scale has no --force yet"
  echo "$TEST_NAME: PASS"
  exit 0
fi
run=$R/dissipative/d1/seed1/RUN.json
r_scale=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["system"]["r"])' "$run")
python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); j["system"]["r"] = 0.85; open(sys.argv[1], "w").write(json.dumps(j, indent=2) + "\n")' "$run"
edited=$(md5sum < "$run")
touch params/study/tiny.json
rc=0
mk STUDY=tiny scale > /dev/null || rc=$?
[ $rc -eq 2 ] || fail "5. make scale over a hand edit: exit $rc, expected 2: $(cat make.out)"
grep -q 'FORCE=1' make.out || fail "5. the refusal does not name FORCE=1: $(cat make.out)"
[ "$(md5sum < "$run")" = "$edited" ] || fail "5. the hand edit was overwritten without FORCE"
mk STUDY=tiny FORCE=1 scale > /dev/null || fail "5. make scale FORCE=1: $(cat make.out)"
r=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["system"]["r"])' "$run")
[ "$r" = "$r_scale" ] || fail "5. FORCE=1 left r = $r, scale's is $r_scale"
echo "$TEST_NAME: 5. a hand edit (r = 0.85) refused without FORCE (exit 2), overwritten with it (r = $r)"
echo "$TEST_NAME: PASS"
