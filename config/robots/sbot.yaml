name: S-bot
description: >-
  A three-module spine with one single side module at each end, on opposite sides (an S; the
  paper's Fig. 5): it rotates easily but cannot easily move straight.
modules:
  - {index: 0, hinge: pitch, note: spine centre (pivot)}
  - {index: 1, parent: 0, face: front, hinge: pitch, note: front spine}
  - {index: 2, parent: 0, face: back, hinge: pitch, note: back spine}
  - {index: 3, parent: 1, face: left, hinge: yaw, note: front side module (left)}
  - {index: 4, parent: 2, face: left, hinge: yaw, note: "back side module (right, as the back spine faces backwards)"}
