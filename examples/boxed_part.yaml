# A part S in a housing H under a cover C, with a lip of H above S: the cover lifts off, then S
# is stuck (it hits H along every direction). `hyperarc plans` says so; see README
# "Why there is no plan".
name: boxed part
parts: [H, S, C]
contacts: [[H, S], [S, C], [H, C]]
blocking:
  +z: {S: [C, H], H: [C]}
  -z: {S: [H], C: [S]}
  +x: {S: [H], C: [H]}
  -x: {S: [H], C: [H]}
  +y: {S: [H], C: [H]}
  -y: {S: [H], C: [H]}
