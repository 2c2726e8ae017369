# Primitives that chain, learning noise (issue 35): the 10 random shapes where both r and m fail
# with the paper's rest rule (docs/morphology), rest against chained (at the paper's budget, as
# config/scenarios/chains.yaml), learned and evaluated with three study seeds. Seed 2015 is
# chains.yaml's own: those scenarios share its learning and runs by key.
# Run after chains.yaml, in the same folder:
#   snakemake scenarios --cores 2 --configfile config/morphology.yaml config/scenarios/chains_seeds.yaml
# Outputs: the comparison results/comparisons/chains_seeds/ (docs/scenarios/chains/seeds/).
scenarios:
  rest: &shapes
    robots: [rand02, rand04, rand05, rand06, rand07, rand10, rand11, rand15, rand18, rand21]
    robot_dir: [results/morphology/robots]
    strategies: [r, m]
    failures: {levels: [0], sample: null}
  chained: &chained {<<: *shapes, primitives: {start: chained}}
  rest_s2016: {<<: *shapes, seed: 2016}
  chained_s2016: {<<: *chained, seed: 2016}
  rest_s2017: {<<: *shapes, seed: 2017}
  chained_s2017: {<<: *chained, seed: 2017}
