"""MJCF of a robot at the scene's start, on the open floor (what learning reads) or in the
study's scene (with its obstacles: what the planner reads), built with dm_control.mjcf. The
goal and the sampling bounds belong to the planner, not the model.

A module is a cube of one module size made of two halves, a stator (towards the parent)
and a rotor, joined at the cube's centre by one hinge driven by a position servo. Children
sit on the rotor's faces (and, for the pivot, on the stator's back face). Every joint also
gets a disabled joint-equality constraint; a failure switches it on (see `failure`), so one
compiled model serves every failure set.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
from dm_control import mjcf

from .robot import FACE_NORMAL, HINGE_AXIS, Robot

OBSTACLE_BODY = "obstacles"
CONTACT_SENSOR = "obstacle_contact"


def _quat(rot: np.ndarray) -> np.ndarray:
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, np.asarray(rot, dtype=float).ravel())
    return quat


def joint_name(index: int) -> str:
    return f"j{index}"


def stator_name(index: int) -> str:
    return f"m{index}_stator"


def rotor_name(index: int) -> str:
    return f"m{index}_rotor"


def start_height(robot: Robot, size: float) -> float:
    """Pivot height that puts the lowest module on the ground."""
    lowest = min(pos[2] for pos, _ in robot.frames().values())
    return (-lowest + 0.5) * size + 1e-3


def _add_module(parent_body, robot: Robot, index: int, settings: dict, pos, quat, root: bool):
    size = settings["module"]["size"]
    half = 0.5 * size * (1.0 - settings["module"]["gap"])
    mass = settings["module"]["mass"]
    servo = settings["servo"]
    module = robot.modules[index]
    stator = parent_body.add("body", name=stator_name(index), pos=pos, quat=quat)
    if root:
        stator.add("freejoint", name="root")
    stator.add("geom", name=f"m{index}_stator", type="box", pos=[-size / 4, 0, 0],
               size=[half / 2, half, half], mass=mass / 2, rgba=[0.25, 0.45, 0.8, 1])
    rotor = stator.add("body", name=rotor_name(index))
    limit = math.radians(servo["range_deg"])
    rotor.add("joint", name=joint_name(index), type="hinge", axis=HINGE_AXIS[module.hinge],
              range=[-limit, limit], limited="true", damping=servo["damping"], armature=servo["armature"])
    rotor.add("geom", name=f"m{index}_rotor", type="box", pos=[size / 4, 0, 0],
              size=[half / 2, half, half], mass=mass / 2, rgba=[0.95, 0.75, 0.2, 1])
    for child in robot.children(index):
        holder = stator if child.face == "back" else rotor
        _add_module(holder, robot, child.index, settings, FACE_NORMAL[child.face] * size, _quat(child.rotation()), False)


def _add_scene(root, settings: dict) -> None:
    size = settings["module"]["size"]
    scene = settings["scene"]
    root.worldbody.add("light", pos=[0, 0, 5], dir=[0, 0, -1], directional="true")
    root.worldbody.add("geom", name="ground", type="plane", size=[0, 0, 0.05], rgba=[0.8, 0.8, 0.8, 1])
    if scene.get("obstacles"):
        body = root.worldbody.add("body", name=OBSTACLE_BODY)
        for k, obstacle in enumerate(scene["obstacles"]):
            body.add("geom", name=f"obstacle{k}", type="box",
                     pos=[obstacle["x"] * size, obstacle["y"] * size, obstacle["height"] * size / 2],
                     size=[obstacle["length"] * size / 2, obstacle["width"] * size / 2, obstacle["height"] * size / 2],
                     rgba=[0.6, 0.3, 0.3, 1])


def build_mjcf(robot: Robot, settings: dict) -> mjcf.RootElement:
    """The robot at the scene's start, in the scene, with one servo and one lock per joint."""
    physics = settings["physics"]
    servo = settings["servo"]
    size = settings["module"]["size"]
    start = settings["scene"]["start"]
    root = mjcf.RootElement(model=robot.name.lower().replace(" ", "_").replace("-", ""))
    root.compiler.angle = "radian"
    root.option.timestep = physics["timestep"]
    root.option.integrator = physics["integrator"]
    root.option.cone = physics["cone"]
    root.default.geom.friction = physics["friction"]
    root.default.geom.condim = 3
    root.visual.map.znear = 0.01
    _add_scene(root, settings)
    yaw = math.radians(start["yaw"])
    _add_module(root.worldbody, robot, robot.pivot, settings,
                [start["x"] * size, start["y"] * size, start_height(robot, size)],
                [math.cos(yaw / 2), 0, 0, math.sin(yaw / 2)], True)
    limit = math.radians(servo["range_deg"])
    for module in robot.modules:
        root.actuator.add("position", name=f"servo{module.index}", joint=joint_name(module.index),
                          kp=servo["kp"], kv=servo["kv"], ctrlrange=[-limit, limit], ctrllimited="true",
                          forcerange=[-servo["force_limit"], servo["force_limit"]], forcelimited="true")
        root.contact.add("exclude", body1=stator_name(module.index), body2=rotor_name(module.index))
        root.equality.add("joint", name=f"stuck{module.index}", joint1=joint_name(module.index),
                          polycoef=[0, 0, 0, 0, 0], active="false",
                          solref=[0.01, 1], solimp=[0.99, 0.999, 0.001, 0.5, 2])
    if settings["scene"].get("obstacles"):
        root.sensor.add("contact", name=CONTACT_SENSOR, body1=OBSTACLE_BODY,
                        subtree2=stator_name(robot.pivot), data="found", reduce="mindist", num=1)
    return root


def model_xml(robot: Robot, settings: dict) -> str:
    return build_mjcf(robot, settings).to_xml_string()


def compile_model(xml: str) -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_string(xml)


def joint_qpos(model: mujoco.MjModel, m: int) -> np.ndarray:
    """qpos address of each module's hinge, in module index order.

    MuJoCo numbers joints depth-first through the body tree, which need not be module index
    order; actuators (and so the CPG's joint order) follow module index order.
    """
    return np.array([model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, joint_name(i))]
                     for i in range(m)])
