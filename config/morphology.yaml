# The morphology study (issue 24, docs/morphology.md): do task-based primitives serve shapes that
# predefined ones cannot? 24 random module trees of 5 to 14 modules, each run healthy with
# strategies r and m beside the Dog and the S-bot, at the paper's settings (config/config.yaml:
# PSO 20 x 100, RRT-MP K_max 150 and 20 runs, the same scene).
# Run: snakemake morphology --cores 2 --configfile config/morphology.yaml
# (outputs under results/morphology/; the committed ones in docs/morphology/)
morphology:
  count: 24                     # at least 20 shapes, so that a share of them has a useful 95 % interval
  modules: [5, 14]              # the S-bot's 5 to the Lizard's 14 modules
  seed: 2015                    # another seed draws other robots
  pitch_share: 0.5              # pitch and yaw hinges alike, as the paper's robots mix them
  branching: 0.5                # chains and trees alike
  faces: [front, back, left, right, top, bottom]   # legs that hang down, as the Dog's, and modules on top
  beside: [dog, sbot]           # the paper's unusual robots (Figs 5, 11)
