# Default command-line settings, used whenever snakemake runs in this directory.
cores: all                      # every core; `--cores 4` limits it (each heavy job takes `threads`)
printshellcmds: false
rerun-incomplete: true
keep-going: true                # independent jobs go on after one fails; the failures are named at the end
show-failed-logs: true
max-jobs-per-timespan: 6000/1m  # the scheduler wakes when a job ends, and else once a timespan: at Snakemake's 100/1s it
                                #   looked at every ready job's inputs each second, 61 % of a core with 1,200 ready jobs
                                #   against 3.6 % at 6000/1m (benchmarks/scheduler_poll.py, docs/timings.md)
force-use-threads: true         # the light `run:` rules (view, morphology_robot) run in a thread of this process; else
                                #   Snakemake spawns a Snakemake for each, which parses the workflow again (4 robot files: 18 s of CPU, 3.4 s)
