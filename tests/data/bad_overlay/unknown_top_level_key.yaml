# expect: tool: unknown key "tool" (allowed keys: joints, payload, gravity)
tool: {xyz: [0, 0, 0.1]}
