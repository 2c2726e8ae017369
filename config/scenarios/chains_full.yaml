# Primitives that chain at up to five to eight times the paper's budget (issue 35): the chained
# learner with the paper's 100 PSO iterations whatever they cost (primitives.chained_budget:
# iterations), up to 42,020 simulations a set and stage for r's predefined primitives and 66,020
# for m's task-based ones (against 8,004: docs/scenarios.md). It tells whether a miss at the
# paper's budget (chains.yaml's chained, which runs 12-62 iterations) is the budget's, on the
# shapes the issue's target names: the 10 random shapes where r and m both fail from rest
# (docs/morphology), and the Dog. `rest` and `chained` are chains.yaml's (shared by key), so
# only `chained_full` is computed: 22 learning jobs, each about 5-7 times chains.yaml's.
# Run after chains.yaml, in the same folder:
#   snakemake scenarios --cores 2 --configfile config/morphology.yaml config/scenarios/chains_full.yaml
# Outputs: the comparison results/comparisons/chains_full/ (docs/scenarios/chains/full/).
morphology: {count: 44}
scenarios:
  rest: &shapes
    robots: [rand02, rand04, rand05, rand06, rand07, rand10, rand11, rand15, rand18, rand21, dog]
    robot_dir: [results/morphology/robots]
    strategies: [r, m]
    failures: {levels: [0], sample: null}
  chained: {<<: *shapes, primitives: {start: chained}}
  chained_full: {<<: *shapes, primitives: {start: chained, chained_budget: iterations}}
