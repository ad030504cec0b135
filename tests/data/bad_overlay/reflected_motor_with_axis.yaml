# expect: joints.shoulder_pan_joint.motor.axis: has no effect with rotor_model: reflected
rotor_model: reflected
joints:
  shoulder_pan_joint:
    motor: {gear_ratio: 100, inertia: 1e-4, axis: [0, 0, 1]}
