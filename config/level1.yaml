# Levels 0 and 1 at full resolution: every healthy and single-failure set of both robots
# (Lizard 1 + 14, Quadropod 1 + 9), all three strategies, 20 runs each, the paper's parameters.
# It overlays config/config.yaml. About an hour on 2 cores (docs/timings.md).
# Run: snakemake --configfile config/level1.yaml
failures:
  levels: [0, 1]
  sample: null                  # every combination, as in the paper
