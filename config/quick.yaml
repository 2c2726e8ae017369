# The quick study: the paper's parameters (config/config.yaml, which this file overlays), but
# a seeded sample of failure sets per level instead of every combination, so the whole study
# finishes in about 35 minutes on 2 cores. Run: snakemake --configfile config/quick.yaml
failures:
  sample: 2                     # failure sets drawn per level and robot (level 0 is always the healthy robot)
