# expect: joints.shoulder_pan_joint.motor.inertia: expected a magnitude of at most 1e6, got 1e999
joints:
  shoulder_pan_joint:
    motor: {gear_ratio: 100, inertia: 1e999}
