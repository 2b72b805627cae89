# Derived by hyperarc import from tests/cad/corpus/as1_oc_214/as1-oc-214.stp
# tolerance 0.0005 of the model size (0.0001319 file units; model diagonal 0.2637), directions: auto (the axes; from the contacts: none)
# contacts: parts whose surfaces touch (within the tolerance, facing) or overlap;
#   free: directions along which the first part can start to leave the second;
#   depth: how far the two overlap (interference, file units), when they do;
#   clearance: the measured gap of a fit (surfaces facing each other across a small gap
#   on both sides of an axis: a shaft in a larger bore), file units; --cost entropy.
# blocking: direction -> part -> the parts it hits translating along it to infinity;
#   only one of each pair of opposite directions is listed, the reader adds the reverse.
# fasteners recognised (part: kind, why):
#   nut_1: nut, name 'nut_1' and shape: a ring around rod_1's axis
#   nut_2: nut, name 'nut_2' and shape: a ring around rod_1's axis
#   bolt_1#1: bolt, name 'bolt_1#1' and shape: a cylinder with a head 1.5x the shank
#   nut_3#1: nut, name 'nut_3#1' and shape: a ring around bolt_1#1's axis
#   bolt_1#2: bolt, name 'bolt_1#2' and shape: a cylinder with a head 1.5x the shank
#   nut_3#2: nut, name 'nut_3#2' and shape: a ring around bolt_1#2's axis
#   bolt_1#3: bolt, name 'bolt_1#3' and shape: a cylinder with a head 1.5x the shank
#   nut_3#3: nut, name 'nut_3#3' and shape: a ring around bolt_1#3's axis
#   bolt_1#4: bolt, name 'bolt_1#4' and shape: a cylinder with a head 1.5x the shank
#   nut_3#4: nut, name 'nut_3#4' and shape: a ring around bolt_1#4's axis
#   bolt_1#5: bolt, name 'bolt_1#5' and shape: a cylinder with a head 1.5x the shank
#   nut_3#5: nut, name 'nut_3#5' and shape: a ring around bolt_1#5's axis
#   bolt_1#6: bolt, name 'bolt_1#6' and shape: a cylinder with a head 1.5x the shank
#   nut_3#6: nut, name 'nut_3#6' and shape: a ring around bolt_1#6's axis
#   thread: nut_1 on rod_1, unscrews along +x (a nut around it)
#   thread: nut_2 on rod_1, unscrews along -x (a nut around it)
#   thread: nut_3#1 on bolt_1#1, unscrews along -z (a nut around it)
#   thread: nut_3#2 on bolt_1#2, unscrews along -z (a nut around it)
#   thread: nut_3#3 on bolt_1#3, unscrews along -z (a nut around it)
#   thread: nut_3#4 on bolt_1#4, unscrews along -z (a nut around it)
#   thread: nut_3#5 on bolt_1#5, unscrews along -z (a nut around it)
#   thread: nut_3#6 on bolt_1#6, unscrews along -z (a nut around it)
name: as1-oc-214
source: ../../tests/cad/corpus/as1_oc_214/as1-oc-214.stp   # the meshes the report's 3D viewer draws
import_options: {tolerance: 0.0005, directions: auto, split: auto, resolution: 400, drop_small: 0.0, all_in_contact: false, deflection: 0.0001}   # the report reads the source so again
parts: [nut_1, nut_2, rod_1, bolt_1#1, nut_3#1, bolt_1#2, nut_3#2, bolt_1#3, nut_3#3, l-bracket_1#1, plate_1, bolt_1#4, nut_3#4, bolt_1#5, nut_3#5, bolt_1#6, nut_3#6, l-bracket_1#2]
contacts:
  - {parts: [nut_1, rod_1], free: [+x, -x], clearance: 1.405e-05}
  - {parts: [nut_1, l-bracket_1#2], free: [+x, +y, -y, +z, -z]}
  - {parts: [nut_2, rod_1], free: [+x, -x], clearance: 1.417e-05}
  - {parts: [nut_2, l-bracket_1#1], free: [-x, +y, -y, +z, -z]}
  - {parts: [rod_1, l-bracket_1#1], free: [+x, -x]}
  - {parts: [rod_1, l-bracket_1#2], free: [+x, -x]}
  - {parts: [bolt_1#1, nut_3#1], free: [+z, -z]}
  - {parts: [bolt_1#1, l-bracket_1#1], free: [+z]}
  - {parts: [bolt_1#1, plate_1], free: [+z, -z]}
  - {parts: [nut_3#1, plate_1], free: [+x, -x, +y, -y, -z]}
  - {parts: [bolt_1#2, nut_3#2], free: [+z, -z]}
  - {parts: [bolt_1#2, l-bracket_1#1], free: [+z]}
  - {parts: [bolt_1#2, plate_1], free: [+z, -z]}
  - {parts: [nut_3#2, plate_1], free: [+x, -x, +y, -y, -z]}
  - {parts: [bolt_1#3, nut_3#3], free: [+z, -z]}
  - {parts: [bolt_1#3, l-bracket_1#1], free: [+z]}
  - {parts: [bolt_1#3, plate_1], free: [+z, -z]}
  - {parts: [nut_3#3, plate_1], free: [+x, -x, +y, -y, -z]}
  - {parts: [l-bracket_1#1, plate_1], free: [+x, -x, +y, -y, +z]}
  - {parts: [plate_1, bolt_1#4], free: [+z, -z]}
  - {parts: [plate_1, nut_3#4], free: [+x, -x, +y, -y, +z]}
  - {parts: [plate_1, bolt_1#5], free: [+z, -z]}
  - {parts: [plate_1, nut_3#5], free: [+x, -x, +y, -y, +z]}
  - {parts: [plate_1, bolt_1#6], free: [+z, -z]}
  - {parts: [plate_1, nut_3#6], free: [+x, -x, +y, -y, +z]}
  - {parts: [plate_1, l-bracket_1#2], free: [+x, -x, +y, -y, -z]}
  - {parts: [bolt_1#4, nut_3#4], free: [+z, -z]}
  - {parts: [bolt_1#4, l-bracket_1#2], free: [+z]}
  - {parts: [bolt_1#5, nut_3#5], free: [+z, -z]}
  - {parts: [bolt_1#5, l-bracket_1#2], free: [+z]}
  - {parts: [bolt_1#6, nut_3#6], free: [+z, -z]}
  - {parts: [bolt_1#6, l-bracket_1#2], free: [+z]}
# attachments: from the fasteners recognised (a thread unscrews along axis)
attachments:
  - {parts: [nut_1, rod_1], kind: thread, axis: +x, name: nut_1 on rod_1}
  - {parts: [nut_2, rod_1], kind: thread, axis: -x, name: nut_2 on rod_1}
  - {parts: [nut_3#1, bolt_1#1], kind: thread, axis: -z, name: nut_3#1 on bolt_1#1}
  - {parts: [nut_3#2, bolt_1#2], kind: thread, axis: -z, name: nut_3#2 on bolt_1#2}
  - {parts: [nut_3#3, bolt_1#3], kind: thread, axis: -z, name: nut_3#3 on bolt_1#3}
  - {parts: [nut_3#4, bolt_1#4], kind: thread, axis: -z, name: nut_3#4 on bolt_1#4}
  - {parts: [nut_3#5, bolt_1#5], kind: thread, axis: -z, name: nut_3#5 on bolt_1#5}
  - {parts: [nut_3#6, bolt_1#6], kind: thread, axis: -z, name: nut_3#6 on bolt_1#6}
# gravity: 8 of 10 face contacts lie across z; the largest part, plate_1, is on the -z side
stability: gravity
gravity: -z
blocking:
  +x:
    nut_2: [nut_1, l-bracket_1#1, l-bracket_1#2]
    bolt_1#1: [nut_3#1, bolt_1#2, bolt_1#3, l-bracket_1#1, plate_1, bolt_1#4, nut_3#4, bolt_1#5, bolt_1#6, l-bracket_1#2]
    nut_3#1: [bolt_1#1, nut_3#2, nut_3#3, bolt_1#4, nut_3#4, nut_3#5, nut_3#6]
    bolt_1#2: [nut_3#2, l-bracket_1#1, plate_1, bolt_1#4, bolt_1#6, nut_3#6, l-bracket_1#2]
    nut_3#2: [bolt_1#2, nut_3#4, bolt_1#6, nut_3#6]
    bolt_1#3: [nut_3#3, l-bracket_1#1, plate_1, bolt_1#4, bolt_1#5, nut_3#5, l-bracket_1#2]
    nut_3#3: [bolt_1#3, nut_3#4, bolt_1#5, nut_3#5]
    l-bracket_1#1: [nut_1, bolt_1#1, bolt_1#2, bolt_1#3, bolt_1#4, bolt_1#5, bolt_1#6, l-bracket_1#2]
    plate_1: [bolt_1#1, bolt_1#2, bolt_1#3, bolt_1#4, bolt_1#5, bolt_1#6]
    bolt_1#4: [plate_1, nut_3#4, l-bracket_1#2]
    nut_3#4: [bolt_1#4]
    bolt_1#5: [plate_1, bolt_1#4, nut_3#5, l-bracket_1#2]
    nut_3#5: [nut_3#4, bolt_1#5]
    bolt_1#6: [plate_1, bolt_1#4, nut_3#6, l-bracket_1#2]
    nut_3#6: [nut_3#4, bolt_1#6]
    l-bracket_1#2: [nut_1, bolt_1#4, bolt_1#5, bolt_1#6]
  +y:
    nut_1: [rod_1]
    nut_2: [rod_1]
    rod_1: [nut_1, nut_2, l-bracket_1#1, l-bracket_1#2]
    bolt_1#1: [nut_3#1, l-bracket_1#1, plate_1]
    nut_3#1: [bolt_1#1]
    bolt_1#2: [nut_3#2, bolt_1#3, nut_3#3, l-bracket_1#1, plate_1]
    nut_3#2: [bolt_1#2, bolt_1#3, nut_3#3]
    bolt_1#3: [nut_3#3, l-bracket_1#1, plate_1]
    nut_3#3: [bolt_1#3]
    l-bracket_1#1: [rod_1, bolt_1#1, bolt_1#2, bolt_1#3]
    plate_1: [bolt_1#1, bolt_1#2, bolt_1#3, bolt_1#4, bolt_1#5, bolt_1#6]
    bolt_1#4: [plate_1, nut_3#4, l-bracket_1#2]
    nut_3#4: [bolt_1#4]
    bolt_1#5: [plate_1, nut_3#5, l-bracket_1#2]
    nut_3#5: [bolt_1#5]
    bolt_1#6: [plate_1, bolt_1#5, nut_3#5, nut_3#6, l-bracket_1#2]
    nut_3#6: [bolt_1#5, nut_3#5, bolt_1#6]
    l-bracket_1#2: [rod_1, bolt_1#4, bolt_1#5, bolt_1#6]
  +z:
    nut_1: [rod_1]
    nut_2: [rod_1]
    rod_1: [nut_1, nut_2, l-bracket_1#1, l-bracket_1#2]
    bolt_1#1: [rod_1]
    nut_3#1: [rod_1, bolt_1#1, l-bracket_1#1, plate_1]
    nut_3#2: [bolt_1#2, l-bracket_1#1, plate_1]
    nut_3#3: [bolt_1#3, l-bracket_1#1, plate_1]
    l-bracket_1#1: [rod_1, bolt_1#1, bolt_1#2, bolt_1#3]
    plate_1: [nut_1, nut_2, rod_1, bolt_1#1, bolt_1#2, bolt_1#3, l-bracket_1#1, bolt_1#4, bolt_1#5, bolt_1#6, l-bracket_1#2]
    bolt_1#4: [rod_1]
    nut_3#4: [rod_1, plate_1, bolt_1#4, l-bracket_1#2]
    nut_3#5: [plate_1, bolt_1#5, l-bracket_1#2]
    nut_3#6: [plate_1, bolt_1#6, l-bracket_1#2]
    l-bracket_1#2: [rod_1, bolt_1#4, bolt_1#5, bolt_1#6]
