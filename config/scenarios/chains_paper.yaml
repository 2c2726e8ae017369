# Primitives that chain, no loss on the paper's robots (issue 35): the Lizard's and the
# Quadropod's healthy and level-1 sets (config/level1.yaml), r, a and m, learned from rest (the
# paper) and chained at the paper's budget (primitives.chained_budget: simulations, the default:
# docs/scenarios.md), and the paper's learning with the
# planner's turned-over test on the whole robot (rrt.turned_over: robot).
# Run: snakemake scenarios --cores 2 --configfile config/level1.yaml config/scenarios/chains_paper.yaml
# Outputs: the comparison results/comparisons/chains_paper/ (docs/scenarios/chains/paper/).
scenarios:
  rest: {}
  rest_robot: {rrt: {turned_over: robot}}
  chained: {primitives: {start: chained}}
