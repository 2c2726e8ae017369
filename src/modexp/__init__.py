"""modexp: automatic learning of motion primitives for modular robots, as a reproducible study."""

import os

# dm_control probes for an OpenGL backend at import; the study never renders on screen.
os.environ.setdefault("MUJOCO_GL", "disable")
os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

__version__ = "0.1.0"
