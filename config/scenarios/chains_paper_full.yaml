# Primitives that chain on the paper's robots at 100 iterations (issue 35): is the Lizard's
# task-based loss with chained learning at the paper's budget (chains_paper.yaml: level 1, m,
# 99.3 % to 79.3 %) the budget's? The Lizard's healthy and level-1 sets (config/level1.yaml),
# strategies r and m: rest and chained at the paper's budget (chains_paper.yaml's, by key)
# beside the chained learner with all 100 PSO iterations (primitives.chained_budget:
# iterations, up to 42,020 and 66,020 simulations a set against 8,004: docs/scenarios.md).
# Only chained_full is computed: 16 learning jobs (r's healthy predefined primitives, m's 15
# task-based sets) and their 30 evaluations.
# Run after chains_paper.yaml, in the same folder:
#   snakemake scenarios --cores 2 --configfile config/level1.yaml config/scenarios/chains_paper_full.yaml
# Outputs: results/comparisons/chains_paper_full/ (docs/scenarios/chains/paper_full/).
robots: [lizard]
strategies: [r, m]  # the morphology study in the same config needs both (a did not lose)
scenarios:
  rest: {}
  chained: {primitives: {start: chained}}
  chained_full: {primitives: {start: chained, chained_budget: iterations}}
