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
  seed: {type: integer, minimum: 0, default: 2015}
  robots:
    type: array
    items: {$ref: "#/definitions/name"}
    minItems: 1
    uniqueItems: true
  gallery:
    type: array
    items: {$ref: "#/definitions/name"}
    uniqueItems: true
    default: []
  robot_dir: {type: string, default: config/robots}
  threads: {type: integer, minimum: 1, default: 2}
  shard: {type: integer, minimum: 1, default: 10}
  module:
    type: object
    additionalProperties: false
    properties:
      size: {type: number, exclusiveMinimum: 0, default: 0.1}
      mass: {type: number, exclusiveMinimum: 0, default: 0.25}
      gap: {type: number, minimum: 0, exclusiveMaximum: 0.5, default: 0.04}
    default: {}
  servo:
    type: object
    additionalProperties: false
    properties:
      kp: {type: number, exclusiveMinimum: 0, default: 3.0}
      kv: {type: number, minimum: 0, default: 0.1}
      force_limit: {type: number, exclusiveMinimum: 0, default: 1.0}
      range_deg: {type: number, exclusiveMinimum: 0, maximum: 180, default: 90}
      damping: {type: number, minimum: 0, default: 0.02}
      armature: {type: number, minimum: 0, default: 0.01}
    default: {}
  physics:
    type: object
    additionalProperties: false
    properties:
      timestep: {type: number, exclusiveMinimum: 0, maximum: 0.05, default: 0.01}
      integrator: {enum: [Euler, RK4, implicit, implicitfast], default: implicitfast}
      cone: {enum: [pyramidal, elliptic], default: pyramidal}
      friction:
        type: array
        items: {type: number, minimum: 0}
        minItems: 3
        maxItems: 3
        default: [1.0, 0.005, 0.0001]
      backend: {enum: [mujoco, warp], default: mujoco}
    default: {}
  cpg:
    type: object
    additionalProperties: false
    properties:
      tau: {type: number, exclusiveMinimum: 0, default: 2.0}
      amplitude: {$ref: "#/definitions/range", default: [0.0, 1.0]}
      offset: {$ref: "#/definitions/range", default: [-0.6, 0.6]}
      frequency: {$ref: "#/definitions/range", default: [1.0, 4.0]}
      phase: {$ref: "#/definitions/range", default: [0.0, 6.283185307179586]}
    default: {}
  pso:
    type: object
    additionalProperties: false
    properties:
      particles: {type: integer, minimum: 1, default: 20}
      iterations: {type: integer, minimum: 1, default: 100}
      inertia: {type: number, minimum: 0, maximum: 1, default: 0.7298}
      phi1: {type: number, minimum: 0, default: 1.49618}
      phi2: {type: number, minimum: 0, default: 1.49618}
      vmax: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.2}
    default: {}
  primitives:
    type: object
    additionalProperties: false
    properties:
      predefined:
        type: array
        items: {enum: [left, forward, right, back]}
        minItems: 1
        uniqueItems: true
        default: [left, forward, right, back]
      virtual_goal: {type: number, exclusiveMinimum: 0, default: 100.0}
      taskbased: {type: integer, minimum: 3, default: 4}   # a hull needs 3 end points
      taskbased_learner: {enum: [cooperative, single], default: cooperative}
    default: {}
  failures:
    type: object
    additionalProperties: false
    properties:
      levels:
        type: array
        items: {type: integer, minimum: 0}
        minItems: 1
        uniqueItems: true
        default: [0, 1, 2, 3]
      sample: {type: [integer, "null"], minimum: 1, default: null}
    default: {}
  scene:
    type: object
    additionalProperties: false
    required: [start, goal, bounds]
    properties:
      start:
        type: object
        additionalProperties: false
        required: [x, y]
        properties:
          x: {type: number}
          y: {type: number}
          yaw: {type: number, default: 0.0}
      goal:
        type: object
        additionalProperties: false
        required: [x, y]
        properties:
          x: {type: number}
          y: {type: number}
      obstacles:
        type: array
        default: []
        items:
          type: object
          additionalProperties: false
          required: [x, y, length, width]
          properties:
            x: {type: number}
            y: {type: number}
            length: {type: number, exclusiveMinimum: 0}
            width: {type: number, exclusiveMinimum: 0}
            height: {type: number, exclusiveMinimum: 0, default: 2.0}
      bounds:
        type: object
        additionalProperties: false
        required: [x, y]
        properties:
          x: {$ref: "#/definitions/range"}
          y: {$ref: "#/definitions/range"}
  rrt:
    type: object
    additionalProperties: false
    properties:
      k_max: {type: integer, minimum: 1, default: 150}
      d_goal: {type: number, exclusiveMinimum: 0, default: 1.0}
      runs: {type: integer, minimum: 1, default: 20}
      p_random: {type: number, minimum: 0, maximum: 1, default: 0.1}
      goal_bias: {type: number, minimum: 0, maximum: 1, default: 0.2}
      goal_on_path: {type: boolean, default: true}
      cache: {type: boolean, default: true}
      examples:
        type: object
        propertyNames: {$ref: "#/definitions/name"}
        additionalProperties: {type: array, items: {type: string}}
        default: {}
    default: {}
  figures:
    type: object
    additionalProperties: false
    properties:
      fig11:
        type: object
        propertyNames: {$ref: "#/definitions/name"}
        additionalProperties: {type: string}
        default: {}
      convergence: {type: integer, minimum: 0, default: 3}
    default: {}
  render:
    type: object
    additionalProperties: false
    properties:
      width: {type: integer, minimum: 64, multipleOf: 4, default: 960}
      height: {type: integer, minimum: 64, multipleOf: 4, default: 540}
      fps: {type: number, exclusiveMinimum: 0, default: 25}
      hold: {type: number, minimum: 0, default: 1.0}
      azimuth: {type: number, default: 90.0}
      elevation: {type: number, minimum: -90, maximum: -5, default: -55.0}
      margin: {type: number, minimum: 1, default: 1.1}
      quality: {type: number, minimum: 1, maximum: 10, default: 6}
      gif:
        type: object
        additionalProperties: false
        properties:
          width: {type: integer, minimum: 16, multipleOf: 2, default: 480}
          fps: {type: number, exclusiveMinimum: 0, default: 10}
        default: {}
    default: {}
  reality:
    type: object
    additionalProperties: false
    properties:
      robot: {$ref: "#/definitions/name", default: quadropod}
      tau: {type: number, exclusiveMinimum: 0, default: 30.0}
      iterations: {type: integer, minimum: 1, default: 80}
      nominal_iterations: {type: integer, minimum: 1, default: 100}
      nominal_seeds:
        type: integer
        minimum: 1
        default: 3
        description: "PSO runs in simulation, nominal and randomised each; the simulation's best is the best of them because one PSO run of the nominal budget can end at half what others find (issue 19, 1 of 4 runs at tau 30 s); 3 make all-poor unlikely and keep the stage within 20 minutes on 2 cores"
      initialise:
        enum: [best, personal_bests]
        default: personal_bests
        description: "the physical swarm's start: one particle at the simulation's best, the rest random, or the simulation runs' best final personal bests, one per particle; personal_bests by default, the paper's \"best solutions\", since one particle at the best holds the swarm there for tens of iterations (issue 19) and the two tie at tau 2 s"
      ensemble:
        type: integer
        minimum: 1
        default: 10
        description: "perturbed worlds of the domain-randomised simulation, drawn apart from the physical robots; one per PSO iteration in turn, all of them to rank the runs' personal bests"
      seeds: {type: integer, minimum: 1, default: 3}
      reset_time: {type: number, minimum: 0, default: 10.0}
      perturbation:
        type: object
        additionalProperties: false
        properties:
          mass: {type: number, minimum: 0, default: 0.1}
          friction: {type: number, minimum: 0, default: 0.2}
          kp: {type: number, minimum: 0, default: 0.15}
          force_limit: {type: number, minimum: 0, default: 0.15}
          delay: {type: number, minimum: 0, default: 0.03}
          control_noise: {type: number, minimum: 0, default: 0.02}
          measurement_noise: {type: number, minimum: 0, default: 0.01}
        default: {}
    default: {}
required: [robots, scene]
