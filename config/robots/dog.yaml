name: Dog
description: >-
  A three-module back with a head and four upright two-module legs that point down to the
  ground (the paper's Fig. 11, bottom row): it stands on its feet, unlike the sprawling Quadropod.
modules:
  - {index: 0, hinge: pitch, note: back centre (pivot)}
  - {index: 1, parent: 0, face: front, hinge: pitch, note: shoulders}
  - {index: 2, parent: 0, face: back, hinge: pitch, note: haunches}
  - {index: 3, parent: 1, face: front, hinge: yaw, note: head}
  - {index: 4, parent: 1, face: left, hinge: pitch, note: front-left shoulder}
  - {index: 5, parent: 4, face: bottom, hinge: yaw, note: front-left leg}
  - {index: 6, parent: 1, face: right, hinge: pitch, note: front-right shoulder}
  - {index: 7, parent: 6, face: bottom, hinge: yaw, note: front-right leg}
  - {index: 8, parent: 2, face: left, hinge: pitch, note: back-right hip (haunches face backwards)}
  - {index: 9, parent: 8, face: bottom, hinge: yaw, note: back-right leg}
  - {index: 10, parent: 2, face: right, hinge: pitch, note: back-left hip}
  - {index: 11, parent: 10, face: bottom, hinge: yaw, note: back-left leg}
