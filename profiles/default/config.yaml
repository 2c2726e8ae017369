# Default command-line settings, used whenever snakemake runs in this directory.
cores: 2
printshellcmds: false
rerun-incomplete: true
keep-going: false
show-failed-logs: true
