# expect: tool: unknown key "tool" (allowed keys: joints, payload, gravity, rotor_model)
tool: {xyz: [0, 0, 0.1]}
