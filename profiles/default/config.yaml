# Default command-line settings, used whenever snakemake runs in this directory.
cores: all                      # every core; `--cores 4` limits it (each heavy job takes `threads`)
printshellcmds: false
rerun-incomplete: true
keep-going: true                # independent jobs go on after one fails; the failures are named at the end
show-failed-logs: true
# max-jobs-per-timespan stays Snakemake's 100/1s: a longer timespan polls less (6000/1m: 3.9 % of a core
#   against 57.7 % with 1,200 ready jobs), but each run then waits up to a timespan to exit, as its last
#   re-evaluation timer runs out. Long runs set it (make study, scripts/long_run.sh; docs/timings.md)
force-use-threads: true         # the light `run:` rules (view, morphology_robot) run in a thread of this process; else
                                #   Snakemake spawns a Snakemake for each, which parses the workflow again (4 robot files: 18 s of CPU, 3.4 s)
