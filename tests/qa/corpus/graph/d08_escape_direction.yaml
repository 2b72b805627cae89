parts: [A, B]
contacts: [[A, B]]
directions: {"d\e[31m": [1, 1, 0]}
