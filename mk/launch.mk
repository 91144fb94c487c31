# mk/launch.mk: where the simulate jobs run (included by the Makefile; docs/SLURM.md).
#   LAUNCH=local   (default) here, as make's own child processes: LAUNCH_SIMULATE is empty.
#   LAUNCH=slurm   each simulate is one SLURM job, submitted with srun by
#                  tools/slurm/srun_simulate.sh (blocking, so make -jN keeps up to N jobs
#                  queued or running and its dependency graph still holds).
# The SLURM settings (empty = not given / estimated from the run), as `make help` lists them:
## SLURM_PARTITION=  LAUNCH=slurm: srun --partition (default: the cluster's default partition)
## SLURM_ACCOUNT=    LAUNCH=slurm: srun --account (default: the user's default account)
## SLURM_TIME_LIMIT= LAUNCH=slurm: srun --time of every job (default: estimated per run)
## SLURM_MEM=        LAUNCH=slurm: srun --mem of every job, e.g. 1G (default: estimated per run)
## SLURM_RETRIES=    LAUNCH=slurm: resubmissions of a job ended early with a checkpoint (3)
## SLURM_SRUN_OPTS=  LAUNCH=slurm: more srun options, e.g. "--qos=long --constraint=avx2"
## SLURM_EVENTS_PER_S= LAUNCH=slurm: events per second of one core for the estimates (8e5)
## SLURM_TIME_FACTOR= LAUNCH=slurm: safety factor of the estimated time limit (2)
## SLURM_MIN_TIME=   LAUNCH=slurm: smallest estimated time limit in minutes (5)
# The time limit is given in minutes or [D-]HH:MM:SS; its estimate is made per run from N, d and
# t_eq + t_meas (tools/slurm/srun_simulate.sh --help).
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
