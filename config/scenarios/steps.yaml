# Do the r and a runs that miss (they end 1.2-2.5 module sizes from the goal) miss because a
# primitive's step (3-5 module sizes at tau = 2 s) is coarse against d_goal = 1? The primitives'
# duration cpg.tau 1, 2 (the default) and 3 s, on the Lizard healthy and its 14 level-1 sets,
# r, a and m at the paper's settings. tau changes the learning, so each scenario learns.
# Run: snakemake scenarios --cores 2 --configfile config/scenarios/steps.yaml
# Outputs: results/comparisons/steps/{tau1,tau2,tau3}/ and the comparison there (docs/scenarios/steps/).
robots: [lizard]
failures: {levels: [0, 1], sample: null}
figures: {fig11: {lizard: "3"}}
scenarios:
  tau1: {cpg: {tau: 1.0}}
  tau2: {}
  tau3: {cpg: {tau: 3.0}}
