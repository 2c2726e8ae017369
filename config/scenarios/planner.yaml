# The evidence study with both expansion rules of RRT-MP (issue 25): skip, the default (a node
# whose primitives have all been tried is not picked again), and keep (the planner before it).
# One learning, two evaluations. Run:
#   snakemake scenarios --cores 2 --configfile config/evidence.yaml config/scenarios/planner.yaml
# Outputs: results/comparisons/planner/{skip,keep}/ and the comparison there (docs/scenarios/planner/).
scenarios:
  skip: {rrt: {exhausted: skip}}
  keep: {rrt: {exhausted: keep}}
