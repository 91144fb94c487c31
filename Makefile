# The study pipeline. Set-up and use (README.md); `make help` (the default) lists every target
# with its variables:
#   make all     the paper study end to end (figures and report/REPORT.md); `make quick` is the
#                smaller version (d >= 1/4, 2 seeds), `make ci` the small subset CI runs
#   make test    the unit, physics and stage tests, in a Release and an ASan+UBSan build
# Stages can be run by hand (README.md); each rule below names what produces what. A line
# "## text" at the end of a rule, or "## VAR=value text" alone, is what `make help` prints.

SHELL := /bin/bash
.DELETE_ON_ERROR:
.DEFAULT_GOAL := help

## STUDY=<name>      the study of the pipeline targets: params/study/<name>.json (default paper)
## BUILD=<dir>       the Release build folder (default build)
## ASAN_BUILD=<dir>  the AddressSanitizer+UBSan build folder (default build-asan)
## CMAKE_FLAGS=...   more cmake configure arguments of both builds
## V=1               every recipe and cmake's output in full (default: one short line each)
BUILD ?= build
ASAN_BUILD ?= build-asan
BIN := $(BUILD)/bin
STUDY ?= paper
STUDIES := $(sort $(basename $(notdir $(wildcard params/study/*.json))))
## FAMILIES=<names> the families of the study run (default: all of its "families")
## R=<dir>           the study's results folder (default results/<STUDY>)
# The families of the study: the keys of its "families" (each needs params/reference/<family>.json);
# the paper's two where python3 is not installed yet (a fresh machine's first make).
ifeq ($(origin FAMILIES),undefined)
FAMILIES := $(or $(shell python3 -c 'import json, sys; print(" ".join(json.load(open(sys.argv[1]))["families"]))' \
              params/study/$(STUDY).json 2> /dev/null),dissipative quasi_elastic)
endif
R := results/$(STUDY)
CMAKE_FLAGS ?=
## JOBS=<n>          jobs of all, quick, ci, extended, relaxation, drive, beyond (cores; -jN wins)
JOBS ?= $(shell nproc)
## FORCE=1           scale --force: overwrite a RUN.json edited by hand (scale refuses without it)
FORCE ?=
V ?= 0
# Bad values stop make before anything runs (exit 2).
ifneq ($(filter-out 0 1,$(V)),)
$(error V=$(V): use V=1 (every recipe and cmake's output in full) or V=0 (the default))
endif
ifneq ($(filter-out 0 1,$(FORCE)),)
$(error FORCE=$(FORCE): use FORCE=1 (scale --force: overwrite RUN.json files edited by hand) or leave it out)
endif
ifeq ($(shell [[ '$(JOBS)' =~ ^[1-9][0-9]*$$ ]] && echo ok),)
$(error JOBS=$(JOBS): a number of jobs >= 1)
endif
# Quiet recipes: `$(call step,<stage> <target>)` prints one short line, $(Q) hides the command.
ifeq ($(V),1)
Q :=
step = @:
else
Q := @
step = @echo '$(1)'
endif
## LAUNCH=local|slurm simulate here (default) or as SLURM jobs (docs/SLURM.md)
LAUNCH ?= local
-include mk/launch.mk
# Studies beside the pipeline: make speed-error (mk/speed_error.mk), make lammps
# (mk/lammps.mk).
-include mk/speed_error.mk mk/lammps.mk

# ---------------------------------------------------------------------------------------------
# Debian packages: installed with apt-get when run as root, otherwise the exact command is shown.
DEB_PACKAGES := cmake g++ make pkg-config libeigen3-dev libboost-dev libhdf5-dev libfftw3-dev nlohmann-json3-dev \
                libgtest-dev libcli11-dev gnuplot-nox python3 python3-mdanalysis python3-h5py \
                python3-jsonschema python3-scipy hdf5-tools gawk python3-pandas python3-matplotlib \
                jupyter-nbconvert python3-ipykernel
# Looking at runs: make movie (ffmpeg) and the XDMF check (python3-meshio).
DEB_PACKAGES += ffmpeg python3-meshio
DEPS_STAMP := $(BUILD)/.deps-ok

$(DEPS_STAMP):
	@missing=$$(for p in $(DEB_PACKAGES); do dpkg-query -W -f='$${Status}' $$p 2>/dev/null | \
	    grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "Installing missing Debian packages:" $$missing; \
	    apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $$missing || exit 1; \
	  else \
	    echo "Missing Debian packages. Run:"; \
	    echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends" $$missing; exit 1; \
	  fi; \
	fi
	@mkdir -p $(BUILD) && touch $@

.PHONY: timings help deps build build-asan test test-release test-asan all quick ci extended relaxation drive beyond pipeline clean \
        clean-results check format bench soak fuzz
# `make help`: the "## " lines of the Makefile and of mk/*.mk (mk/help.awk), in their order.
help: ## this list (the default target)
	@awk -f mk/help.awk $(filter Makefile mk/%.mk,$(MAKEFILE_LIST))

deps: $(DEPS_STAMP) ## the Debian packages the build and the pipeline need (apt-get as root)

# build: everything (stages and tests) behind one line per build; cmake's output in
# $(BUILD)/build.log, printed without its progress lines when the build fails (mk/build.sh).
build: $(DEPS_STAMP) ## [BUILD CMAKE_FLAGS V] configure and build the stages and tests (Release)
	@V=$(V) mk/build.sh --reconfigure $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) --

# -O1 -g1: half the compile time of RelWithDebInfo's -O2 -g, with line numbers in reports.
build-asan: $(DEPS_STAMP) ## [ASAN_BUILD CMAKE_FLAGS V] the AddressSanitizer+UBSan build (-O1)
	@V=$(V) mk/build.sh --reconfigure $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSANITIZE=ON \
	    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" $(CMAKE_FLAGS) --

test-release: build ## the tests of the Release build (ctest)
	ctest --test-dir $(BUILD) -j2 --output-on-failure

test-asan: build-asan ## the tests of the AddressSanitizer+UBSan build (ctest)
	ctest --test-dir $(ASAN_BUILD) -j2 --output-on-failure

test: test-release test-asan ## every test, in the Release and the AddressSanitizer+UBSan build

format: ## clang-format every C++ file git knows
	clang-format -i $$(git ls-files '*.cpp' '*.h')

# clean keeps results/ (an hour of `make all`); clean-results removes it, saying first what.
clean: ## [BUILD ASAN_BUILD] remove both builds, keep results/ (make clean-results)
	$(call step,make clean: removing $(BUILD)/ and $(ASAN_BUILD)/)
	$(Q)rm -rf $(BUILD) $(ASAN_BUILD)
	@if [ -d results ]; then echo "make clean: results/ kept ($$(du -sh results | cut -f1)); make clean-results removes it"; fi
clean-results: ## [STUDY] remove results/ (or results/<STUDY>), naming each study and its size
	@mk/clean_results.sh results $(if $(filter command line,$(origin STUDY)),$(STUDY))

# check: a study file and its families' reference systems against the JSON Schemas of
# docs/schema/ (each problem with the file, the key and the rule; exit 2 on any).
check: $(DEPS_STAMP) ## [STUDY] a study and its references against docs/schema/ (no STUDY: all)
	@python3 tools/check_study.py $(if $(filter command line,$(origin STUDY)),params/study/$(STUDY).json,$(wildcard params/study/*.json))

# bench: collisions and events per second of simulate (box at phi 0.30 and 0.45; Leidenfrost
# S_1/8 and S_1/16 of both families from near-steady starts) and the cost per event against N,
# written to report/bench.md with the machine, load and code version. ROUNDS (default 3) rounds
# of paired runs; BASELINE=<rev> also builds simulate at that revision (build-baseline/) and runs
# it on every case; PEER_EDMD=<dir> also runs EDMD's dir/Cell/md and dir/Single/md on the box
# cases (an EDMD checkout built in place; tests/bench/run_bench.sh says how).
## ROUNDS=<n>        bench: rounds of paired runs (default 3)
## BASELINE=<rev>    bench: also a build of simulate at that git revision (build-baseline/)
## PEER_EDMD=<dir>   bench: also the peer EDMD's dir/Cell/md and dir/Single/md on the box cases
bench: build ## [ROUNDS BASELINE PEER_EDMD] simulate's speed (report/bench.md)
	ROUNDS='$(ROUNDS)' BASELINE='$(BASELINE)' PEER_EDMD='$(PEER_EDMD)' tests/bench/run_bench.sh $(BIN) report/bench.md

# soak: 10^9 events at d = 1/16 with a validation pass every 10^7 (about 25 min; not in CI);
# fuzz: the libFuzzer harnesses, 3 minutes each (needs Debian's clang). docs/RELIABILITY.md.
soak: build ## 10^9 events at d = 1/16, validated every 10^7 (25 min; docs/RELIABILITY.md)
	tests/reliability/soak.sh $(BIN) results/soak report/soak.json
fuzz: build ## the libFuzzer harnesses, 3 minutes each (needs clang; docs/RELIABILITY.md)
	@command -v clang++ > /dev/null || { echo "make fuzz needs clang++: apt-get install -y --no-install-recommends clang"; exit 1; }
	tests/reliability/fuzz/run_fuzz.sh $(BUILD)/fuzz 180 $(BIN)

# ---------------------------------------------------------------------------------------------
# Studies: `make all` = the paper study; quick and ci are smaller studies through the same rules.
# They use every core (JOBS, default: nproc) unless the command line gave -jN itself (then make
# passes its job server on, which the recipe sees in MAKEFLAGS).
pipeline_jobs = $$(case "$$MAKEFLAGS" in *jobserver*) ;; *) echo -j$(JOBS) ;; esac)
SUBMAKE_FLAGS = --no-print-directory $(pipeline_jobs)
all: ## [JOBS LAUNCH FORCE V] the paper study, report/REPORT.md (about 1 h 40 min)
	$(call step,make pipeline STUDY=paper)
	$(Q)$(MAKE) $(SUBMAKE_FLAGS) pipeline STUDY=paper
quick: ## [JOBS LAUNCH FORCE V] a smaller study: d down to 1/4, 2 seeds (3-4 min)
	$(call step,make pipeline STUDY=quick)
	$(Q)$(MAKE) $(SUBMAKE_FLAGS) pipeline STUDY=quick
ci: ## [JOBS LAUNCH FORCE V] the study CI reproduces: d = 2, 1, 1/2 (about 1 min)
	$(call step,make pipeline STUDY=ci)
	$(Q)$(MAKE) $(SUBMAKE_FLAGS) pipeline STUDY=ci
# extended: beyond the paper, the dissipative family to d = 1/32 (params/study/extended.json),
# report/extended/; `render --redraw report/extended` draws its figures again from the CSVs.
extended: ## [JOBS LAUNCH FORCE V] the dissipative family to d = 1/32 (report/extended/)
	$(call step,make pipeline STUDY=extended)
	$(Q)$(MAKE) $(SUBMAKE_FLAGS) pipeline STUDY=extended
# relaxation: the relaxation times tau(d) from lattice starts (params/study/relaxation.json, about
# 30 min on 2 cores), whose 1/d law sets the studies' windows; report/relaxation/.
relaxation: ## [JOBS LAUNCH V] the relaxation times behind the windows (report/relaxation/)
	$(call step,make simulate STUDY=relaxation)
	$(Q)$(MAKE) $(SUBMAKE_FLAGS) simulate STUDY=relaxation
	/usr/bin/python3 tools/analysis/relaxation.py --study results/relaxation --out report/relaxation --d-max 0.5
# drive: the paper's dissipative S_1/4 beside a slow, a fast and a stronger drive (params/study/
# drive.json, about 5 min on 2 cores), judged against the paper report's downturn; report/drive/.
drive: ## [JOBS LAUNCH V] the drive's time scale against the downturn (report/drive/)
	$(call step,make coarsegrain STUDY=drive)
	$(Q)$(MAKE) $(SUBMAKE_FLAGS) coarsegrain STUDY=drive
	/usr/bin/python3 tools/analysis/drive.py --study results/drive --paper report/figures --out report/drive
# beyond: what sets the d -> 0 limit (params/study/beyond.json: a thermal floor and wider bases
# beside the dissipative family, about 30 min on 2 cores), with the committed paper and extended
# reports' CSVs; judged by docs/CLAIMS.md "The d -> 0 limit and what sets it"; report/beyond/.
beyond: ## [JOBS LAUNCH FORCE V] what sets the d -> 0 limit (report/beyond/)
	$(call step,make lfo STUDY=beyond)
	$(Q)$(MAKE) $(SUBMAKE_FLAGS) coarsegrain lfo STUDY=beyond
	/usr/bin/python3 tools/analysis/beyond.py --study results/beyond --paper report/figures \
	    --extended report/extended/figures --out report/beyond
# timings: report/TIMINGS.md, what the committed studies cost, from their reports' provenance
# and the dated elapsed times of whole make targets in report/make_times.csv.
timings: ## report/TIMINGS.md: what the studies cost (reports, report/make_times.csv)
	/usr/bin/python3 tools/analysis/timings.py --out report/TIMINGS.md --make-times report/make_times.csv \
	    report/REPORT.md report/extended/REPORT.md

# The stage binaries: build/bin/<stage> is built (alone: `cmake --build --target <stage>`, behind
# one line, mk/build.sh) when a file it is built from is newer: its stages/<stage>/ sources, the
# libraries it links (stages/lib/; hydro only for continuum) and the CMake files. cmake relinks
# it only when its code changed, and make looks at its time again after the recipe, so editing a
# stage reruns exactly what it produces. The recipe runs under `make -n` too (+), so that
# `make -n <target>` lists what would run with the binaries as they will be, not every target
# that depends on a binary; but not in the progress line's dry run (PROGRESS_DRY_RUN=1), which
# comes after the binaries it needs are built and must not build the others unseen. A file here
# that cmake finds irrelevant to a stage (a header it does not include) leaves the binary older
# than it; the stamp in $(BUILD)/stamps/ says that cmake was asked since, so the next make does
# not ask again.
STAGES := scale simulate coarsegrain lfo fit continuum render
STAGE_LIB_SOURCES := $(wildcard $(foreach l,core analysis io,stages/lib/$(l)/*))
BUILD_SOURCES := $(wildcard CMakeLists.txt stages/CMakeLists.txt cmake/*.cmake)
stage_sources = $(wildcard stages/$(1)/*.h stages/$(1)/*.cpp) $(STAGE_LIB_SOURCES) $(BUILD_SOURCES) \
                $(if $(filter continuum,$(1)),$(wildcard stages/lib/hydro/*))
define STAGE_RULE
$(BIN)/$(1): $(call stage_sources,$(1)) | $(DEPS_STAMP)
	$(if $(PROGRESS_DRY_RUN),,+)@STAMP=$(BUILD)/stamps/$(1) NEWER='$$?' V=$(V) mk/build.sh $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) -- $(1)
endef
$(foreach s,$(STAGES),$(eval $(call STAGE_RULE,$(s))))

# The pipeline targets, each over the study STUDY (their rules below, read only for them).
scale: ## [STUDY FORCE V] the RUN.json of every run, the manifests (results/<STUDY>/)
simulate: ## [STUDY JOBS LAUNCH FORCE V] every RUN.h5 (the runs), with progress lines
coarsegrain: ## [STUDY ...] one FIELDS.h5 per S_d: the profiles phi(z), T*(z) and the totals
lfo: ## [STUDY ...] one LFO.h5 per S_d: the low-frequency oscillation a_0, omega_0
fit: ## [STUDY ...] one FIT.h5 per family: a_0 ~ d^beta and omega_0 against d
continuum: ## [STUDY ...] one CONTINUUM.h5 per S_d: the steady hydrodynamic solution
render: ## [STUDY ...] REPORT.md and its figures (report/, results/<STUDY>/report/)
pipeline: ## [STUDY JOBS LAUNCH FORCE V] all of the above (make all: STUDY=paper)
notebook: ## [STUDY JUPYTER] Figs. 2 and 4 redrawn in Python (results/<STUDY>/notebook/)
## FAMILY=<name>     movie: the family (default dissipative; fig1: the Fig. 1 run of diameter D)
## D=<d>             movie: the diameter of the run (default 1; 1/2 or 0.5)
## MOVIE_DT=<t>      movie: the time between snapshots (default 0.1)
## MOVIE_LENGTH=<t>  movie: the length of the movie in time units (default 20)
## MOVIE_TEQ=<t>     movie: where it starts (default: the run's t_eq)
movie: ## [STUDY FAMILY D MOVIE_*] a side view of seed 1 of S_D (docs/HOWTO.md)
movie-needs: ## (used by movie) the runs a movie needs first, MOVIE_NEEDS
.PHONY: scale simulate coarsegrain lfo fit continuum render notebook movie movie-needs

# Only pipeline goals read the run manifests (so `make test` never runs the scale stage).
PIPELINE_GOALS := pipeline scale simulate coarsegrain lfo fit continuum render notebook movie movie-needs
ifneq ($(filter $(PIPELINE_GOALS),$(MAKECMDGOALS)),)

# A study that does not exist stops make before anything runs (exit 2).
ifeq ($(wildcard params/study/$(STUDY).json),)
$(error STUDY=$(STUDY): there is no params/study/$(STUDY).json; the studies: $(or $(STUDIES),none))
endif

# Runs stage $(1) for target $(2) (command $(3)) with its JSON summary (stdout) written to a
# temporary renamed to $(4) on success, so a summary is never seen half written (temporaries of
# dead recipe shells are removed); then appends "<stage> <target> <wall seconds>" to the
# study's timing.log in one write (render keeps the last line of each target).
# A shell counts as dead when kill -0 fails or /proc says it is a zombie (state Z): a killed
# shell that no init has reaped yet (containers without a reaper keep it forever) still answers
# kill -0.
timed = s=$$(date +%s.%N); for f in $(4).tmp*; do [ -e "$$f" ] || continue; p=$${f/*.tmp/}; \
  if kill -0 "$$p" 2> /dev/null && ! [[ "$$(cat /proc/$$p/stat 2> /dev/null)" =~ ^[0-9]+\ \(.*\)\ Z ]]; then continue; fi; \
  rm -f "$$f"; done; \
  { $(3); } > $(4).tmp$$$$ || { e=$$?; rm -f $(4).tmp$$$$; exit $$e; }; \
  mv -f $(4).tmp$$$$ $(4) && echo "$(1) $(2) $$(awk "BEGIN{print $$(date +%s.%N) - $$s}")" >> $(R)/timing.log

# scale: one family's run files and its manifest runs.mk (listing the runs for the rules below).
# It reruns when the study, the reference or the scale binary changes (editing scale's source
# relinks it); it rewrites a RUN.json only when its content changes, so only changed runs rerun.
# scale refuses to overwrite a RUN.json edited since it wrote it (exit 2, naming the keys that
# differ); FORCE=1 passes --force and makes scale run again (the manifests are made anew once: on
# make's restart after they changed, MAKE_RESTARTS is set and the rule is up to date). Under
# make -n the manifests are still made when out of date (make remakes the makefiles it includes,
# and takes -n out of the recipe's MAKEFLAGS), but never by force: make -n is told by the "n" in
# MAKEFLAGS while the Makefile is read.
.PHONY: force-scale
force-scale: ## (used by scale with FORCE=1) makes the manifests out of date
DRY_RUN := $(findstring n,$(firstword -$(MAKEFLAGS)))
SCALE_FORCE := $(if $(DRY_RUN),,$(if $(filter 1,$(FORCE)),--force))
$(R)/%/runs.mk: params/study/$(STUDY).json params/reference/%.json $(BIN)/scale $(if $(SCALE_FORCE),$(if $(MAKE_RESTARTS),,force-scale))
	$(call step,scale $(R)/$*)
	$(Q)$(BIN)/scale --reference params/reference/$*.json --study params/study/$(STUDY).json --out $(R) $(SCALE_FORCE) > /dev/null || \
	  { e=$$?; [ $$e = 2 ] && echo "make: scale refused (above); a RUN.json edited by hand is overwritten with FORCE=1" >&2; exit $$e; }

include $(foreach f,$(FAMILIES),$(R)/$(f)/runs.mk)

# simulate: one RUN.h5 per RUN.json; an interrupted run resumes from its checkpoint. Each run
# keeps RUN.h5.log beside it. Progress (tools/pipeline_progress.py): before the first run,
# progress-plan (order-only, so it makes no run rerun) asks `make -n` which runs this make will
# do and prints how many and about how long (after simulate and coarsegrain are built: the runs
# and the chained starts depend on them); after each run, a line says how many of them are
# done and how long the rest will take. MAKE_ID (this make's process id) names this make's plan.
# $(LAUNCH_SIMULATE) runs it where the launcher says (mk/launch.mk; empty = here).
MAKE_ID := $(shell echo $$PPID)
PROGRESS = python3 tools/pipeline_progress.py
.PHONY: progress-plan
progress-plan: $(BIN)/simulate $(BIN)/coarsegrain ## (used by simulate) before the first run, how many this make does, how long
	@$(PROGRESS) plan --make '$(MAKE_COMMAND)' --results $(R) --id $(MAKE_ID) -- $(MAKECMDGOALS) || true
# simulate's own progress lines (one a second, "simulate: <RUN.h5>: t = ...") reach the terminal
# at most every 30 s per run unless V=1; its other lines all do, and RUN.h5.log keeps them all.
# The filter ignores SIGINT and SIGTERM (a Ctrl-C reaches the whole process group): it must read
# on until simulate has written its checkpoint and its last line, or simulate would die of
# SIGPIPE first. It ends when simulate closes its stderr.
ifeq ($(V),1)
thin_progress = $(1)
else
thin_progress = { $(1) 2>&1 1>&3 3>&- | (trap '' INT TERM; exec gawk -v every=30 'BEGIN { last = systime() } \
  /^simulate: [^ ]+: t = / { now = systime(); if (now - last < every) next; last = now } { print; fflush() }' >&2); \
  e=$${PIPESTATUS[0]}; } 3>&1; (exit $$e)
endif
$(R)/%/RUN.h5: $(R)/%/RUN.json $(BIN)/simulate | progress-plan
	$(call step,simulate $@)
	$(Q)$(call timed,simulate,$@,$(call thin_progress,$(LAUNCH_SIMULATE) $(BIN)/simulate --params $< --out $@ --resume),$(R)/$*/simulate.json)
	@$(PROGRESS) done --results $(R) --id $(MAKE_ID) $* || true

# coarsegrain and lfo: one FIELDS.h5 and one LFO.h5 per S_d, over its seeds; continuum: the
# steady hydrodynamic solution of each S_d beside its FIELDS.h5, which also carries the system
# (docs/CONTINUUM.md).
define SD_RULES
$(R)/$(1)/FIELDS.h5: $(foreach r,$($(1)_RUNS),$(R)/$(r)/RUN.h5) $(BIN)/coarsegrain
	$$(call step,coarsegrain $$@)
	$(Q)$$(call timed,coarsegrain,$$@,$(BIN)/coarsegrain --out $$@ $(foreach r,$($(1)_RUNS),$(R)/$(r)/RUN.h5),$(R)/$(1)/coarsegrain.json)
$(R)/$(1)/LFO.h5: $(foreach r,$($(1)_RUNS),$(R)/$(r)/RUN.h5) $(BIN)/lfo
	$$(call step,lfo $$@)
	$(Q)$$(call timed,lfo,$$@,$(BIN)/lfo --segment $(LFO_SEGMENT) --out $$@ $(foreach r,$($(1)_RUNS),$(R)/$(r)/RUN.h5),$(R)/$(1)/lfo.json)
$(R)/$(1)/CONTINUUM.h5: $(R)/$(1)/FIELDS.h5 $(BIN)/continuum
	$$(call step,continuum $$@)
	$(Q)$$(call timed,continuum,$$@,$(BIN)/continuum --fields $(R)/$(1)/FIELDS.h5 --out $$@,$(R)/$(1)/continuum.json)
endef
$(foreach sd,$(SD_DIRS),$(eval $(call SD_RULES,$(sd))))

# fit: the a_0 ~ d^beta (all d and d <= 1) and omega_0 ~ d^s fits of one family, over its S_d.
define FAMILY_RULES
$(R)/$(1)/FIT.h5: $(foreach sd,$($(1)_SDS),$(R)/$(sd)/LFO.h5) $(BIN)/fit
	$$(call step,fit $$@)
	$(Q)$$(call timed,fit,$$@,$(BIN)/fit --out $$@ $(foreach sd,$($(1)_SDS),$(R)/$(sd)/LFO.h5),$(R)/$(1)/fit.json)
endef
$(foreach f,$(FAMILIES),$(eval $(call FAMILY_RULES,$(f))))

RUN_FILES := $(foreach r,$(RUN_DIRS),$(R)/$(r)/RUN.h5)
FIG1_FILES := $(foreach r,$(FIG1_DIRS),$(R)/$(r)/RUN.h5)
FIELDS_FILES := $(foreach sd,$(SD_DIRS),$(R)/$(sd)/FIELDS.h5)
LFO_FILES := $(foreach sd,$(SD_DIRS),$(R)/$(sd)/LFO.h5)
CONTINUUM_FILES := $(foreach sd,$(SD_DIRS),$(R)/$(sd)/CONTINUUM.h5)
FIT_FILES := $(foreach f,$(FAMILIES),$(R)/$(f)/FIT.h5)

# render: every figure (CSV, PNG, SVG) and REPORT.md; the paper study's report is report/.
REPORT_DIR := $(if $(filter paper,$(STUDY)),report,$(if $(filter extended,$(STUDY)),report/extended,$(R)/report))
$(REPORT_DIR)/REPORT.md: $(FIELDS_FILES) $(LFO_FILES) $(FIT_FILES) $(CONTINUUM_FILES) $(FIG1_FILES) $(BIN)/render \
                         $(wildcard stages/render/gnuplot/*.gp)
	$(call step,render $@)
	$(Q)$(call timed,render,$@,$(BIN)/render --study $(R) --out $(REPORT_DIR) --params params/study/$(STUDY).json,$(R)/render.json)

# notebook: python/examples/paper_figures.ipynb, Figs. 2 and 4 redrawn from the study's files by
# the Python loaders (python/leidenfrost_results), executed after the pipeline into
# $(R)/notebook/ (the executed notebook, fig2.png, fig4.png); it checks its numbers against the
# report's figure data. Written under a temporary name, renamed when it ran through.
NOTEBOOK := python/examples/paper_figures.ipynb
## JUPYTER=<cmd>     notebook: the jupyter command (default jupyter)
JUPYTER ?= jupyter
$(R)/notebook/paper_figures.ipynb: $(REPORT_DIR)/REPORT.md $(NOTEBOOK) $(wildcard python/leidenfrost_results/*.py)
	@mkdir -p $(@D)
	$(call step,notebook $@)
	$(Q)STUDY_DIR=$(abspath $(R)) REPORT_DIR=$(abspath $(REPORT_DIR)) OUT_DIR=$(abspath $(@D)) \
	  PYDEVD_DISABLE_FILE_VALIDATION=1 $(JUPYTER) nbconvert --to notebook --execute \
	  --ExecutePreprocessor.timeout=600 --output-dir $(@D) --output .partial.ipynb $(NOTEBOOK)
	$(Q)mv -f $(@D)/.partial.ipynb $@

scale: $(foreach f,$(FAMILIES),$(R)/$(f)/runs.mk)
simulate: $(RUN_FILES) $(FIG1_FILES)
coarsegrain: $(FIELDS_FILES)
lfo: $(LFO_FILES)
fit: $(FIT_FILES)
continuum: $(CONTINUUM_FILES)
render: $(REPORT_DIR)/REPORT.md
pipeline: render
notebook: $(R)/notebook/paper_figures.ipynb

# movie: a side view of one run (tools/view/movie.py; docs/HOWTO.md "Look at a run"): seed 1 of
# S_D of FAMILY (or FAMILY=fig1: the Fig. 1 run of diameter D), its own run with a snapshot every
# MOVIE_DT over MOVIE_LENGTH time units after the run's t_eq (MOVIE_TEQ changes it) unless the
# study's run already has snapshots that dense; first the chained start profile it needs.
# Writes results/<study>/movie/<family>/d<D>/ (RUN.h5, RUN.xdmf, frames/, movie.mp4, movie.gif).
FAMILY ?= dissipative
D ?= 1
MOVIE_DT ?= 0.1
MOVIE_LENGTH ?= 20
MOVIE_TEQ ?=
MOVIE_ARGS = --study $(R) --family $(FAMILY) --d $(D)
movie: $(BIN)/simulate
	@need=$$(tools/view/movie.py $(MOVIE_ARGS) --needs) || exit 2; \
	  if [ -n "$$need" ]; then $(MAKE) --no-print-directory STUDY=$(STUDY) movie-needs MOVIE_NEEDS="$$need" || exit 1; fi
	tools/view/movie.py $(MOVIE_ARGS) --simulate $(BIN)/simulate --dt $(MOVIE_DT) --length $(MOVIE_LENGTH) \
	    $(if $(MOVIE_TEQ),--t-eq $(MOVIE_TEQ)) --out $(R)/movie/$(FAMILY)/d$(subst /,_,$(D))
movie-needs: $(MOVIE_NEEDS)

endif
