# Primitives that chain at up to five to eight times the paper's budget (issue 35): the chained
# learner with the paper's 100 PSO iterations whatever they cost (primitives.chained_budget:
# iterations), up to 42,020 simulations a set and stage for r's predefined primitives and 66,020
# for m's task-based ones (against 8,004: docs/scenarios.md), on the shapes of
# config/scenarios/chains.yaml. It tells whether a miss at the paper's budget (chains.yaml's
# chained) is the budget's. Its `rest` is chains.yaml's (shared by key).
# Run after chains.yaml, in the same folder:
#   snakemake scenarios --cores 2 --configfile config/morphology.yaml config/scenarios/chains_full.yaml
# Outputs: the comparison results/comparisons/chains_full/ (docs/scenarios/chains/full/).
morphology: {count: 44}
scenarios:
  rest: &shapes
    robots: [rand01, rand02, rand03, rand04, rand05, rand06, rand07, rand08, rand09, rand10, rand11, rand12, rand13, rand14, rand15, rand16, rand17, rand18, rand19, rand20, rand21, rand22, rand23, rand24, rand25, rand26, rand27, rand28, rand29, rand30, rand31, rand32, rand33, rand34, rand35, rand36, rand37, rand38, rand39, rand40, rand41, rand42, rand43, rand44, dog, sbot]
    robot_dir: [results/morphology/robots]
    strategies: [r, m]
    failures: {levels: [0], sample: null}
  chained_full: {<<: *shapes, primitives: {start: chained, chained_budget: iterations}}
