# The study pipeline. Set-up and use (README.md):
#   make all     the paper study end to end (figures and report/REPORT.md); `make quick` is the
#                smaller version (d >= 1/4, 2 seeds), `make ci` the small subset CI runs
#   make test    the unit, physics and stage tests, in a Release and an ASan+UBSan build
# Stages can be run by hand (README.md); each rule below names what produces what.

SHELL := /bin/bash
.DELETE_ON_ERROR:
.DEFAULT_GOAL := help

BUILD ?= build
ASAN_BUILD ?= build-asan
BIN := $(BUILD)/bin
STUDY ?= paper
# The families of the study: the keys of its "families" (each needs params/reference/<family>.json);
# the paper's two where python3 is not installed yet (a fresh machine's first make).
ifeq ($(origin FAMILIES),undefined)
FAMILIES := $(or $(shell python3 -c 'import json, sys; print(" ".join(json.load(open(sys.argv[1]))["families"]))' \
              params/study/$(STUDY).json 2> /dev/null),dissipative quasi_elastic)
endif
R := results/$(STUDY)
CMAKE_FLAGS ?=
# LAUNCH=local (default) or LAUNCH=slurm: how simulate jobs are started (mk/launch.mk).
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

.PHONY: help deps build build-asan test test-release test-asan all quick ci extended relaxation drive pipeline clean format bench \
        soak fuzz
help:
	@echo "make all    - paper study: every figure and report/REPORT.md (see README for run time)"
	@echo "make quick  - a smaller study (d down to 1/4, 2 seeds); make ci - the CI subset"
	@echo "make extended - the dissipative family to d = 1/32 (report/extended/, LAUNCH=slurm works)"
	@echo "make test   - all tests, Release and ASan+UBSan builds"
	@echo "make relaxation - the relaxation times per S_d that set the windows (report/relaxation/)"
	@echo "make drive - the drive's time scale against the dissipative downturn (report/drive/)"
	@echo "make soak | fuzz (docs/RELIABILITY.md)"
	@echo "make bench [ROUNDS=3] [BASELINE=<rev>] [PEER_EDMD=<EDMD dir with Cell/md, Single/md>]"
	@echo "             - speed beside a baseline build and the peer EDMD (report/bench.md)"
	@echo "make build | clean | format | scale | simulate | coarsegrain | lfo | fit | continuum | render"
	@echo "make notebook STUDY=ci - Figs. 2 and 4 redrawn in Python (python/examples) after the pipeline"

deps: $(DEPS_STAMP)

build: $(DEPS_STAMP)
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > $(BUILD)/cmake.log || (cat $(BUILD)/cmake.log; exit 1)
	cmake --build $(BUILD) -j2

build-asan: $(DEPS_STAMP)
	@# -O1 -g1: half the compile time of RelWithDebInfo's -O2 -g, with line numbers in reports.
	@cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSANITIZE=ON \
	    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" $(CMAKE_FLAGS) > /dev/null
	cmake --build $(ASAN_BUILD) -j2

test-release: build
	ctest --test-dir $(BUILD) -j2 --output-on-failure

test-asan: build-asan
	ctest --test-dir $(ASAN_BUILD) -j2 --output-on-failure

test: test-release test-asan

format:
	clang-format -i $$(git ls-files '*.cpp' '*.h')

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) results

# bench: collisions and events per second of simulate (box at phi 0.30 and 0.45; Leidenfrost
# S_1/8 and S_1/16 of both families from near-steady starts) and the cost per event against N,
# written to report/bench.md with the machine, load and code version. ROUNDS (default 3) rounds
# of paired runs; BASELINE=<rev> also builds simulate at that revision (build-baseline/) and runs
# it on every case; PEER_EDMD=<dir> also runs EDMD's dir/Cell/md and dir/Single/md on the box
# cases (an EDMD checkout built in place; tests/bench/run_bench.sh says how).
bench: build
	ROUNDS='$(ROUNDS)' BASELINE='$(BASELINE)' PEER_EDMD='$(PEER_EDMD)' tests/bench/run_bench.sh $(BIN) report/bench.md

# soak: 10^9 events at d = 1/16 with a validation pass every 10^7 (about 25 min; not in CI);
# fuzz: the libFuzzer harnesses, 3 minutes each (needs Debian's clang). docs/RELIABILITY.md.
soak: build
	tests/reliability/soak.sh $(BIN) results/soak report/soak.json
fuzz: build
	@command -v clang++ > /dev/null || { echo "make fuzz needs clang++: apt-get install -y --no-install-recommends clang"; exit 1; }
	tests/reliability/fuzz/run_fuzz.sh $(BUILD)/fuzz 180 $(BIN)

# ---------------------------------------------------------------------------------------------
# Studies: `make all` = the paper study; quick and ci are smaller studies through the same rules.
# They use every core (JOBS, default: nproc) unless the command line gave -jN itself (then make
# passes its job server on, which the recipe sees in MAKEFLAGS).
JOBS ?= $(shell nproc)
pipeline_jobs = $$(case "$$MAKEFLAGS" in *jobserver*) ;; *) echo -j$(JOBS) ;; esac)
all:
	$(MAKE) $(pipeline_jobs) pipeline STUDY=paper
quick:
	$(MAKE) $(pipeline_jobs) pipeline STUDY=quick
ci:
	$(MAKE) $(pipeline_jobs) pipeline STUDY=ci
# extended: beyond the paper, the dissipative family to d = 1/32 (params/study/extended.json),
# report/extended/; `render --redraw report/extended` draws its figures again from the CSVs.
extended:
	$(MAKE) $(pipeline_jobs) pipeline STUDY=extended
# relaxation: the relaxation times tau(d) from lattice starts (params/study/relaxation.json, about
# 30 min on 2 cores), whose 1/d law sets the studies' windows; report/relaxation/.
relaxation:
	$(MAKE) $(pipeline_jobs) simulate STUDY=relaxation
	/usr/bin/python3 tools/analysis/relaxation.py --study results/relaxation --out report/relaxation --d-max 0.5
# drive: the paper's dissipative S_1/4 beside a slow, a fast and a stronger drive (params/study/
# drive.json, about 5 min on 2 cores), judged against the paper report's downturn; report/drive/.
drive:
	$(MAKE) $(pipeline_jobs) coarsegrain STUDY=drive
	/usr/bin/python3 tools/analysis/drive.py --study results/drive --paper report/figures --out report/drive

# The stage binaries are rebuilt (by cmake) whenever their sources change; the pipeline rules
# depend on them, so editing a stage reruns exactly what it produces.
$(BIN)/%: build
	@test -x $@

# Only pipeline goals read the run manifests (so `make test` never runs the scale stage).
PIPELINE_GOALS := pipeline scale simulate coarsegrain lfo fit continuum render notebook movie movie-needs
ifneq ($(filter $(PIPELINE_GOALS),$(MAKECMDGOALS)),)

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
$(R)/%/runs.mk: params/study/$(STUDY).json params/reference/%.json $(BIN)/scale
	$(BIN)/scale --reference params/reference/$*.json --study params/study/$(STUDY).json --out $(R) > /dev/null

include $(foreach f,$(FAMILIES),$(R)/$(f)/runs.mk)

# simulate: one RUN.h5 per RUN.json; an interrupted run resumes from its checkpoint. Each run
# keeps RUN.h5.log beside it; after each, a line says how many runs are done and estimates the
# time left (tools/pipeline_progress.py).
# $(LAUNCH_SIMULATE) runs it where the launcher says (mk/launch.mk; empty = here).
$(R)/%/RUN.h5: $(R)/%/RUN.json $(BIN)/simulate
	$(call timed,simulate,$@,$(LAUNCH_SIMULATE) $(BIN)/simulate --params $< --out $@ --resume,$(R)/$*/simulate.json)
	@python3 tools/pipeline_progress.py $(R) $(JOBS) $(RUN_DIRS) $(FIG1_DIRS) || true

# coarsegrain and lfo: one FIELDS.h5 and one LFO.h5 per S_d, over its seeds; continuum: the
# steady hydrodynamic solution of each S_d beside its FIELDS.h5, which also carries the system
# (docs/CONTINUUM.md).
define SD_RULES
$(R)/$(1)/FIELDS.h5: $(foreach r,$($(1)_RUNS),$(R)/$(r)/RUN.h5) $(BIN)/coarsegrain
	$$(call timed,coarsegrain,$$@,$(BIN)/coarsegrain --out $$@ $(foreach r,$($(1)_RUNS),$(R)/$(r)/RUN.h5),$(R)/$(1)/coarsegrain.json)
$(R)/$(1)/LFO.h5: $(foreach r,$($(1)_RUNS),$(R)/$(r)/RUN.h5) $(BIN)/lfo
	$$(call timed,lfo,$$@,$(BIN)/lfo --segment $(LFO_SEGMENT) --out $$@ $(foreach r,$($(1)_RUNS),$(R)/$(r)/RUN.h5),$(R)/$(1)/lfo.json)
$(R)/$(1)/CONTINUUM.h5: $(R)/$(1)/FIELDS.h5 $(BIN)/continuum
	$$(call timed,continuum,$$@,$(BIN)/continuum --fields $(R)/$(1)/FIELDS.h5 --out $$@,$(R)/$(1)/continuum.json)
endef
$(foreach sd,$(SD_DIRS),$(eval $(call SD_RULES,$(sd))))

# fit: the a_0 ~ d^beta (all d and d <= 1) and omega_0 ~ d^s fits of one family, over its S_d.
define FAMILY_RULES
$(R)/$(1)/FIT.h5: $(foreach sd,$($(1)_SDS),$(R)/$(sd)/LFO.h5) $(BIN)/fit
	$$(call timed,fit,$$@,$(BIN)/fit --out $$@ $(foreach sd,$($(1)_SDS),$(R)/$(sd)/LFO.h5),$(R)/$(1)/fit.json)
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
	$(call timed,render,$@,$(BIN)/render --study $(R) --out $(REPORT_DIR) --params params/study/$(STUDY).json,$(R)/render.json)

# notebook: python/examples/paper_figures.ipynb, Figs. 2 and 4 redrawn from the study's files by
# the Python loaders (python/leidenfrost_results), executed after the pipeline into
# $(R)/notebook/ (the executed notebook, fig2.png, fig4.png); it checks its numbers against the
# report's figure data. Written under a temporary name, renamed when it ran through.
NOTEBOOK := python/examples/paper_figures.ipynb
JUPYTER ?= jupyter
$(R)/notebook/paper_figures.ipynb: $(REPORT_DIR)/REPORT.md $(NOTEBOOK) $(wildcard python/leidenfrost_results/*.py)
	@mkdir -p $(@D)
	STUDY_DIR=$(abspath $(R)) REPORT_DIR=$(abspath $(REPORT_DIR)) OUT_DIR=$(abspath $(@D)) \
	  PYDEVD_DISABLE_FILE_VALIDATION=1 $(JUPYTER) nbconvert --to notebook --execute \
	  --ExecutePreprocessor.timeout=600 --output-dir $(@D) --output .partial.ipynb $(NOTEBOOK)
	mv -f $(@D)/.partial.ipynb $@

.PHONY: scale simulate coarsegrain lfo fit continuum render notebook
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
.PHONY: movie movie-needs
movie: $(BIN)/simulate
	@need=$$(tools/view/movie.py $(MOVIE_ARGS) --needs) || exit 2; \
	  if [ -n "$$need" ]; then $(MAKE) --no-print-directory STUDY=$(STUDY) movie-needs MOVIE_NEEDS="$$need" || exit 1; fi
	tools/view/movie.py $(MOVIE_ARGS) --simulate $(BIN)/simulate --dt $(MOVIE_DT) --length $(MOVIE_LENGTH) \
	    $(if $(MOVIE_TEQ),--t-eq $(MOVIE_TEQ)) --out $(R)/movie/$(FAMILY)/d$(subst /,_,$(D))
movie-needs: $(MOVIE_NEEDS)

endif
