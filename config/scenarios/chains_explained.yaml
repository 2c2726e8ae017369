# Primitives that chain, learning noise on the two robots of "The Dog and rand23, explained"
# (issue 35): every chain of theirs is feasible, yet the Dog misses with r and rand23 with m, and
# chains.yaml's chained learning lifts both (the Dog with r 0 % to 85 %, rand23 with m 15 % to
# 100 %, one study seed). Is that the rule's or the seed's? Rest against chained (at the paper's
# budget), learned and evaluated with three study seeds, as chains_seeds.yaml does for the failing
# shapes. Seed 2015 is chains.yaml's own: those scenarios share its learning and runs by key.
# Run after chains.yaml, in the same folder:
#   snakemake scenarios --cores 2 --configfile config/morphology.yaml config/scenarios/chains_explained.yaml
# Outputs: the comparison results/comparisons/chains_explained/ (docs/scenarios/chains/explained/seeds/).
scenarios:
  rest: &robots
    robots: [dog, rand23]
    robot_dir: [results/morphology/robots]
    strategies: [r, m]
    failures: {levels: [0], sample: null}
  chained: &chained {<<: *robots, primitives: {start: chained}}
  rest_s2016: {<<: *robots, seed: 2016}
  chained_s2016: {<<: *chained, seed: 2016}
  rest_s2017: {<<: *robots, seed: 2017}
  chained_s2017: {<<: *chained, seed: 2017}
