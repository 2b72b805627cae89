parts: [A, B]
contacts: [[A, B]]
attachments:
  - {parts: &p [A, B], kind: bolt}
  - {parts: *p, kind: screw}
