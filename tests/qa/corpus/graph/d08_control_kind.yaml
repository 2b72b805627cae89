parts: [A, B]
contacts: [[A, B]]
attachments: [{parts: [A, B], kind: "bo\x01lt", releasable: true}]
