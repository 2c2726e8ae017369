# The workflow on a SLURM cluster through snakemake-executor-plugin-slurm (2.x), as shipped:
#   export MODEXP_SLURM_PARTITION=<partition>  # optional: unset = the cluster's default partition
#   export MODEXP_SLURM_ACCOUNT=<account>      # optional: only where the cluster wants an account
#   .venv/bin/snakemake --workflow-profile profiles/slurm --configfile config/config.yaml
# The two environment variables are the only settings a plain cluster needs; nothing here has to
# be edited. Run Snakemake on a login node, from a virtual environment and a work directory that
# every node sees at the same path (the jobs start the same .venv/bin/python in the same directory).
# tests/slurm/run.sh runs the smoke study through this file on a real one-node cluster.
#
# The file is a YTE template (https://yte-template-engine.github.io): `?` values are Python.
__use_yte__: true
__definitions__:
  - import os

executor: slurm
jobs: 200                       # SLURM jobs queued at once (the full study has 3,018 per-set jobs, bundled into job groups of 10 sets: 318 SLURM jobs)
cores: 2                        # the most CPUs a SLURM job asks for: the config's threads (2); a job group (below) then runs its sets
                                #   one after another on those CPUs, asking for the sum of their runtimes. Bigger nodes: --cores 8 --config threads=8
# Failure sets per SLURM job: the per-set jobs of each stage in a Snakemake job group of its own
# (`groups`: a local run has none, where a group job around each job only costs time), bundled 10
# to a SLURM job; `--group-components evaluate=50` on the command line overrides one. Results
# never depend on it, and changing it recomputes no finished set.
groups: ["adapted=adapted", "taskbased=taskbased", "evaluate=evaluate"]
group-components: ["adapted=10", "taskbased=10", "evaluate=10"]
latency-wait: 60                # shared file systems can be slow to show outputs
rerun-incomplete: true
force-use-threads: true         # the local `run:` rules (view, morphology_robot) in a thread, not a Snakemake spawned for each
retries: 1                      # a preempted or failed job is tried once more
keep-going: true                # independent jobs go on after one fails; the failures are named at the end
show-failed-logs: true
# Job status through squeue, which every cluster has: the plugin's default, sacct, needs
# slurmdbd, and without it (AccountingStorageType=accounting_storage/none) Snakemake never sees
# a job finish and waits for ever, silently. squeue shows a finished job for MinJobAge seconds
# (SLURM's default 300). Where MinJobAge is under 3 x slurm-init-seconds-before-status-checks
# (3 x 40 s) the plugin switches back to sacct by itself, which again needs slurmdbd.
slurm-status-command: squeue

default-resources:
  runtime: 60                   # minutes, for a rule that declares none (the heavy rules declare their own: modexp.study.runtime)
  mem_mb: 1000
  # MODEXP_SLURM_PARTITION unset: the plugin takes the partition sinfo marks as the default (*).
  # repr: Snakemake reads a resource value as Python, and a partition may be called `all`.
  ?if os.environ.get("MODEXP_SLURM_PARTITION"):
    slurm_partition: ?repr(os.environ["MODEXP_SLURM_PARTITION"])
  ?if os.environ.get("MODEXP_SLURM_ACCOUNT"):
    slurm_account: ?repr(os.environ["MODEXP_SLURM_ACCOUNT"])

# No account unless MODEXP_SLURM_ACCOUNT names one (clusters without accounting have none).
# Plugin 2.8 ignores slurm-no-account and logs that it could not guess an account, then
# submits without one; older plugin versions honour it.
?if not os.environ.get("MODEXP_SLURM_ACCOUNT"):
  slurm-no-account: true

# Only the heavy rules become SLURM jobs (every other rule is a localrule, see the Snakefile).
# Each asks for --cpus-per-task = its threads, the workflow's config key `threads` (2 by default,
# config/config.yaml), so that a 2-CPU node runs it. On bigger nodes raise it for all four rules
# with `--config threads=8 --cores 8`, never above the CPUs of a node of the partition: such a job pends for
# ever (squeue: Reason=PartitionConfig). Memory: the jobs peak at 150-340 MB (results/benchmarks, max_rss).
# default-resources serve a rule that declares none; the heavy rules declare their own runtime and
# memory (modexp.study), which grow with each retry (docs/scaling.md: --set-resources adapted:runtime=120).
