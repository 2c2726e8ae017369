$schema: "https://json-schema.org/draft/2020-12/schema"
description: modexp study configuration (see config/config.yaml for the reason behind each value)
type: object
additionalProperties: false
definitions:
  range:
    type: array
    items: {type: number}
    minItems: 2
    maxItems: 2
  name:
    type: string
    pattern: "^[a-z0-9_]+$"
properties:
  seed: {type: integer, minimum: 0, default: 2015, description: "study seed; every job's randomness derives from (seed, robot, failure set, strategy, run) (the paper's year)"}
  robots:
    description: "robots of the failure study (paper: lizard, quadropod, Fig. 7); any robot file can be one"
    type: array
    items: {$ref: "#/definitions/name"}
    minItems: 1
    uniqueItems: true
  gallery:
    description: "robots modelled and drawn beside the study robots (Figs 5, 7, 11); an overlay that sets robots and no gallery draws only its robots"
    type: array
    items: {$ref: "#/definitions/name"}
    uniqueItems: true
    default: []
  robot_dir:
    description: "your own folder (or folders) of {robot}.yaml files, searched before the built-in config/robots: a name in both is yours; relative to the working directory"
    type: [string, array, "null"]
    items: {type: string}
    default: null
  threads: {type: integer, minimum: 1, default: 2, description: "rollout threads of each heavy job (Snakemake threads); results do not depend on it"}
  strategies:
    type: array
    items: {enum: [r, a, m]}
    minItems: 1
    uniqueItems: true
    default: [r, a, m]
    description: "the recovery strategies evaluated (r: healthy predefined primitives, a: adapted, m: task-based); Figs 8 and 11 and the learning curves need all three"
  scenarios:
    type: object
    default: {}
    description: "named variants of the study, each a config overlay (docs/scenarios.md): target `scenarios` runs each under results/comparisons/{comparison}/{name}/, sharing every stage output whose key is equal (results/store/)"
    propertyNames: {title: scenario}
    additionalProperties: {}
  comparison:
    type: ["string", "null"]
    pattern: "^[A-Za-z0-9_-]+$"
    default: null
    description: "the folder of the scenarios' comparison, results/comparisons/{comparison}/ (summary, paired, spread, the figure), so that comparisons of several scenario files live side by side; null: the name of the last --configfile that names scenarios (`scenarios` when none does)"
  morphology:
    description: "random module trees (target morphology, docs/morphology.md): each is run healthy with strategies r and m beside the robots of `beside`, under results/morphology/"
    type: object
    additionalProperties: false
    properties:
      count: {type: integer, minimum: 1, default: 20, description: "random robots, named rand01, rand02, ...; robot k is drawn from (seed, k), so another count keeps the first robots"}
      modules:
        description: "[least, most] modules of a random robot, drawn uniformly"
        type: array
        items: {type: integer, minimum: 2}
        minItems: 2
        maxItems: 2
        default: [5, 14]
      seed: {type: integer, minimum: 0, default: 2015, description: "the generator's seed: another seed draws other robots (the study's own seed still seeds learning and planning)"}
      pitch_share: {type: number, minimum: 0, maximum: 1, default: 0.5, description: "probability that a module's hinge pitches (axis across the module, bends up and down in a chain); else it yaws"}
      branching: {type: number, minimum: 0, maximum: 1, default: 0.5, description: "probability that a new module joins any earlier module rather than the one added last: 0 grows chains (snakes), 1 bushy trees"}
      faces:
        description: "the faces a new module may join its parent on (the back face only on the pivot); front, back, left and right alone keep every module on the floor's layer"
        type: array
        items: {enum: [front, back, left, right, top, bottom]}
        minItems: 1
        uniqueItems: true
        default: [front, back, left, right, top, bottom]
      beside:
        description: "robots run beside the random ones, built-in or in robot_dir (the paper's unusual robots, Dog and S-bot, by default)"
        type: array
        items: {$ref: "#/definitions/name"}
        uniqueItems: true
        default: [dog, sbot]
    default: {}
  module:
    description: "the modules: one-hinge cubes of two halves"
    type: object
    additionalProperties: false
    properties:
      size: {type: number, exclusiveMinimum: 0, default: 0.1, description: "module cube size (m); CoSMO modules are ~0.1 m cubes"}
      mass: {type: number, exclusiveMinimum: 0, default: 0.25, description: "module mass (kg): a 0.1 m module with servo, battery and electronics"}
      gap: {type: number, minimum: 0, exclusiveMaximum: 0.5, default: 0.04, description: "share of the size left between neighbouring halves, so idle neighbours never touch"}
    default: {}
  servo:
    description: "the position servo of each hinge"
    type: object
    additionalProperties: false
    properties:
      kp: {type: number, exclusiveMinimum: 0, default: 3.0, description: "gain (N m/rad): stiff enough to lift two modules at full amplitude, soft enough for the timestep"}
      kv: {type: number, minimum: 0, default: 0.1, description: "servo damping (N m s/rad); removes joint chatter at contact"}
      force_limit: {type: number, exclusiveMinimum: 0, default: 1.0, description: "torque limit (N m): a hobby-grade servo's torque under load (Dynamixel AX-12 class)"}
      range_deg: {type: number, exclusiveMinimum: 0, maximum: 180, default: 90, description: "each hinge turns +/- this many degrees"}
      damping: {type: number, minimum: 0, default: 0.02, description: "gearbox friction (N m s/rad)"}
      armature: {type: number, minimum: 0, default: 0.01, description: "gearbox reflected inertia (kg m^2); makes gaits less sensitive to the timestep"}
    default: {}
  physics:
    description: "MuJoCo's options and the physics backend"
    type: object
    additionalProperties: false
    properties:
      timestep: {type: number, exclusiveMinimum: 0, maximum: 0.05, default: 0.01, description: "MuJoCo timestep (s); dt/2 moves the healthy primitives' end points by little (docs/physics.md)"}
      integrator: {enum: [Euler, RK4, implicit, implicitfast], default: implicitfast, description: "MuJoCo integrator; implicitfast is stable with the servos' velocity damping at this step"}
      cone: {enum: [pyramidal, elliptic], default: pyramidal, description: "MuJoCo's friction cone: pyramidal (MuJoCo's default, 1.5-1.7x faster) or elliptic; chosen by evidence (docs/physics.md)"}
      friction:
        description: "sliding, torsional and rolling friction: plastic on a hard floor"
        type: array
        items: {type: number, minimum: 0}
        minItems: 3
        maxItems: 3
        default: [1.0, 0.005, 0.0001]
      backend: {enum: [mujoco, warp], default: mujoco, description: "mujoco: MuJoCo's C rollout, float64, the study's reference; warp: MuJoCo Warp, float32, thousands of worlds on one GPU (docs/scaling.md)"}
    default: {}
  cpg:
    description: "the sine CPG per joint, a_i(t) = A_i sin(w_i t + phi_i) + O_i: the bounds PSO searches"
    type: object
    additionalProperties: false
    properties:
      tau: {type: number, exclusiveMinimum: 0, default: 2.0, description: "duration of one primitive (s); one primitive moves ~3 module sizes, steps fine enough for a 1-size goal"}
      amplitude: {$ref: "#/definitions/range", default: [0.0, 1.0], description: "bounds of A_i (rad): up to ~57 degrees, inside the hinge range"}
      offset: {$ref: "#/definitions/range", default: [-0.6, 0.6], description: "bounds of O_i (rad): lets a joint bend to one side while it oscillates"}
      frequency: {$ref: "#/definitions/range", default: [1.0, 4.0], description: "bounds of w_i (rad/s): 0.16-0.64 Hz, slow gaits without hopping (faster ones jump and slide)"}
      phase: {$ref: "#/definitions/range", default: [0.0, 6.283185307179586], description: "bounds of phi_i (rad): a full cycle"}
    default: {}
  pso:
    description: "Particle Swarm Optimisation, rule (1) with constriction"
    type: object
    additionalProperties: false
    properties:
      particles: {type: integer, minimum: 1, default: 20, description: "particles per swarm (paper: 20)"}
      iterations: {type: integer, minimum: 1, default: 100, description: "iterations per swarm (paper: 100)"}
      inertia: {type: number, minimum: 0, maximum: 1, default: 0.7298, description: "Clerc & Kennedy (2002) constriction chi; rule (1) alone diverges"}
      phi1: {type: number, minimum: 0, default: 1.49618, description: "cognitive weight, chi x 2.05 (Clerc & Kennedy 2002)"}
      phi2: {type: number, minimum: 0, default: 1.49618, description: "social weight, chi x 2.05 (Clerc & Kennedy 2002)"}
      vmax: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.2, description: "velocity limit, share of each parameter's range (Eberhart & Shi 2000)"}
    default: {}
  primitives:
    description: "the motion primitives learned per robot and failure set"
    type: object
    additionalProperties: false
    properties:
      predefined:
        description: "the predefined primitives (paper: move-left, move-forward, move-right, move-back)"
        type: array
        items: {enum: [left, forward, right, back]}
        minItems: 1
        uniqueItems: true
        default: [left, forward, right, back]
      virtual_goal: {type: number, exclusiveMinimum: 0, default: 100.0, description: "distance of the virtual goal of the cost D - d (module sizes): far enough that D - d measures progress in the direction"}
      taskbased: {type: integer, minimum: 3, default: 4, description: "K, the task-based primitives learned together (paper: 4; a hull needs 3 end points)"}   # a hull needs 3 end points
      taskbased_learner: {enum: [cooperative, single], default: cooperative, description: "how PSO learns the K primitives together under the hull cost: cooperative (one 20-particle swarm per primitive, CPSO-S_K) or single (one swarm over all K x 4m parameters, which stalls at a third of the hull); the same simulations either way"}
      start: {enum: [rest, chained], default: rest, description: "where a candidate primitive is scored from, for all three learners: rest, one run from the rest pose (paper); chained, also from the states RRT-MP starts it from, its own end and the other primitives' ends (two-step chains), each learner's cost measured from each such start (D - d towards a virtual goal placed from it, or the hull of the set's end points from it) and averaged over the rest pose and those starts; its own run infeasible from rest is the worst cost (paper), any other infeasible run ends where it started (D - d 0, its end point the start's). Up to 420 (predefined, adapted), 660 (cooperative task-based) or 400 (single) simulations per PSO iteration at the paper's 4 primitives and 20 particles instead of 80: see chained_budget (docs/scenarios.md)"}
      chained_budget: {enum: [simulations, iterations], default: simulations, description: "with start chained: simulations, PSO iterations (up to pso.iterations, at least one) while the next at its most stays within the paper learner's simulations for the set (particles x iterations per primitive + the result's: 8,004), so a chained set costs at most what a set from rest costs; iterations, pso.iterations whatever they cost (up to 42,020 predefined, 66,020 task-based at the paper's settings)"}
    default: {}
  failures:
    description: "the failure sets: which joints are stuck"
    type: object
    additionalProperties: false
    properties:
      levels:
        description: "numbers of broken modules (paper: 0-3, every combination; at most the robot's modules less one)"
        type: array
        items: {type: integer, minimum: 0}
        minItems: 1
        uniqueItems: true
        default: [0, 1, 2, 3]
      sample:
        description: "null: every combination (paper); n: a seeded sample of n sets per level; a list: one sample size per level (null: every set of that level)"
        oneOf: [{type: [integer, "null"], minimum: 1}, {type: array, items: {type: [integer, "null"], minimum: 1}}]
        default: null
    default: {}
  scene:
    description: "the failure-recovery scene, in module sizes"
    type: object
    additionalProperties: false
    required: [start, goal, bounds]
    properties:
      start:
        description: "where the robot starts"
        type: object
        additionalProperties: false
        required: [x, y]
        properties:
          x: {type: number, description: "start x (module sizes)"}
          y: {type: number, description: "start y (module sizes)"}
          yaw: {type: number, default: 0.0, description: "start heading (degrees)"}
      goal:
        description: "the goal, behind the wall (Fig. 8)"
        type: object
        additionalProperties: false
        required: [x, y]
        properties:
          x: {type: number, description: "goal x (module sizes; 16 = 1.6 m, the paper's hardware task was ~2 m)"}
          y: {type: number, description: "goal y (module sizes)"}
      obstacles:
        description: "boxes in module sizes: a wall across the direct line to the goal, far enough that learning never reaches it"
        type: array
        default: []
        items:
          type: object
          additionalProperties: false
          required: [x, y, length, width]
          properties:
            x: {type: number, description: "box centre x (module sizes)"}
            y: {type: number, description: "box centre y (module sizes)"}
            length: {type: number, exclusiveMinimum: 0, description: "box size along x (module sizes)"}
            width: {type: number, exclusiveMinimum: 0, description: "box size along y (module sizes)"}
            height: {type: number, exclusiveMinimum: 0, default: 2.0, description: "box height (module sizes)"}
      bounds:
        description: "where RRT-MP draws q_rand: start to just past the goal, room beside the wall (calibrated, docs/physics.md)"
        type: object
        additionalProperties: false
        required: [x, y]
        properties:
          x: {$ref: "#/definitions/range", description: "x range of q_rand (module sizes)"}
          y: {$ref: "#/definitions/range", description: "y range of q_rand (module sizes)"}
  rrt:
    description: "the RRT-MP planner (Algorithm 1), calibrated so that the healthy robots reach the goal in 20 of 20 runs with strategy r"
    type: object
    additionalProperties: false
    properties:
      k_max: {type: integer, minimum: 1, default: 150, description: "iterations per run, K_max (paper: 150)"}
      seed: {type: [integer, "null"], minimum: 0, default: null, description: "seed of the runs' randomness (null: the study seed); another seed draws fresh runs from the same learned primitives, rerunning only the evaluation"}
      k_extended: {type: [integer, "null"], minimum: 1, default: null, description: "RRT-MP runs go on past k_max up to this many iterations (null: 2 x k_max), for the s-ratio at every budget"}
      d_goal: {type: number, exclusiveMinimum: 0, default: 1.0, description: "goal radius (module sizes; paper: 1)"}
      runs: {type: integer, minimum: 1, default: 20, description: "runs per failure set and strategy (paper: 20)"}
      p_random: {type: number, minimum: 0, maximum: 1, default: 0.1, description: "p_r of Algorithm 1, the share of random CPG settings; calibrated (0.05-0.5 tried): they make short, varied steps, more of them waste iterations"}
      goal_bias: {type: number, minimum: 0, maximum: 1, default: 0.2, description: "share of q_rand placed on the goal; calibrated (0.1-0.35 tried): more traps the tree at the wall, less misses the goal"}
      goal_on_path: {type: boolean, default: true, description: "true: the goal counts when the new edge's pivot passes through the goal region, and the plan's last primitive is cut there; false: only where the primitive ends, as Algorithm 1 is written"}
      cache: {type: boolean, default: true, description: "do not simulate a node's expansion with the same primitive twice (plans are identical either way)"}
      exhausted: {enum: [skip, keep], default: skip, description: "skip: q_near (goal-biased draws included) is the nearest node that is not exhausted, one with a primitive neither in the tree from it nor infeasible from it (Cheng and LaValle, ICRA 2002: resolution-complete for a finite set of controls); when all are, the nearest of all; keep: exhausted nodes are chosen as any other (the planner before issue 25). Random CPG settings (p_random) apply to the node chosen either way"}
      turned_over: {enum: [pivot, robot], default: pivot, description: "when an edge counts as turned over (infeasible): pivot, the pivot module's up axis below horizontal at some step (the paper's pivot, and learning's test); robot, the whole robot: the mass-weighted mean over its bodies of the axis that pointed up at rest below horizontal at some step (on a random module tree the pivot can be a chain's end that a gait tips while the robot stands; docs/physics.md)"}
      examples:
        description: "failure sets per robot whose trees Fig. 8 draws (always evaluated; robots outside robots are skipped)"
        type: object
        propertyNames: {$ref: "#/definitions/name"}
        additionalProperties: {type: array, items: {type: string}}
        default: {}
    default: {}
  figures:
    description: "what the figures draw beyond the study's tables"
    type: object
    additionalProperties: false
    properties:
      fig11:
        description: "one failure set per robot row of Fig. 11 (rows of robots outside robots are skipped)"
        type: object
        propertyNames: {$ref: "#/definitions/name"}
        additionalProperties: {type: string}
        default: {}
      convergence: {type: integer, minimum: 0, default: 3, description: "failure sets per robot, beside the healthy one, whose learning curves the supplementary figure draws"}
    default: {}
  render:
    description: "videos (target videos, not in all): the Fig. 8 example plans and the Fig. 11 rows, drawn offscreen (docs/videos.md)"
    type: object
    additionalProperties: false
    properties:
      width: {type: integer, minimum: 64, multipleOf: 4, default: 960, description: "frame width (px; multiples of 4; Fig. 11 panes are half of it): a module stays ~30 px wide"}
      height: {type: integer, minimum: 64, multipleOf: 4, default: 540, description: "frame height (px; multiples of 4; 16:9 with the width)"}
      fps: {type: number, exclusiveMinimum: 0, default: 25, description: "frames per simulated second (real time); a divisor of the physics' 100 Hz, so each frame is a physics state"}
      hold: {type: number, minimum: 0, default: 1.0, description: "seconds the last frame stays, so the end pose can be seen before the video loops"}
      azimuth: {type: number, default: 90.0, description: "camera direction (degrees); 90 looks along +y: start left, goal right, as in Fig. 8"}
      elevation: {type: number, minimum: -90, maximum: -5, default: -55.0, description: "camera angle below the horizon (degrees): steep enough that the wall hides little, low enough to see the gait"}
      margin: {type: number, minimum: 1, default: 1.1, description: "camera distance over the least that shows everything: a little room at the edges"}
      quality: {type: number, minimum: 1, maximum: 10, default: 6, description: "imageio-ffmpeg's H.264 quality (1-10; 6 is CRF 20): sharp module edges at a few hundred kB per video"}
      gif:
        description: "the small GIF beside each MP4 (slides, issues)"
        type: object
        additionalProperties: false
        properties:
          width: {type: integer, minimum: 16, multipleOf: 2, default: 480, description: "GIF width (px)"}
          fps: {type: number, exclusiveMinimum: 0, default: 10, description: "GIF frames per simulated second"}
        default: {}
    default: {}
  reality:
    description: "Fig. 12 (Sec. V-B): PSO on the physical robot, a perturbed simulation, from scratch, from the simulation's best and (beyond the paper) from a domain-randomised simulation's best"
    type: object
    additionalProperties: false
    properties:
      robot: {$ref: "#/definitions/name", default: quadropod, description: "the physical robot (the paper's hardware robot in Fig. 13; which one Fig. 12 used is not said)"}
      tau: {type: number, exclusiveMinimum: 0, default: 30.0, description: "seconds of motion whose travelled distance is the cost (paper: 30)"}
      trials: {type: integer, minimum: 1, default: 80, description: "evaluations (trials of tau) on each physical robot: the paper's 80 iterations took ~40 minutes, one 30 s trial each"}
      update: {enum: [asynchronous, synchronous], default: asynchronous, description: "PSO on the robot: asynchronous, a particle moves right after its own trial (one trial an iteration, as the paper's timing has it); synchronous, the whole swarm (pso.particles trials) an iteration, trials a multiple of it"}
      supplement: {type: integer, minimum: 0, default: 0, description: "trials of the supplementary long run, synchronous (docs/fig12/supplement: 1600, 20 particles x 80 iterations, where the physical robots' optima lie): results/figures/fig12_supplement.png; 0: not run"}
      nominal_iterations: {type: integer, minimum: 1, default: 100, description: "PSO iterations of each simulation run for the simulation's best (the paper's budget)"}
      nominal_seeds: {type: integer, minimum: 1, default: 3, description: "PSO runs in simulation, nominal and randomised each; the simulation's best is the best of them, as one run can end at half what others find (issue 19: 1 of 4 runs at tau 30 s); 3 make all three poor unlikely (~2 %) and keep the stage within 20 minutes on 2 cores"}
      initialise: {enum: [best, personal_bests], default: personal_bests, description: "the physical swarm's start: personal_bests, the simulation runs' best final personal bests, one per particle (the paper's \"best solutions\"); best, one particle at the simulation's best and the rest random, which held the swarm there for 24-36 iterations (issue 19); the two tie at tau 2 s"}
      ensemble: {type: integer, minimum: 1, default: 10, description: "perturbed worlds of the domain-randomised simulation, drawn apart from the physical robots: each PSO iteration runs in one in turn, and the runs' personal bests are ranked by their mean over all"}
      seeds: {type: integer, minimum: 1, default: 3, description: "physical robots (one perturbation draw each) x PSO seeds, for mean and spread"}
      reset_time: {type: number, minimum: 0, default: 0.0, description: "seconds per trial beside tau on the robot-time axis: none, as the paper's 80 iterations in ~40 minutes and 25 in ~13 say"}
      perturbation:
        description: "the physical robot: normal relative spreads, or absolute where a unit is given"
        type: object
        additionalProperties: false
        properties:
          mass: {type: number, minimum: 0, default: 0.1, description: "relative spread of each module half's mass: batteries, cables and screws differ by ~10 %"}
          friction: {type: number, minimum: 0, default: 0.2, description: "relative spread of the floor friction: known to ~20 %"}
          kp: {type: number, minimum: 0, default: 0.15, description: "relative spread of each servo's gain: hobby servos differ by 10-20 %"}
          force_limit: {type: number, minimum: 0, default: 0.15, description: "relative spread of each servo's torque limit, with the battery's charge"}
          delay: {type: number, minimum: 0, default: 0.03, description: "control delay (s): command latency of a servo bus at ~30 Hz"}
          control_noise: {type: number, minimum: 0, default: 0.02, description: "command noise (rad): servo deadband and quantisation (~1 degree)"}
          measurement_noise: {type: number, minimum: 0, default: 0.01, description: "localisation noise (m): a camera localisation system's error on the position"}
        default: {}
    default: {}
  fig13:
    description: "Fig. 13 (Sec. V): RRT-MP plans executed on the physical robots of Fig. 12 (reality), open loop and with replanning, against the size of the reality gap (modexp.fig13)"
    type: object
    additionalProperties: false
    properties:
      gaps: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1, default: [1, 2, 4], description: "sizes of the reality gap: reality.perturbation's spreads, the control delay and the localisation's noise (with fig13.heading_noise) times each; 1 is Fig. 12's physical robot"}
      modes: {type: array, items: {enum: [open_loop, replanning]}, minItems: 1, uniqueItems: true, default: [open_loop, replanning], description: "open_loop: the plan made in simulation runs primitive after primitive on the robot; replanning: after each primitive RRT-MP plans again from the measured pose"}
      runs: {type: integer, minimum: 1, default: 20, description: "runs per case, gap size and mode (paper: 20 per failure set and strategy); run i is the evaluation's run i in the study's scene"}
      robots: {type: integer, minimum: 1, default: 3, description: "physical robots per robot and scene, drawn as Fig. 12 draws them (one seed a robot); run i runs on robot i mod robots"}
      heading_noise: {type: number, minimum: 0, default: 2.0, description: "degrees; the localisation system's error on the heading at gap 1 (a camera system that finds the position to ~1 cm finds the heading to ~1-2 degrees)"}
      max_primitives: {type: integer, minimum: 1, default: 30, description: "replanning: the primitives a run may execute before it stops (a plan to the goal is 4-8)"}
      cases:
        description: "robot, strategy and failure set of each case, planned in the study's scene with the study's primitives (the rule learns what it needs)"
        type: array
        items:
          type: object
          additionalProperties: false
          required: [robot, strategy, broken]
          properties:
            robot: {$ref: "#/definitions/name", description: "a robot of the study (robots): a case of a robot the study does not run is skipped, as Figs 8 and 11 follow the study; a robot with no file is refused"}
            strategy: {enum: [r, a, m], description: "which primitives it plans with"}
            broken: {type: string, description: "failure set name: none, 3, 2-6"}
        default:
          - {robot: quadropod, strategy: r, broken: none}
          - {robot: lizard, strategy: r, broken: none}
      task:
        description: "the paper's hardware task (Fig. 13): the robot with its healthy predefined primitives to a goal on the open floor; null: not run"
        type: [object, "null"]
        additionalProperties: false
        required: [robot, goal, bounds]
        properties:
          robot: {$ref: "#/definitions/name", default: quadropod, description: "the paper's Quadropod"}
          goal:
            description: "the goal from the scene's start, module sizes"
            type: object
            additionalProperties: false
            required: [x, y]
            properties:
              x: {type: number, description: "goal x (module sizes; 20 = 2 m at module.size 0.1 m)"}
              y: {type: number, description: "goal y (module sizes)"}
          bounds:
            description: "where RRT-MP draws q_rand on the open floor"
            type: object
            additionalProperties: false
            required: [x, y]
            properties:
              x: {$ref: "#/definitions/range", description: "x range of q_rand (module sizes)"}
              y: {$ref: "#/definitions/range", description: "y range of q_rand (module sizes)"}
        default: null
    default: {}
required: [robots, scene]
