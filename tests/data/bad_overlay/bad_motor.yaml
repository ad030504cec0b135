# expect: joints.shoulder_pan_joint.motor.gear_ratio: expected a non-zero number (gear ratio k_r), got 0
joints:
  shoulder_pan_joint:
    motor: {gear_ratio: 0, inertia: 0.0001}
