# Default command-line settings, used whenever snakemake runs in this directory.
cores: all                      # every core; `--cores 4` limits it (each heavy job takes `threads`)
printshellcmds: false
rerun-incomplete: true
keep-going: false
show-failed-logs: true
