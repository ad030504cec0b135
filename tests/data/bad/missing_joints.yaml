# expect: joints: missing required key "joints"
name: arm
gravity: [0, 0, -9.81]
