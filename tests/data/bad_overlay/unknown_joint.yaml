# expect: joints.elbow: no moving joint named "elbow" in
joints:
  elbow:
    friction: {viscous: 0.1}
