# The S-bot claim (paper Sec. IV-B): single side modules make straight forward and back motions
# hard for the S-bot, rotations easy, so task-based primitives should serve it better than the
# predefined ones. The healthy S-bot with r, a and m, 20 runs each, the paper's parameters.
# It overlays config/config.yaml. Run: snakemake --configfile config/sbot.yaml
robots: [sbot]
failures:
  levels: [0]                   # the healthy robot only
