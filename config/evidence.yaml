# The paper's evidence at levels 0-3 (issue 18): every level-0 and level-1 set of both robots
# (Lizard 1 + 14, Quadropod 1 + 9) and a seeded sample of 8 sets per robot at each of levels 2
# and 3 (the paper's majority: 455 of the Lizard's 470 sets), strategies r, a and m with 20 runs
# each, the paper's parameters and the calibrated scene of config/config.yaml, which this file
# overlays. Its outputs are committed under docs/evidence (docs/REPRODUCTION.md).
# Run: snakemake --configfile config/evidence.yaml
failures:
  levels: [0, 1, 2, 3]
  sample: [null, null, 8, 8]    # every set at levels 0 and 1; 8 seeded sets per robot at levels 2 and 3
