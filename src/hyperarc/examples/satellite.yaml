# Solar Max electrical module (seed Fig. 3): frame F, panel P, main electrical box M,
# connectors A and B. All attachments releasable.
name: Solar Max electrical module
parts: [F, P, M, A, B]
contacts:
  - {parts: [P, F], free: [+z]}   # the panel lifts off the frame
  - {parts: [M, P], free: [+z]}   # the box lifts off the panel
  - {parts: [A, M], free: [+x]}   # connector A unplugs along +x
  - {parts: [B, M], free: [-x]}   # connector B unplugs along -x
attachments:
  - {parts: [P, F], kind: bolt, releasable: true, name: panel bolts}
  - {parts: [M, P], kind: bolt, releasable: true, name: box bolts}
  - {parts: [A, M], kind: connector, releasable: true, name: lock A}
  - {parts: [B, M], kind: connector, releasable: true, name: lock B}
blocking:
  # The harness cables of A and B are clamped to the frame: relative to F, A moves only
  # along +x and B only along -x.
  -x: {A: [F], B: []}
  +y: {A: [F], B: [F]}
  -y: {A: [F], B: [F]}
  +z: {A: [F], B: [F]}
  -z: {A: [F], B: [F]}
  +x: {B: [F]}
