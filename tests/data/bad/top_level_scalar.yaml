# expect: expected a mapping with keys name, gravity, joints (and optional tool, payload), got "arm"
arm
