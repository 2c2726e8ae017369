# The paper's study: Lizard and Quadropod, every failure set with 0-3 broken modules,
# PSO with 20 particles x 100 iterations, RRT-MP with K_max = 150, 20 runs per set and strategy.
# Values marked "paper" are the paper's; every other value carries the reason it was chosen.
# Lengths in the scene, the costs and the planner are in module sizes.

seed: 2015                      # study seed; every job's randomness derives from it (the paper's year)
robots: [lizard, quadropod]     # paper: the failure-recovery study's robots (Fig. 7)
gallery: [lizard, quadropod, dog, sbot]   # robots modelled and drawn (Figs 5, 7, 11); an overlay that sets robots and no gallery draws only its robots
robot_dir: null                 # your own folder of {robot}.yaml files, beside the built-in config/robots (yours win, docs/robots.md); relative to the working directory
threads: 2                      # rollout threads per heavy job (Snakemake threads)
strategies: [r, a, m]           # paper: the three recovery strategies; a subset evaluates (and learns) only those
scenarios: {}                   # named variants of this study, each an overlay (docs/scenarios.md); `snakemake scenarios` runs them

# Random module trees (the `morphology` target, docs/morphology.md): do task-based primitives
# serve shapes that predefined ones cannot? Each robot runs healthy with r and m beside `beside`.
morphology:
  count: 20                     # random robots, rand01 ... rand20; robot k is drawn from (seed, k)
  modules: [5, 14]              # least and most modules: the S-bot's 5 to the Lizard's 14
  seed: 2015                    # the generator's seed; the study seed still seeds learning and planning
  pitch_share: 0.5              # probability that a hinge pitches (else it yaws): the paper's robots mix both
  branching: 0.5                # probability that a module joins any earlier one, not the last: chains and trees alike
  faces: [front, back, left, right, top, bottom]   # every face: legs that hang down (as the Dog's) and modules on top
  beside: [dog, sbot]           # the paper's unusual robots (Figs 5, 11), run beside the random ones

module:
  size: 0.1                     # m; CoSMO modules are ~0.1 m cubes
  mass: 0.25                    # kg; a 0.1 m module with servo, battery and electronics
  gap: 0.04                     # share of the size left between neighbouring halves, so idle neighbours never touch

servo:
  kp: 3.0                       # N m/rad; stiff enough to lift two modules at full amplitude, soft enough for dt below
  kv: 0.1                       # N m s/rad; servo damping, removes joint chatter at contact
  force_limit: 1.0              # N m; a hobby-grade servo's torque under load (Dynamixel AX-12 class)
  range_deg: 90                 # each hinge turns +/-90 degrees
  damping: 0.02                 # N m s/rad; gearbox friction
  armature: 0.01                # kg m^2; gearbox reflected inertia; makes gaits less sensitive to dt

physics:
  timestep: 0.01                # s; dt/2 moves the healthy primitives' end points by little (docs/physics.md)
  integrator: implicitfast      # stable with the servos' velocity damping at this step
  cone: pyramidal               # friction cone; 1.6-1.7x faster than elliptic, same primitives and s-ratios (docs/physics.md, benchmarks/physics_choice.py)
  friction: [1.0, 0.005, 0.0001]   # sliding, torsional, rolling; plastic on a hard floor
  # mujoco: MuJoCo's C rollout, float64, the study's reference; warp: MuJoCo Warp, float32,
  # thousands of worlds on one GPU (config/gpu.yaml), agrees within docs/scaling.md's tolerance
  backend: mujoco

cpg:
  tau: 2.0                      # s; one primitive moves ~3 module sizes: steps fine enough for a 1-size goal
  amplitude: [0.0, 1.0]         # rad; A_i, up to ~57 degrees, inside the +/-90 degree range
  offset: [-0.6, 0.6]           # rad; O_i, lets a joint bend to one side while it oscillates
  frequency: [1.0, 4.0]         # rad/s; w_i, 0.16-0.64 Hz: slow gaits, no hopping (faster ones jump and slide)
  phase: [0.0, 6.283185307179586]   # rad; phi_i, a full cycle

pso:
  particles: 20                 # paper
  iterations: 100               # paper
  inertia: 0.7298               # Clerc & Kennedy (2002) constriction chi; rule (1) alone diverges
  phi1: 1.49618                 # chi * 2.05, cognitive weight (Clerc & Kennedy 2002)
  phi2: 1.49618                 # chi * 2.05, social weight (Clerc & Kennedy 2002)
  vmax: 0.2                     # velocity limit, share of each parameter's range (Eberhart & Shi 2000)

primitives:
  predefined: [left, forward, right, back]   # paper: move-left, move-forward, move-right, move-back
  virtual_goal: 100.0           # module sizes; far enough that D - d measures progress in the direction
  taskbased: 4                  # paper: K = 4 task-based primitives learned together
  # How PSO learns the K primitives together under the hull cost, 20 particles x 100
  # iterations per primitive either way (docs/REPRODUCTION.md, "Task-based learning"):
  # cooperative: x^ split by primitive, one 20-particle swarm per primitive, each particle
  #   scored by the hull of its end point with the other primitives' best (CPSO-S_K, van den
  #   Bergh & Engelbrecht 2004); each swarm searches 4m dimensions, as a predefined one does;
  # single: x^ as one 20-particle swarm in K x 4m dimensions (224 for the Lizard), which
  #   stalls at a third of the hull that the predefined primitives' end points span.
  taskbased_learner: cooperative

failures:
  levels: [0, 1, 2, 3]          # paper: i = 0..3 broken modules, every combination
  sample: null                  # null = every combination (paper); an integer = a seeded sample per level

scene:
  start: {x: 0.0, y: 0.0, yaw: 0.0}   # module sizes, degrees
  goal: {x: 16.0, y: 0.0}       # module sizes (1.6 m, the paper's HW task was ~2 m); behind the wall (Fig. 8)
  obstacles:                    # boxes in module sizes: a wall across the direct line to the goal
    - {x: 10.0, y: 0.0, length: 1.0, width: 2.0, height: 2.0}   # far enough that learning never reaches it; 2 wide: calibrated on r and a (issue 18), 6 wide trapped the trees
  bounds: {x: [0.0, 20.0], y: [-10.0, 10.0]}   # where q_rand is drawn: start to just past the goal, room beside the wall; calibrated, see below

# Calibrated on the baselines only (scripts/calibrate_scene.py, docs/REPRODUCTION.md, "Scene
# calibration"): the healthy robots with r, and the Lizard's level-1 sets with a. Of the scene's
# free constants, only the wall's width moved the a runs' success clearly (88 % of the runs with
# 6 wide, 96 % with 2 wide); goal, bounds, goal_bias and p_random did not, or made it worse.
# With x from -4, a sixth of q_rand fell behind the start and grew the tree away from the goal.
rrt:
  k_max: 150                    # paper
  seed: null                    # the runs' seed; null: the study seed (another draws fresh runs from the same primitives: calibration)
  k_extended: null              # a run that misses the goal by k_max goes on up to here (null: 2 x k_max), for the s-ratio at every budget (budget.csv); k_max's results stay as they are
  d_goal: 1.0                   # paper: 1 module size
  runs: 20                      # paper
  p_random: 0.1                 # p_r; calibrated (0.05-0.5 tried): random CPG settings make short, varied steps, more of them waste iterations
  goal_bias: 0.2                # share of q_rand on the goal; calibrated (0.1-0.35 tried): more traps the tree at the wall, less misses the goal
  goal_on_path: true            # the goal counts when the new edge's pivot passes through it (the robot stops there); false: only its end point
  cache: true                   # re-expanding a node with the same primitive is not simulated again
  exhausted: skip               # q_near passes by nodes whose every primitive is in the tree or infeasible from them (Cheng and LaValle 2002, resolution-complete for finite controls); keep: choose them as any other (the planner before issue 25)
  examples: {quadropod: [2-6]}  # trees saved for Fig. 8 (Quadropod, two broken modules); robots outside `robots` are skipped

figures:
  convergence: 3                # failure sets per robot, beside the healthy one, whose learning curves the supplementary figure draws
  fig11: {quadropod: 2-6, lizard: 3-7, dog: 5-9}   # one failure set per row of Fig. 11; rows of robots outside `robots` are skipped (the Dog's, unless it is a study robot)

# Videos (the `videos` target, modexp.render): the Fig. 8 example plans and the Fig. 11 rows,
# drawn offscreen. Not part of the study: they need an OpenGL backend (docs/videos.md).
render:
  width: 960                    # px; a plan's camera frames start, wall and goal (~20 module sizes): a module stays ~30 px wide
  height: 540                   # px; 16:9, the scene is longer (start to goal) than wide; Fig. 11 panes are half of each
  fps: 25                       # frames per simulated second (real time); a divisor of the physics' 100 Hz, so each frame is a physics state
  hold: 1.0                     # s the last frame stays, so the end pose can be seen before the video loops
  azimuth: 90.0                 # degrees; the camera looks along +y: start left, goal right, as in Fig. 8
  elevation: -55.0              # degrees below the horizon: steep enough that the wall hides little behind it, low enough to see the gait
  margin: 1.1                   # camera distance over the least that shows everything: a little room at the edges
  quality: 6                    # imageio-ffmpeg's 1-10 (H.264 CRF 20): sharp edges on the modules at a few hundred kB per video
  gif: {width: 480, fps: 10}    # the small GIF beside each MP4 (slides, issues): half size, every 2.5th frame, ~1 MB

# Fig. 12 (Sec. V-B): PSO on the "physical" robot from scratch and initialised with the
# simulation's best. The physical robot is the nominal model perturbed (modexp.realitygap).
reality:
  robot: quadropod              # the paper's HW robot in Fig. 13 (which robot Fig. 12 used is not said)
  tau: 30.0                     # s; paper: the distance travelled in 30 s of motion
  trials: 80                    # evaluations on each physical robot: the paper's 80 iterations took ~40 minutes, one 30 s trial each
  update: asynchronous          # PSO on the robot moves a particle right after its own trial, one trial an iteration as the paper's
                                #   timing has it (synchronous: pso.particles trials an iteration, 4 iterations in 80 trials)
  supplement: 0                 # trials of the supplementary long run (docs/fig12/supplement: 1600, 20 particles x 80 synchronous
                                #   iterations, where the robots' optima lie); 0: not run
  nominal_iterations: 100       # the simulation's best: PSO on the nominal model with the paper's budget
  nominal_seeds: 3              # simulation time is cheap: the simulation's best is the best of 3 PSO runs (and the randomised one of 3);
                                #   at tau 30 s 1 of 4 runs of this budget ended at half the others (146.6 vs 242-320 cm, issue 19), so
                                #   3 leave ~2 % for all three poor; the stage with 3 is ~15 min on 2 cores, 4 would be ~17 (REPRODUCTION)
  initialise: personal_bests    # the physical swarm starts at the simulation runs' 20 best final personal bests (the paper's "best
                                #   solutions"): every particle at a good motion, each with its own pull, where one particle at the
                                #   best held the swarm there for 24-36 iterations (issue 19); at tau 2 s both tie (benchmarks/fig12_nominal.py)
  ensemble: 10                  # domain randomisation's worlds (apart from the physical robots): one per iteration in turn, the
                                #   ranking's mean over 10 has a third of one world's spread, for particles x nominal_seeds x 10 rollouts
  seeds: 3                      # physical robots (one perturbation draw each) x PSO seeds, for mean and spread
  reset_time: 0.0               # s per trial beside tau (robot-time axis): none, as the paper's 80 iterations in ~40 min and 25 in ~13 say
  perturbation:                 # relative spreads (normal), or absolute where a unit is given
    mass: 0.1                   # each module half: batteries, cables and screws differ by ~10 %
    friction: 0.2               # the floor: the lab floor's friction is known to ~20 %
    kp: 0.15                    # each servo's gain: hobby servos differ by 10-20 %
    force_limit: 0.15           # each servo's torque limit: with the battery's charge
    delay: 0.03                 # s; command latency of a servo bus at ~30 Hz
    control_noise: 0.02         # rad; servo deadband and quantisation (~1 degree)
    measurement_noise: 0.01     # m; a camera localisation system's error on the position

# Fig. 13 (Sec. V): RRT-MP plans executed on the physical robots of Fig. 12 (the `reality`
# spreads above), open loop and with replanning after each primitive, as the gap grows.
fig13:
  gaps: [1, 2, 4]               # the reality spreads (and the localisation's noise) times 1, 2, 4: Fig. 12 found gap 1 small (<= 2 % lost)
  modes: [open_loop, replanning]
  runs: 20                      # paper: 20 runs per case; run i in the scene is the evaluation's run i (the same plan)
  robots: 3                     # physical robots per robot, as Fig. 12's reality.seeds; run i on robot i mod 3
  heading_noise: 2.0            # degrees at gap 1; a camera localisation system with ~1 cm on the position has ~1-2 degrees on the heading
  max_primitives: 30            # replanning gives up after 30 primitives (60 s at tau 2 s); a plan to the goal is 4-8
  cases:                        # in the study's scene (behind the wall), with the study's primitives
    - {robot: quadropod, strategy: r, broken: none}   # the healthy robots with their predefined primitives
    - {robot: lizard, strategy: r, broken: none}
    - {robot: quadropod, strategy: a, broken: 2-6}    # Fig. 8's example, two broken modules
    - {robot: quadropod, strategy: m, broken: 2-6}
    - {robot: lizard, strategy: a, broken: 3-7}       # Fig. 11's Lizard row, two broken modules
    - {robot: lizard, strategy: m, broken: 3-7}
  task:                         # the paper's hardware run: the Quadropod, its four primitives, ~2 m on the open floor
    robot: quadropod
    goal: {x: 20.0, y: 0.0}     # module sizes: 2 m at module.size 0.1 m, straight ahead (the paper gives only the distance)
    bounds: {x: [0.0, 24.0], y: [-10.0, 10.0]}   # start to just past the goal, as the scene's bounds
