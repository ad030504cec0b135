# expect: payload.inertia: expected principal moments satisfying the triangle inequality
payload: {mass: 1, com: [0, 0, 0.05], inertia: {xx: 0.001, yy: 0.001, zz: 0.01}}
