"""Videos of saved plans (Fig. 8) and of a failure set's primitives (Fig. 11), drawn offscreen.

People judge gaits and plans by watching them. A plan is replayed step by step through the
planner's own simulation path (`rrt_mp.replay` on `Learner.simulate`, the same batched
rollout), with a simulator that also keeps every physics state, so the video shows exactly
what the planner saw and its end point can be checked against the plan's. Frames are drawn at
`render.fps` of simulated time with MuJoCo's offscreen renderer on a copy of the model (broken
modules red, the wall grey), plus decorations the model does not hold: the goal region, the
start, the plan's step ends, the pivot's trajectory so far and a floor grid of one module size.
The camera is fixed per video and fitted to everything the video shows, so nothing leaves the
picture. Videos are MP4 (H.264 through imageio-ffmpeg's ffmpeg), a small GIF, and an HTML page
with the MP4 embedded, which is what the Snakemake report shows (it plays no GIF or MP4 inline).

MuJoCo picks its OpenGL backend once, when it is first imported, from MUJOCO_GL: this module
must be imported before anything else imports mujoco (the CLI does). Unset (modexp sets
"disable" for the study, which never renders) it uses EGL, headless on a GPU or on Mesa's
software rasteriser; MUJOCO_GL=osmesa or glfw (with a display) work too.
"""

from __future__ import annotations

import os
import sys
import warnings

GL_HELP = ("rendering needs an OpenGL backend: apt-get install libegl1 libgl1 libgl1-mesa-dri (MUJOCO_GL=egl, the default)"
           " or libosmesa6 (MUJOCO_GL=osmesa)")
PYOPENGL = {"egl": "egl", "osmesa": "osmesa"}  # PyOpenGL's platform for each MuJoCo backend


class GLMissing(OSError):
    """No OpenGL backend could be started: the message says what to install, in one line."""


def _cause(err: BaseException) -> str:
    return " ".join(f"{type(err).__name__}: {err}".split())[:160]


BACKEND = os.environ.get("MUJOCO_GL", "")  # the backend asked for; _import_mujoco settles it


def _import_mujoco():
    """mujoco, imported with a rendering backend; dm_control (the MJCF builder) must not probe
    one again after it, so MUJOCO_GL goes back to "disable" for everything imported later."""
    global BACKEND
    if "mujoco" in sys.modules:  # imported already (tests, scripts): its backend is chosen
        return sys.modules["mujoco"]
    backend = BACKEND.lower().strip()
    BACKEND = backend = "egl" if backend in ("", "disable", "disabled", "off", "false", "0") else backend
    os.environ["MUJOCO_GL"] = backend
    if backend in PYOPENGL:
        os.environ["PYOPENGL_PLATFORM"] = PYOPENGL[backend]
    else:
        os.environ.pop("PYOPENGL_PLATFORM", None)  # glfw, glx: PyOpenGL's own choice
    try:
        with warnings.catch_warnings():  # glfw warns on stderr before it fails: the one line says it all
            warnings.simplefilter("ignore")
            import mujoco
    except Exception as err:  # PyOpenGL fails with AttributeError, not ImportError, without the library
        raise GLMissing(f"{GL_HELP} ({backend}: {_cause(err)})") from None
    finally:
        os.environ["MUJOCO_GL"] = "disable"
    return mujoco


mujoco = _import_mujoco()

import base64  # noqa: E402
import math  # noqa: E402
from contextlib import ExitStack  # noqa: E402
from dataclasses import dataclass, field  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from . import cost  # noqa: E402
from . import failure as failures  # noqa: E402
from .failure import Failure  # noqa: E402
from .figures import PRIMITIVE_COLOURS  # noqa: E402
from .io import atomic_path  # noqa: E402
from .model import OBSTACLE_BODY, rotor_name, stator_name  # noqa: E402
from .primitive import Learner, parameters  # noqa: E402
from .rrt_mp import replay_states  # noqa: E402
from .simulation import STATE  # noqa: E402

BROKEN = (0.85, 0.08, 0.08, 1.0)  # broken modules: red, as in Fig. 11
WALL = (0.42, 0.42, 0.48, 1.0)  # the model's wall is brick red; grey keeps red for the broken modules
GOAL = (0.17, 0.63, 0.17, 0.55)  # the goal region, green as in Fig. 8
START = (0.15, 0.15, 0.15, 0.6)
STEP_END = (0.1, 0.1, 0.1, 1.0)  # where each step of the plan ends (its recorded pivot)
GRID = (0.55, 0.55, 0.55, 1.0)
RANDOM = (0.5, 0.5, 0.5, 1.0)  # the trail of a step with random CPG settings
TRAIL_LINES = 150  # a trail is 1/150 of the picture's height wide: it reads at a whole-scene distance
REPLAY_TOLERANCE = 1e-3  # module sizes; plans store pivots rounded to 1e-4, a replay is exact
DECOR_GEOMS = 1000  # floor grid lines and discs: a grid of one module size over a scene of 400 module sizes
LIFT = 0.004  # m above the floor for flat decorations, so they do not flicker into the ground plane


def _primitive_rgba(names: list, name: str) -> tuple:
    """A primitive's colour as in Fig. 11 (its place among the strategy's primitives); random
    CPG settings (an RRT-MP edge with probability p_r) grey."""
    if name not in names:
        return RANDOM
    return _rgba(PRIMITIVE_COLOURS[names.index(name) % len(PRIMITIVE_COLOURS)])


def _rgba8(rgba) -> tuple:
    return tuple(int(round(255 * c)) for c in rgba)


def _rgba(colour: str, alpha: float = 1.0) -> tuple:
    colour = colour.lstrip("#")
    return tuple(int(colour[k:k + 2], 16) / 255 for k in (0, 2, 4)) + (alpha,)


def replay_plan(learner: Learner, steps: list[dict], failure: Failure):
    """Every physics state of a plan replayed as the planner ran it (`rrt_mp.replay_states`):
    (states, the step each state belongs to, the replay's final pivot in module sizes)."""
    parts = replay_states(learner, steps, failure)
    states = np.concatenate([learner.start[None]] + [p[1:] for p in parts])
    step = np.concatenate([[0]] + [np.full(len(p) - 1, k) for k, p in enumerate(parts)]).astype(int)
    return states, step, states[-1, 1:3] / learner.size


def frame_states(nstates: int, dt: float, fps: float) -> np.ndarray:
    """The state shown at each frame: frames every 1/fps s of simulated time, the first at the
    start, the last at or before the end."""
    duration = (nstates - 1) * dt
    times = np.arange(math.floor(duration * fps + 1e-9) + 1) / fps
    return np.minimum(np.round(times / dt).astype(int), nstates - 1)


def hold_frames(settings: dict) -> int:
    return int(round(settings["render"]["hold"] * settings["render"]["fps"]))


# --- the picture -------------------------------------------------------------------------


@dataclass
class Decor:
    """What is drawn beside the model, in metres: on the floor, discs and a grid; over the
    picture, the trails (polylines) and markers."""

    trails: list = field(default_factory=list)  # over the picture: (points (n, 2), rgba or one per segment (n - 1, 4))
    dots: list = field(default_factory=list)  # over the picture: (x, y, rgba)
    discs: list = field(default_factory=list)  # on the floor: (x, y, radius, rgba)
    grid: tuple | None = None  # (x0, x1, y0, y1, spacing)


def fit_camera(points: np.ndarray, render: dict, aspect: float, fovy: float) -> "mujoco.MjvCamera":
    """A free camera at the configured azimuth and elevation that sees every point (n, 3):
    looking at the points' box centre from the least distance at which all project into the
    picture, plus a margin."""
    az, el = math.radians(render["azimuth"]), math.radians(render["elevation"])
    forward = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
    right = np.array([math.sin(az), -math.cos(az), 0.0])
    up = np.cross(right, forward)
    lookat = (points.min(axis=0) + points.max(axis=0)) / 2
    lookat[2] = 0.0  # the picture's centre on the floor, where the robot walks
    rel = points - lookat
    tan_y = math.tan(math.radians(fovy) / 2)
    tan_x = tan_y * aspect
    need = np.maximum(np.abs(rel @ right) / tan_x, np.abs(rel @ up) / tan_y) - rel @ forward
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.lookat[:] = lookat
    camera.azimuth, camera.elevation = render["azimuth"], render["elevation"]
    camera.distance = float(need.max()) * render["margin"]
    return camera


class View:
    """The offscreen renderer on a copy of the model: broken modules red, the wall grey."""

    def __init__(self, model_path, failure: Failure, width: int, height: int):
        model = mujoco.MjModel.from_xml_path(str(model_path))
        model.vis.global_.offwidth = max(width, model.vis.global_.offwidth)
        model.vis.global_.offheight = max(height, model.vis.global_.offheight)
        model.vis.quality.shadowsize = 1  # shadows are off (below): no 4096^2 shadow map per context
        wall = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, OBSTACLE_BODY)
        if wall >= 0:
            model.geom_rgba[model.geom_bodyid == wall] = WALL
        self.model, self.data = model, mujoco.MjData(model)
        self.colours = model.geom_rgba.copy()
        self.paint(failure)
        self.width, self.height = width, height
        self.trail = max(2.0, height / TRAIL_LINES)  # px
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                self.renderer = mujoco.Renderer(model, height, width, max_geom=model.ngeom + DECOR_GEOMS)
        except Exception as err:  # no display, no EGL device, no libOSMesa: the GL context fails
            raise GLMissing(f"{GL_HELP} ({BACKEND}: {_cause(err)})") from None
        # the model's only light shines straight down: its shadows hide under the robot, and on a
        # software rasteriser they cost four fifths of a frame
        self.renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False

    def paint(self, failure: Failure) -> None:
        """Broken modules red, the others in their own colours (one view serves every pane)."""
        self.model.geom_rgba[:] = self.colours
        for joint in failure.joints:
            for name in (stator_name(joint), rotor_name(joint)):
                self.model.geom_rgba[mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_GEOM, name)] = BROKEN

    def close(self):
        self.renderer.close()

    def draw(self, state: np.ndarray, camera, decor: Decor) -> np.ndarray:
        mujoco.mj_setState(self.model, self.data, state, STATE)
        mujoco.mj_forward(self.model, self.data)
        self.renderer.update_scene(self.data, camera)
        scene = self.renderer.scene
        if decor.grid:
            x0, x1, y0, y1, step = decor.grid
            for x in np.arange(math.ceil(x0 / step), math.floor(x1 / step) + 1) * step:
                _line(scene, (x, y0, LIFT), (x, y1, LIFT), GRID)
            for y in np.arange(math.ceil(y0 / step), math.floor(y1 / step) + 1) * step:
                _line(scene, (x0, y, LIFT), (x1, y, LIFT), GRID)
        for x, y, radius, rgba in decor.discs:
            _geom(scene, mujoco.mjtGeom.mjGEOM_CYLINDER, (radius, LIFT / 2, 0), (x, y, LIFT / 2), rgba)
        frame = self.renderer.render()
        if decor.trails or decor.dots:
            frame = self._overlay(frame, decor)
        return frame

    def _overlay(self, frame: np.ndarray, decor: Decor) -> np.ndarray:
        """Trails and step ends drawn over the picture, projected through the scene's own GL
        camera: on the floor they would hide under the robot, which covers its pivot's path
        for as long as it has moved less than its own size (most of a primitive)."""
        from PIL import Image, ImageDraw

        image = Image.fromarray(frame)
        draw = ImageDraw.Draw(image, "RGBA")
        width = int(round(self.trail))
        for points, rgba in decor.trails:
            pixels = self.project(points)
            colours = np.broadcast_to(np.asarray(rgba, float), (max(len(pixels) - 1, 0), 4))
            for a, b, colour in zip(pixels[:-1], pixels[1:], colours):
                draw.line([tuple(a), tuple(b)], fill=_rgba8(colour), width=width)
        radius = 1.5 * width
        for x, y, rgba in decor.dots:
            u, v = self.project(np.array([[x, y]]))[0]
            draw.ellipse((u - radius, v - radius, u + radius, v + radius), fill=_rgba8(rgba))
        return np.asarray(image)

    def project(self, xy: np.ndarray) -> np.ndarray:
        """Pixel coordinates of floor points (n, 2) in metres, as the last drawn scene sees them."""
        cam = self.renderer.scene.camera[0]
        forward, up = np.array(cam.forward), np.array(cam.up)
        right = np.cross(forward, up)
        rel = np.c_[xy, np.zeros(len(xy))] - np.array(cam.pos)
        depth = np.maximum(rel @ forward, 1e-9)
        half_h = (cam.frustum_top - cam.frustum_bottom) / 2
        half_w = half_h * self.width / self.height
        x = (rel @ right * cam.frustum_near / depth - cam.frustum_center) / half_w
        y = (rel @ up * cam.frustum_near / depth - (cam.frustum_top + cam.frustum_bottom) / 2) / half_h
        return np.c_[(x + 1) / 2 * self.width, (1 - y) / 2 * self.height]

    @property
    def fovy(self) -> float:
        return float(self.model.vis.global_.fovy)


def _slot(scene):
    if scene.ngeom >= scene.maxgeom:
        raise RuntimeError("render: more decorations than the scene's geoms; raise max_geom")
    geom = scene.geoms[scene.ngeom]
    scene.ngeom += 1
    return geom


def _geom(scene, kind, size, pos, rgba):
    mujoco.mjv_initGeom(_slot(scene), kind, np.asarray(size, float), np.asarray(pos, float), np.eye(3).ravel(),
                        np.asarray(rgba, np.float32))


def _line(scene, a, b, rgba, width: float = 1.0):
    """A line `width` pixels wide on the floor."""
    geom = _slot(scene)
    mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_LINE, np.zeros(3), np.zeros(3), np.eye(3).ravel(),
                        np.asarray(rgba, np.float32))
    mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_LINE, width, np.asarray(a, float), np.asarray(b, float))


def _robot_radius(learner: Learner) -> float:
    """How far the robot reaches from its pivot (m), at the start, plus half a module."""
    model = learner.sim.model
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, learner.start, STATE)
    mujoco.mj_kinematics(model, data)
    root = model.body_rootid[model.jnt_bodyid[0]]  # the pivot's free joint comes first
    bodies = data.xpos[model.body_rootid == root]
    return float(cost.distance(bodies[:, :2], learner.start[1:3]).max()) + learner.size / 2


def _around(xy: np.ndarray, radius: float, height: float) -> np.ndarray:
    """Box corners around planar points: what the camera must see of a robot on those points."""
    lo, hi = xy.min(axis=0) - radius, xy.max(axis=0) + radius
    return np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (0.0, height)])


def _scene_points(settings: dict) -> np.ndarray:
    """The goal region and the wall, in metres: a plan's video always shows them."""
    size, scene = settings["module"]["size"], settings["scene"]
    d_goal = settings["rrt"]["d_goal"] * size
    goal = np.array([scene["goal"]["x"], scene["goal"]["y"]]) * size
    points = [_around(goal[None], d_goal, 0.0)]
    for wall in scene["obstacles"]:
        centre = np.array([wall["x"], wall["y"]]) * size
        half = np.array([wall["length"], wall["width"]]) * size / 2
        points.append(_around(np.array([centre - half, centre + half]), 0.0, wall["height"] * size))
    return np.concatenate(points)


def _label(frame: np.ndarray, lines: list[str]) -> np.ndarray:
    """Text in the top left corner, on a light box that keeps it legible over any scene."""
    from PIL import Image, ImageDraw, ImageFont

    image = Image.fromarray(frame)
    draw = ImageDraw.Draw(image, "RGBA")
    font = ImageFont.load_default(size=max(10, frame.shape[0] // 28))
    text = "\n".join(lines)
    box = draw.multiline_textbbox((8, 6), text, font=font)
    draw.rectangle((box[0] - 4, box[1] - 3, box[2] + 4, box[3] + 3), fill=(255, 255, 255, 190))
    draw.multiline_text((8, 6), text, fill=(0, 0, 0, 255), font=font)
    return np.asarray(image)


# --- the files ---------------------------------------------------------------------------


def write_video(frames, mp4, render: dict, gif=None, html=None, title: str = "") -> int:
    """MP4, a small GIF and an HTML page with the MP4 embedded, all or nothing: each is written
    to a temporary file and renamed only when every frame is in (io.atomic_path). Returns the
    number of frames."""
    import imageio_ffmpeg
    from PIL import Image

    if Path(mp4).suffix != ".mp4":
        raise ValueError(f"{mp4}: the video is written as MP4, name it *.mp4")
    width, height, small = render["width"], render["height"], dict(render["gif"])
    small["fps"] = min(small["fps"], render["fps"])  # a GIF cannot sample more often than the video
    gif_size = (small["width"], int(round(height * small["width"] / width / 2)) * 2)
    count, gif_frames = 0, []
    with ExitStack() as stack:
        tmp = {key: stack.enter_context(atomic_path(path)) for key, path in
               (("mp4", mp4), ("gif", gif), ("html", html)) if path}
        writer = imageio_ffmpeg.write_frames(str(tmp["mp4"]), (width, height), fps=render["fps"], codec="libx264",
                                             quality=render["quality"], macro_block_size=2, ffmpeg_log_level="error",
                                             output_params=["-movflags", "+faststart"])
        writer.send(None)
        try:
            for frame in frames:
                writer.send(np.ascontiguousarray(frame))
                if gif and _gif_keeps(count, render["fps"], small["fps"]):
                    gif_frames.append(Image.fromarray(frame).resize(gif_size, Image.LANCZOS))
                count += 1
        finally:
            writer.close()
        if gif:
            gif_frames[0].save(tmp["gif"], save_all=True, append_images=gif_frames[1:], loop=0,
                               duration=int(round(1000 / small["fps"])))
        if html:
            tmp["html"].write_text(_html(title, tmp["mp4"].read_bytes()))
    return count


def _gif_keeps(frame: int, fps: float, gif_fps: float) -> bool:
    """Whether video frame `frame` is also a GIF frame: the GIF samples the same timeline at its own rate."""
    return math.floor(frame * gif_fps / fps + 1e-9) != math.floor((frame - 1) * gif_fps / fps + 1e-9) or frame == 0


def _html(title: str, mp4: bytes) -> str:
    data = base64.b64encode(mp4).decode()
    return ("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{0}</title></head>\n"
            "<body style=\"margin:0;font-family:sans-serif\"><p style=\"margin:6px\">{0}</p>\n"
            "<video controls autoplay loop muted playsinline style=\"max-width:100%\""
            " src=\"data:video/mp4;base64,{1}\"></video></body></html>\n").format(title, data)


# --- the two kinds of video --------------------------------------------------------------


def plan_video(plan_json: dict, run: int, model_path, settings: dict, out, gif=None, html=None) -> dict:
    """One run's plan from a trials JSON, replayed and drawn; returns what was replayed and shown."""
    plans = {p["run"]: p for p in plan_json["plans"]}
    if run not in plans:
        raise ValueError(f"no run {run} in the plans (runs {sorted(plans)})")
    plan, steps = plans[run], plans[run]["steps"]
    render, size, scene = settings["render"], settings["module"]["size"], settings["scene"]
    learner = Learner.open(model_path, settings)
    try:
        failure = failures.parse(plan_json["broken"], learner.m)
        states, step_of, end = replay_plan(learner, steps, failure)
        if steps and not np.allclose(end, steps[-1]["pivot"], atol=REPLAY_TOLERANCE):
            raise ValueError(f"run {run}: the replay ends at {np.round(end, 4).tolist()}, the plan at {steps[-1]['pivot']}"
                             " (module sizes): the model or config differs from the one that made the plan"
                             " (give the study's --configfile overlays)")
        radius = _robot_radius(learner)
        start = learner.start[1:3]
    finally:
        learner.sim.close()
    dt = learner.sim.model.opt.timestep
    shown = frame_states(len(states), dt, render["fps"])
    pivots = states[:, 1:3]
    points = np.concatenate([_around(pivots, radius, 2 * size), _scene_points(settings)])
    names = [p["name"] for p in plan_json["primitives"]]
    by_step = np.array([_primitive_rgba(names, s["primitive"]) for s in steps] or [RANDOM])
    segment = by_step[step_of[shown[1:]]]  # the colour of the trail from each frame to the next
    goal = (scene["goal"]["x"] * size, scene["goal"]["y"] * size, settings["rrt"]["d_goal"] * size, GOAL)
    decor = Decor(discs=[goal, (*start, 0.3 * size, START)], grid=_grid(points, size),
                  dots=[(s["pivot"][0] * size, s["pivot"][1] * size, STEP_END) for s in steps])
    title = (f"{plan_json['robot']}, broken {plan_json['broken']}, strategy {plan_json['strategy']}, run {run}: "
             + ("reached the goal" if plan["success"] else "no plan reached the goal, the closest branch"))
    view = View(model_path, failure, render["width"], render["height"])
    camera = fit_camera(points, render, render["width"] / render["height"], view.fovy)

    def frames():
        for k, index in enumerate(list(shown) + [shown[-1]] * hold_frames(settings)):
            upto = min(k, len(shown) - 1)
            decor.trails = [(pivots[shown[:upto + 1]], segment[:upto])]
            step = (f"step {step_of[index] + 1}/{len(steps)} ({steps[step_of[index]]['primitive']})" if steps
                    else "no step")
            yield _label(view.draw(states[index], camera, decor), [title, f"t = {index * dt:5.2f} s   {step}"])

    try:
        count = write_video(frames(), out, render, gif, html, title)
    finally:
        view.close()
    return {"end": end, "recorded": steps[-1]["pivot"] if steps else None, "frames": count,
            "duration": (len(states) - 1) * dt}


PANES = (("healthy", "predefined, healthy robot"), ("r", "r: predefined, broken robot"), ("a", "a: adapted"),
         ("m", "m: task-based"))


def primitives_video(model_path, broken: str, files: dict, settings: dict, out, gif=None, html=None,
                     robot: str = "") -> dict:
    """A Fig. 11 row: the healthy robot's predefined primitives, then on the broken robot the
    same (r), the adapted ones (a) and the task-based ones (m), in four panes (2 x 2) that
    share one camera. Each pane plays its primitives one after the other from the start, the
    trails of those played staying drawn. `files` maps healthy, a and m to primitives JSONs
    (r plays the healthy ones)."""
    render, size = settings["render"], settings["module"]["size"]
    width, height = render["width"] // 2, render["height"] // 2
    learner = Learner.open(model_path, settings)
    try:
        broken_set = failures.parse(broken, learner.m)
        runs = {}
        for key, _ in PANES:
            primitives = files["healthy" if key == "r" else key]
            failure = Failure() if key == "healthy" else broken_set
            runs[key] = (learner.simulate(parameters(primitives, learner.m), failure).states,  # as execute runs them
                         [p["name"] for p in primitives["primitives"]], failure)
        radius = _robot_radius(learner)
        start = (*learner.start[1:3], 0.3 * size, START)
    finally:
        learner.sim.close()
    dt = learner.sim.model.opt.timestep
    shown = frame_states(runs["healthy"][0].shape[1], dt, render["fps"])
    played = max(len(names) for _, names, _ in runs.values())
    points = _around(np.concatenate([states[:, :, 1:3].reshape(-1, 2) for states, _, _ in runs.values()]),
                     radius, 2 * size)
    grid = _grid(points, size)
    title = f"{robot or Path(model_path).stem}, broken {broken}"

    def pane(key, label, k, j, index):
        states, names, _ = runs[key]
        now = min(k, len(names) - 1)
        colours = [_rgba(PRIMITIVE_COLOURS[p % len(PRIMITIVE_COLOURS)]) for p in range(len(names))]
        upto = shown[:j + 1] if k < len(names) else shown
        trails = [(states[p, shown, 1:3], colours[p]) for p in range(now)] + [(states[now, upto, 1:3], colours[now])]
        view.paint(runs[key][2])
        frame = view.draw(states[now, index], camera, Decor(trails=trails, discs=[start], grid=grid))
        head = [title] if key == "healthy" else []
        return _label(frame, head + [label, f"{names[now]}  t = {index * dt:4.2f} s"])

    def frames():
        for k in range(played):
            hold = [shown[-1]] * hold_frames(settings) if k == played - 1 else []
            for j, index in enumerate(list(shown) + hold):
                tiles = [pane(key, label, k, min(j, len(shown) - 1), index) for key, label in PANES]
                yield np.concatenate([np.concatenate(tiles[:2], axis=1), np.concatenate(tiles[2:], axis=1)])

    view = View(model_path, Failure(), width, height)
    camera = fit_camera(points, render, width / height, view.fovy)
    try:
        count = write_video(frames(), out, render, gif, html, f"{title}: the primitives of Fig. 11")
    finally:
        view.close()
    ends = {key: states[:, -1, 1:3] / size for key, (states, _, _) in runs.items()}
    return {"frames": count, "ends": ends, "primitives": {key: len(names) for key, (_, names, _) in runs.items()}}


def _grid(points: np.ndarray, size: float):
    """Grid lines every module size over what the camera frames, with a margin of two."""
    lo, hi = points[:, :2].min(axis=0) - 2 * size, points[:, :2].max(axis=0) + 2 * size
    return (lo[0], hi[0], lo[1], hi[1], size)
