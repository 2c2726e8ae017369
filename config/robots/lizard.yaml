name: Lizard
description: >-
  A six-module spine (head, shoulder, pivot, waist, hip, tail) bending sideways, with two
  two-module legs on the shoulder and two on the hip (the paper's Fig. 7, left).
modules:
  - {index: 0, hinge: yaw, note: spine centre (pivot)}
  - {index: 1, parent: 0, face: front, hinge: yaw, note: shoulder}
  - {index: 2, parent: 1, face: front, hinge: pitch, note: head}
  - {index: 3, parent: 0, face: back, hinge: yaw, note: waist}
  - {index: 4, parent: 3, face: front, hinge: yaw, note: hip}
  - {index: 5, parent: 4, face: front, hinge: pitch, note: tail}
  - {index: 6, parent: 1, face: left, hinge: yaw, note: front-left hip}
  - {index: 7, parent: 6, face: front, hinge: pitch, note: front-left knee}
  - {index: 8, parent: 1, face: right, hinge: yaw, note: front-right hip}
  - {index: 9, parent: 8, face: front, hinge: pitch, note: front-right knee}
  - {index: 10, parent: 4, face: left, hinge: yaw, note: back-right hip (the hip module faces backwards)}
  - {index: 11, parent: 10, face: front, hinge: pitch, note: back-right knee}
  - {index: 12, parent: 4, face: right, hinge: yaw, note: back-left hip}
  - {index: 13, parent: 12, face: front, hinge: pitch, note: back-left knee}
