# expect: joints: expected a non-empty list of joints, got an empty list
name: arm
gravity: [0, 0, -9.81]
joints: []
