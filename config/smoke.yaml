# The smoke study: every stage and figure of the workflow on a tiny budget, in a few minutes.
# It overlays config/config.yaml; the numbers are far too small for science, only for tests.
cpg:
  tau: 1.0                      # short primitives, for speed
pso:
  particles: 4
  iterations: 2
failures:
  levels: [0, 1]
  sample: 1
rrt:
  k_max: 8
  runs: 2
reality:
  tau: 2.0
  trials: 4
  nominal_iterations: 2
  seeds: 2
render:
  width: 384                    # small frames and few of them: the videos' tests take seconds
  height: 216
  fps: 10
  hold: 0.5
  gif: {width: 192, fps: 5}
fig13:                          # one scene case and the task, 2 runs on 2 robots, two gap sizes
  gaps: [1, 4]
  runs: 2
  robots: 2
  max_primitives: 3
  cases:
    - {robot: quadropod, strategy: m, broken: 2-6}   # the Fig. 8 example: learned by the smoke study anyway
