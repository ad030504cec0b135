# expect: expected a mapping with keys name, gravity, joints (and optional base, tool, payload, frames, loops, actuated, physical_consistency, rotor_model), got "arm"
arm
