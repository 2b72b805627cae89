parts: [A, B]
contacts: [[A, B]]
attachments: [{parts: [A, B], kind: bolt, name: "a\0b"}]
