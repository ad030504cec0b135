# expect: joints.shoulder_pan_joint.friction.viscous: expected a non-negative number
# Two errors: the first in the file is reported (the joints before the gravity).
joints:
  shoulder_pan_joint:
    friction: {viscous: -1}
gravity: [0, 0]
