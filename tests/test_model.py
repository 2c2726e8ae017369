import mujoco
import pytest

from modexp.model import compile_model, joint_qpos, model_xml, start_height
from modexp.robot import load_robot

from conftest import ROOT

SIZES = {"lizard": 14, "quadropod": 9, "dog": 12, "sbot": 5}


@pytest.mark.parametrize("name,m", SIZES.items())
def test_model_compiles_with_one_servo_per_module_and_one_free_joint(name, m, paper_config):
    robot = load_robot(ROOT / "config/robots" / f"{name}.yaml")
    model = compile_model(model_xml(robot, paper_config))
    assert model.nu == m
    assert model.njnt == m + 1
    assert sum(model.jnt_type == mujoco.mjtJoint.mjJNT_FREE) == 1
    assert sum(model.jnt_type == mujoco.mjtJoint.mjJNT_HINGE) == m
    assert model.neq == m  # one (disabled) lock per joint, switched on by a failure
    # actuator k drives module k's hinge
    for k in range(m):
        joint = model.actuator_trnid[k, 0]
        assert mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, joint) == f"j{k}"
    qpos = joint_qpos(model, m)
    for k in range(m):
        joint = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, f"j{k}")
        assert qpos[k] == model.jnt_qposadr[joint]
        assert model.eq_obj1id[k] == joint  # lock k holds module k's hinge
    if name == "lizard":  # MuJoCo numbers joints depth-first, not in module order
        assert list(qpos) != sorted(qpos)


def test_scene_is_part_of_the_model(paper_config):
    robot = load_robot(ROOT / "config/robots/quadropod.yaml")
    model = compile_model(model_xml(robot, paper_config))
    names = {mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) for g in range(model.ngeom)}
    assert {"ground", "obstacle0"} <= names
    wall = paper_config["scene"]["obstacles"][0]
    size = paper_config["module"]["size"]
    assert model.geom("obstacle0").pos[0] == pytest.approx(wall["x"] * size)
    assert model.geom("obstacle0").size[1] == pytest.approx(wall["width"] * size / 2)


def test_robot_starts_resting_on_the_ground(paper_config):
    for name in SIZES:
        robot = load_robot(ROOT / "config/robots" / f"{name}.yaml")
        model = compile_model(model_xml(robot, paper_config))
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        assert data.ncon == 0 or data.contact.dist.min() > -1e-3  # nothing starts inside the floor
        mujoco.mj_step(model, data, 200)
        assert abs(data.qpos[2] - start_height(robot, paper_config["module"]["size"])) < 0.02
