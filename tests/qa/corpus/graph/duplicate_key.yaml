parts: [A]
parts: [A, B]
