parts: [A, B]
contacts: [[A, B]]
name: "X\ud800Y"
