# mk/launch.mk: where the simulate jobs run (included by the Makefile; docs/SLURM.md).
#   LAUNCH=local   (default) here, as make's own child processes: LAUNCH_SIMULATE is empty.
#   LAUNCH=slurm   each simulate is one SLURM job, submitted with srun by
#                  tools/slurm/srun_simulate.sh (blocking, so make -jN keeps up to N jobs
#                  queued or running and its dependency graph still holds).
# The SLURM settings (empty = not given / estimated from the run):
#   SLURM_PARTITION    srun --partition; empty: the cluster's default partition
#   SLURM_ACCOUNT      srun --account; empty: the user's default account
#   SLURM_TIME_LIMIT   srun --time of every job (minutes or [D-]HH:MM:SS); empty: estimated
#                      per run from N, d, t_eq + t_meas (tools/slurm/srun_simulate.sh --help)
#   SLURM_MEM          srun --mem of every job (e.g. 1G); empty: estimated per run
#   SLURM_RETRIES      resubmissions of a job that ended early after saving a checkpoint (3)
#   SLURM_SRUN_OPTS    more srun options, e.g. SLURM_SRUN_OPTS="--qos=long --constraint=avx2"
#   SLURM_EVENTS_PER_S expected events per second of one core for the estimate (8e5)
#   SLURM_TIME_FACTOR  safety factor of the estimated time limit (2)
#   SLURM_MIN_TIME     smallest estimated time limit in minutes (5)
SLURM_PARTITION ?=
SLURM_ACCOUNT ?=
SLURM_TIME_LIMIT ?=
SLURM_MEM ?=
SLURM_RETRIES ?= 3
SLURM_SRUN_OPTS ?=
SLURM_EVENTS_PER_S ?= 8e5
SLURM_TIME_FACTOR ?= 2
SLURM_MIN_TIME ?= 5

ifeq ($(LAUNCH),local)
LAUNCH_SIMULATE :=
else ifeq ($(LAUNCH),slurm)
LAUNCH_SIMULATE = tools/slurm/srun_simulate.sh --partition='$(SLURM_PARTITION)' \
  --account='$(SLURM_ACCOUNT)' --time='$(SLURM_TIME_LIMIT)' --mem='$(SLURM_MEM)' \
  --retries='$(SLURM_RETRIES)' --srun-opts='$(SLURM_SRUN_OPTS)' \
  --events-per-s='$(SLURM_EVENTS_PER_S)' --time-factor='$(SLURM_TIME_FACTOR)' \
  --min-time='$(SLURM_MIN_TIME)' --
else
$(error LAUNCH=$(LAUNCH) is not known: use LAUNCH=local (the default) or LAUNCH=slurm)
endif
