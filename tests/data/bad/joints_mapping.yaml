# expect: joints: expected a non-empty list of joints, got a mapping
name: arm
gravity: [0, 0, -9.81]
joints:
  shoulder: {type: revolute}
