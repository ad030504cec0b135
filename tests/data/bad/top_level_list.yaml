# expect: expected a mapping with keys name, gravity, joints (and optional base, tool, payload, frames, loops, actuated, physical_consistency, rotor_model), got a list
- name: arm
- gravity: [0, 0, -9.81]
