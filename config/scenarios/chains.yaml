# Primitives that chain (issue 35, docs/REPRODUCTION.md "Primitives that chain"): does learning
# each primitive from the states RRT-MP starts it from (primitives.start: chained) lift the random
# shapes whose primitives turn them over when chained, and does the planner's turned-over test on
# the whole robot (rrt.turned_over: robot) change the picture? The morphology study's 24 random
# robots, 20 more from generators never used (robots 25-44: each robot k is drawn from its own
# generator seeded by (2015, k), so these are shapes nobody has looked at), the Dog and the S-bot,
# all healthy, with r and m, at the paper's settings.
# Chained learning runs at the paper's simulation budget (8,004 a set and stage, the default
# primitives.chained_budget: simulations; docs/scenarios.md). The 100-iteration chained learner
# (up to 42,020 and 66,020 simulations) is config/scenarios/chains_full.yaml.
# Run: snakemake scenarios --cores 2 --configfile config/morphology.yaml config/scenarios/chains.yaml
# Outputs: results/comparisons/chains/{rest,...}/ and the comparison there (docs/scenarios/chains/).
morphology: {count: 44}
scenarios:
  rest: &shapes
    robots: [rand01, rand02, rand03, rand04, rand05, rand06, rand07, rand08, rand09, rand10, rand11, rand12, rand13, rand14, rand15, rand16, rand17, rand18, rand19, rand20, rand21, rand22, rand23, rand24, rand25, rand26, rand27, rand28, rand29, rand30, rand31, rand32, rand33, rand34, rand35, rand36, rand37, rand38, rand39, rand40, rand41, rand42, rand43, rand44, dog, sbot]
    robot_dir: [results/morphology/robots]
    strategies: [r, m]
    failures: {levels: [0], sample: null}
  rest_robot: {<<: *shapes, rrt: {turned_over: robot}}
  chained: {<<: *shapes, primitives: {start: chained}}
  chained_robot: {<<: *shapes, primitives: {start: chained}, rrt: {turned_over: robot}}
