# make lammps: the side-by-side with LAMMPS granular (report/LAMMPS.md, report/lammps/).
# The same S_1 and S_1/2 of the dissipative family (tools/lammps/study.json: 2 seeds, t_eq 50,
# t_meas 100) in our simulate and in LAMMPS (linear spring-dashpot, fix wall/gran wiggle), the
# LAMMPS runs written as RUN.h5 and analysed by our own coarsegrain and lfo; S_1 again with the
# contact time halved. One job at a time; about 15-20 minutes on an idle 2-core machine.
# Needs Debian's lammps package (apt-get install -y --no-install-recommends lammps); not part of CI.
## LMP=<path>        lammps: the LAMMPS binary (default: lmp or lmp_serial on PATH)
## LAMMPS_SDS=<sds>  lammps: the S_d compared (default "d1 d1_2")
## LAMMPS_OUT=<dir>  lammps: its runs' folder (default results/lammps)
LMP ?= $(firstword $(shell command -v lmp lmp_serial 2>/dev/null))
LAMMPS_OUT ?= results/lammps
LAMMPS_SDS ?= d1 d1_2

.PHONY: lammps lammps-check
lammps-check: ## whether LAMMPS and what make lammps needs are installed
	@if [ -z "$(LMP)" ] || ! command -v "$(LMP)" > /dev/null 2>&1; then \
	  echo "make lammps: LAMMPS is not installed (no lmp or lmp_serial on PATH)."; \
	  echo "  Install it with: apt-get install -y --no-install-recommends lammps   (or pass LMP=/path/to/lmp)"; exit 1; fi
	@/usr/bin/python3 -c 'import numpy, h5py' 2> /dev/null || { \
	  echo "make lammps: needs /usr/bin/python3 with numpy and h5py (apt-get install -y --no-install-recommends python3-h5py)"; exit 1; }
	@command -v gnuplot > /dev/null || { echo "make lammps: needs gnuplot (apt-get install -y --no-install-recommends gnuplot-nox)"; exit 1; }

lammps: lammps-check $(BIN)/scale $(BIN)/simulate $(BIN)/coarsegrain $(BIN)/lfo ## [LMP LAMMPS_SDS LAMMPS_OUT] beside LAMMPS (report/LAMMPS.md)
	/usr/bin/python3 tools/lammps/pipeline.py --bin $(BIN) --lmp $(LMP) --out $(LAMMPS_OUT) --report report --sds "$(LAMMPS_SDS)"
