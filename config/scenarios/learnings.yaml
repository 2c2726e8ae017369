# Learnings as a dimension of the study (docs/learnings.md): five fresh PSO draws of each robot's
# healthy predefined primitives (study seeds 3001-3005, used by no other study), each evaluated
# with r on every failure set of the full study (config/config.yaml: the Lizard's 470, the
# Quadropod's 130), 20 runs each, scene, K_max and extension unchanged. The planner's runs keep
# the full study's seed (rrt.seed 2015), so the learning draw is the only thing that changes.
# Run it in a folder the published full study was restored into (docs/running.md), so that its
# models and scenes are shared and the study seed's learning is not redone:
#   snakemake scenarios --cores 2 --configfile config/scenarios/learnings.yaml
# Outputs: results/comparisons/learnings/learn{3001..3005}/ and the comparison there.
scenarios:
  learn3001: {seed: 3001, rrt: {seed: 2015}, strategies: [r]}
  learn3002: {seed: 3002, rrt: {seed: 2015}, strategies: [r]}
  learn3003: {seed: 3003, rrt: {seed: 2015}, strategies: [r]}
  learn3004: {seed: 3004, rrt: {seed: 2015}, strategies: [r]}
  learn3005: {seed: 3005, rrt: {seed: 2015}, strategies: [r]}
