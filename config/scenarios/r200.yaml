# Adaptation or extra optimisation (issue 28)? a starts at r's primitives and runs another 100
# PSO iterations, so a gets 200 in all. Here r's predefined primitives get 200 PSO iterations
# from scratch (r200) beside the evidence study itself (r100: its r, a and m, shared with it), on
# every evidence set. Does a still beat r with the same optimisation budget? (paired.csv:
# r200:r - r100:a)
# Run: snakemake scenarios --cores 2 --configfile config/evidence.yaml config/scenarios/r200.yaml
# Outputs: results/comparisons/r200/{r100,r200}/ and the comparison there (docs/scenarios/r200/).
scenarios:
  r100: {}
  r200: {strategies: [r], pso: {iterations: 200}}
