joints:
  shoulder_pan_joint:
    motor: {gear_ratio: 100, inertia: 1e999}
