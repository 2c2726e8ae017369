
import pytest
import yaml

from modexp.robot import RobotError, load_robot, parse_robot

from conftest import ROOT

SIZES = {"lizard": 14, "quadropod": 9, "dog": 12, "sbot": 5}


@pytest.mark.parametrize("name,m", SIZES.items())
def test_the_four_robots_parse(name, m):
    robot = load_robot(ROOT / "config/robots" / f"{name}.yaml")
    assert robot.m == m
    assert robot.pivot == 0
    assert len(robot.frames()) == m


def quadropod():
    return yaml.safe_load((ROOT / "config/robots/quadropod.yaml").read_text())


def broken(edit):
    data = quadropod()
    edit(data)
    return data


CASES = {
    "unknown parent": (lambda d: d["modules"][2].update(parent=42), r"module 2: unknown parent 42"),
    "cycle": (lambda d: (d["modules"][1].update(parent=2), d["modules"][2].update(parent=1)), r"module \d: its parents form a cycle"),
    "two on one face": (lambda d: d["modules"][3].update(face="front"), r"module 3: face front of module 0 already holds module 1"),
    "no pivot": (lambda d: d["modules"][0].update(parent=1, face="back"), r"no pivot|cycle"),
    "unknown module key": (lambda d: d["modules"][5].update(colour="red"), r"module 5: unknown key\(s\) \['colour'\]"),
    "unknown robot key": (lambda d: d.update(wheels=4), r"unknown key\(s\) \['wheels'\]"),
    "bad face": (lambda d: d["modules"][6].update(face="side"), r"module 6: face 'side'"),
    "bad hinge": (lambda d: d["modules"][6].update(hinge="roll"), r"module 6: hinge 'roll'"),
    "bad orientation": (lambda d: d["modules"][6].update(orientation=45), r"module 6: orientation 45"),
    "indices out of order": (lambda d: d["modules"][7].update(index=9), r"module 9: indices must be"),
}


@pytest.mark.parametrize("case", CASES)
def test_malformed_robot_is_refused_naming_the_module(case):
    edit, message = CASES[case]
    with pytest.raises(RobotError, match=message):
        parse_robot(broken(edit), "quadropod.yaml")


def test_overlapping_modules_are_refused():
    # four left turns in a row bring the chain back onto the pivot's cell
    chain = [{"index": 0}, {"index": 1, "parent": 0, "face": "front"}]
    chain += [{"index": k, "parent": k - 1, "face": "left"} for k in (2, 3, 4)]
    with pytest.raises(RobotError, match=r"module 4: overlaps module 0 at lattice cell \(0, 0, 0\)"):
        parse_robot({"name": "loop", "modules": chain}, "loop.yaml")


def test_missing_file_and_bad_yaml(tmp_path):
    with pytest.raises(RobotError, match="not found"):
        load_robot(tmp_path / "nothing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("modules: [\n")
    with pytest.raises(RobotError, match="not valid YAML"):
        load_robot(bad)


def test_lattice_cells_follow_faces():
    robot = parse_robot(quadropod(), "q")
    frames = robot.frames()
    assert list(map(round, frames[2][0])) == [2, 0, 0]  # two modules out of the front face
    assert list(map(round, frames[4][0])) == [0, 2, 0]  # left leg points to +y
    assert list(map(round, frames[8][0])) == [-2, 0, 0]  # back leg points to -x


def test_a_file_a_rule_writes_is_read_as_the_rule_writes_it_not_as_a_stale_file_left_there(tmp_path, monkeypatch):
    from modexp import robot as robot_module

    path = tmp_path / "rand01.yaml"
    monkeypatch.setitem(robot_module.TO_WRITE, str(path.absolute()), "the text the rule writes\n")
    assert robot_module.robot_bytes(path) == b"the text the rule writes\n"  # not there yet
    path.write_text("left by another morphology seed\n")
    assert robot_module.robot_bytes(path) == b"the text the rule writes\n"  # the key names what the rule writes
