# expect: joints.elbow_joint.gear: unknown key "gear" (allowed keys: motor, friction, limits)
joints:
  elbow_joint:
    gear: 50
