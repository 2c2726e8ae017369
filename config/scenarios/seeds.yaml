# Learning noise (issue 28): how much of a difference between strategies is the learning's
# seed? The Lizard's healthy and 14 level-1 sets, r, a and m at the paper's settings, learned
# and evaluated with three study seeds (the seed drives the PSO and the RRT-MP runs alike).
# seed2015 is the evidence study's own seed: it shares the evidence study's learning and runs.
# Run: snakemake scenarios --cores 2 --configfile config/evidence.yaml config/scenarios/seeds.yaml
# Outputs: results/comparisons/seeds/seed{2015,2016,2017}/ and the comparison there (docs/scenarios/seeds/).
scenarios:
  seed2015: {robots: [lizard], failures: {levels: [0, 1], sample: null}, figures: {fig11: {lizard: "3"}}}
  seed2016: {seed: 2016, robots: [lizard], failures: {levels: [0, 1], sample: null}, figures: {fig11: {lizard: "3"}}}
  seed2017: {seed: 2017, robots: [lizard], failures: {levels: [0, 1], sample: null}, figures: {fig11: {lizard: "3"}}}
