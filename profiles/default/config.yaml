# Default command-line settings, used whenever snakemake runs in this directory.
cores: all                      # every core; `--cores 4` limits it (each heavy job takes `threads`)
printshellcmds: false
rerun-incomplete: true
keep-going: true                # independent jobs go on after one fails; the failures are named at the end
show-failed-logs: true
