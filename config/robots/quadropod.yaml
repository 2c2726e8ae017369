name: Quadropod
description: >-
  A centre module (the pivot) with four two-module legs on its front, left, right and back
  faces (the paper's Fig. 7, right). Each leg swings (yaw) at the hip and lifts (pitch) at the knee.
modules:
  - {index: 0, hinge: pitch, note: centre (pivot)}
  - {index: 1, parent: 0, face: front, hinge: yaw, note: front hip}
  - {index: 2, parent: 1, face: front, hinge: pitch, note: front knee}
  - {index: 3, parent: 0, face: left, hinge: yaw, note: left hip}
  - {index: 4, parent: 3, face: front, hinge: pitch, note: left knee}
  - {index: 5, parent: 0, face: right, hinge: yaw, note: right hip}
  - {index: 6, parent: 5, face: front, hinge: pitch, note: right knee}
  - {index: 7, parent: 0, face: back, hinge: yaw, note: back hip}
  - {index: 8, parent: 7, face: front, hinge: pitch, note: back knee}
