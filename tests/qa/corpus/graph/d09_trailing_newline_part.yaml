parts: ["A\n", "A"]
