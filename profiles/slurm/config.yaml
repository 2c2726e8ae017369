# Run the same workflow on a SLURM cluster through snakemake-executor-plugin-slurm:
#   snakemake --workflow-profile profiles/slurm --configfile config/config.yaml
# Set your account and partition below (or on the command line with --default-resources).
executor: slurm
jobs: 200                       # jobs queued at once
latency-wait: 60                # shared file systems can be slow to show outputs
rerun-incomplete: true
retries: 1                      # a preempted job is tried once more
default-resources:
  slurm_account: "your_account"
  slurm_partition: "your_partition"
  runtime: 120                  # minutes per job; the heavy jobs are the learning and evaluation stages
  mem_mb: 2000
set-threads:                    # rollout threads per job = cpus per task
  predefined: 4
  adapted: 4
  taskbased: 4
  evaluate: 4
