# expect: expected a mapping with keys name, gravity, joints (and optional base, tool, payload, frames, loops, actuated), got "arm"
arm
