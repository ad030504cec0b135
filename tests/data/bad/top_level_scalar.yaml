# expect: expected a mapping with keys name, gravity, joints (and optional tool), got "arm"
arm
