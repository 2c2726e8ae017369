# The planner's baselines on fresh seeds (issue 25), today's rule (keep) beside the
# exhausted-node rule (skip): the healthy robots with strategy r, 200 runs each, and the
# Lizard's 14 level-1 sets with strategy a, 20 runs each, on two seeds per case. Only the
# evaluation runs: rrt.seed draws fresh runs from the study's learned primitives (seed 2015).
# Run: snakemake scenarios --cores 2 --configfile config/evidence.yaml config/scenarios/baselines.yaml
# (the evidence study's levels 0-1 learning serves it; docs/scenarios/baselines, docs/REPRODUCTION.md)
scenarios:
  lizard-r-keep-13: {robots: [lizard], strategies: [r], failures: {levels: [0], sample: null}, rrt: {runs: 200, seed: 13, exhausted: keep}}
  lizard-r-skip-13: {robots: [lizard], strategies: [r], failures: {levels: [0], sample: null}, rrt: {runs: 200, seed: 13, exhausted: skip}}
  lizard-r-keep-14: {robots: [lizard], strategies: [r], failures: {levels: [0], sample: null}, rrt: {runs: 200, seed: 14, exhausted: keep}}
  lizard-r-skip-14: {robots: [lizard], strategies: [r], failures: {levels: [0], sample: null}, rrt: {runs: 200, seed: 14, exhausted: skip}}
  quadropod-r-keep-13: {robots: [quadropod], strategies: [r], failures: {levels: [0], sample: null}, rrt: {runs: 200, seed: 13, exhausted: keep}}
  quadropod-r-skip-13: {robots: [quadropod], strategies: [r], failures: {levels: [0], sample: null}, rrt: {runs: 200, seed: 13, exhausted: skip}}
  quadropod-r-keep-14: {robots: [quadropod], strategies: [r], failures: {levels: [0], sample: null}, rrt: {runs: 200, seed: 14, exhausted: keep}}
  quadropod-r-skip-14: {robots: [quadropod], strategies: [r], failures: {levels: [0], sample: null}, rrt: {runs: 200, seed: 14, exhausted: skip}}
  lizard-a-keep-11: {robots: [lizard], strategies: [a], failures: {levels: [1], sample: null}, rrt: {seed: 11, exhausted: keep}}
  lizard-a-skip-11: {robots: [lizard], strategies: [a], failures: {levels: [1], sample: null}, rrt: {seed: 11, exhausted: skip}}
  lizard-a-keep-12: {robots: [lizard], strategies: [a], failures: {levels: [1], sample: null}, rrt: {seed: 12, exhausted: keep}}
  lizard-a-skip-12: {robots: [lizard], strategies: [a], failures: {levels: [1], sample: null}, rrt: {seed: 12, exhausted: skip}}
