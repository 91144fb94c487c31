# make speed-error: the speed-against-error study (report/SPEED_ERROR.md).
# Runs the pipeline's own stages ($(BIN)/scale, simulate, coarsegrain, lfo) over the plan in
# params/speed_error/plan.json, one simulation at a time under `nice -n 10`; the tables and
# figures go to report/speed_error/, the runs to results/speed_error/ (a finished run whose
# RUN.json is unchanged is reused; `make speed-error-clean` starts afresh).
# About 20 minutes of single-core simulation on an idle machine (report/SPEED_ERROR.md says how
# long the last one took). Needs /usr/bin/python3 with h5py and numpy, and gnuplot.
## SE_PLAN=<json>    speed-error: the plan (default params/speed_error/plan.json)
SE_PLAN ?= params/speed_error/plan.json
## SE_OUT=<dir>      speed-error: its runs' folder (default results/speed_error)
## SE_REPORT=<dir>   speed-error: its tables and figures (default report/speed_error)
## SE_MD=<file>      speed-error: its report (default report/SPEED_ERROR.md)
SE_OUT ?= results/speed_error
SE_REPORT ?= report/speed_error
SE_MD ?= report/SPEED_ERROR.md
SE_PY := /usr/bin/python3
# SE_BIN=DIR: use the stage binaries in DIR instead of building $(BIN) (e.g. a build of a clean
# export of a commit while the working tree holds someone's unfinished engine).
## SE_BIN=<dir>      speed-error: the stage binaries in dir instead of building them
SE_BIN ?=
SE_STAGES := $(or $(SE_BIN),$(BIN))
## SE_BIN_NOTE=<text> speed-error: how the report names the binaries used
SE_BIN_NOTE ?= $(if $(SE_BIN),the binaries in SE_BIN,$(BIN) built from this checkout)

.PHONY: speed-error speed-error-report speed-error-clean
speed-error: $(if $(SE_BIN),,build) ## [SE_PLAN SE_BIN SE_OUT SE_REPORT SE_MD] speed against error (20 min)
	@s=$$(date +%s); \
	$(SE_PY) tools/speed_error/speed_error.py --bin $(SE_STAGES) --plan $(SE_PLAN) --out $(SE_OUT) \
	    --csv $(SE_REPORT) --bin-note "$(SE_BIN_NOTE)" && \
	echo "{\"make_wall_s\": $$(( $$(date +%s) - s ))}" > $(SE_REPORT)/make_time.json && \
	$(SE_PY) tools/speed_error/report.py --csv $(SE_REPORT) --plan $(SE_PLAN) --md $(SE_MD) \
	    --plotdir $(SE_OUT)/plot --make-args "make speed-error$(if $(SE_BIN), SE_BIN=$(SE_BIN), BUILD=$(BUILD))"

# Tables and figures again from the CSVs of the last run (no simulation).
speed-error-report: ## [SE_PLAN] its tables and figures again from the CSVs of the last run
	$(SE_PY) tools/speed_error/report.py --csv $(SE_REPORT) --plan $(SE_PLAN) --md $(SE_MD) \
	    --plotdir $(SE_OUT)/plot --make-args "make speed-error$(if $(SE_BIN), SE_BIN=$(SE_BIN), BUILD=$(BUILD))"

speed-error-clean: ## remove results/speed_error/ (the next speed-error starts afresh)
	rm -rf $(SE_OUT)
