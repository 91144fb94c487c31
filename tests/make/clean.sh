#!/usr/bin/env bash
# make clean keeps results/; make clean-results removes it after naming what it removes. In a
# scratch tree (tree.sh) with two studies' folders in results/ (files of known sizes) and both
# builds:
#   1. make clean: build/ and build-asan/ gone, results/ byte for byte as it was, and the output
#      says that results/ was kept and how to remove it;
#   2. make clean-results STUDY=other: results/other named with its size and removed, the other
#      study kept;
#   3. make clean-results: each study left named with its size (as du -sh gives it), results/
#      removed; again: nothing to remove, exit 0.
# usage: clean.sh BIN_DIR SOURCE_DIR
set -euo pipefail
TEST_NAME=make_clean
source "$(dirname "$0")/tree.sh"
make_tree "$1" "$2"

mkdir -p results/tiny/dissipative/d1 results/other build-asan/bin
head -c 300000 /dev/urandom > results/tiny/dissipative/d1/RUN.h5
head -c 2000000 /dev/urandom > results/other/RUN.h5
echo log > results/tiny/timing.log
touch build-asan/bin/simulate
sums() { find results -type f -exec md5sum {} + | sort; }
before=$(sums)

# ---- 1. clean
mk clean > /dev/null || fail "1. make clean: $(cat make.out)"
[ ! -e build ] && [ ! -e build-asan ] || fail "1. a build is left: $(ls -d build* 2> /dev/null)"
[ "$(sums)" = "$before" ] || fail "1. make clean changed results/"
grep -q "results/ kept ($(du -sh results | cut -f1)); make clean-results removes it" make.out ||
  fail "1. make clean does not say results/ was kept: $(cat make.out)"
echo "$TEST_NAME: 1. $(tail -1 make.out)"

# ---- 2. one study
size=$(du -sh results/other | cut -f1)
mk STUDY=other clean-results > /dev/null || fail "2. clean-results STUDY=other: $(cat make.out)"
grep -qF "removing results/other/ ($size)" make.out || fail "2. not named with its size $size: $(cat make.out)"
[ ! -e results/other ] || fail "2. results/other left"
[ "$(sums)" = "$(grep -v results/other <<< "$before")" ] || fail "2. the other study changed"
echo "$TEST_NAME: 2. $(head -1 make.out)"

# ---- 3. all of results/
size=$(du -sh results/tiny/ | cut -f1)
mk clean-results > /dev/null || fail "3. clean-results: $(cat make.out)"
grep -qE "^  $size +results/tiny$" make.out || fail "3. results/tiny not listed with $size: $(cat make.out)"
[ ! -e results ] || fail "3. results/ left"
mk clean-results > /dev/null || fail "3. clean-results again: $(cat make.out)"
grep -q "nothing to remove" make.out || fail "3. again: $(cat make.out)"
echo "$TEST_NAME: 3. make clean-results named results/tiny ($size) and removed results/"
echo "$TEST_NAME: PASS"
