# Derived by hyperarc import from tests/cad/corpus/push_device/push_device.step
# tolerance 0.0005 of the model size (0.000259 file units; model diagonal 0.518), directions: auto (the axes; from the contacts: none)
# contacts: parts whose surfaces touch (within the tolerance, facing) or overlap;
#   free: directions along which the first part can start to leave the second;
#   depth: how far the two overlap (interference, file units), when they do;
#   clearance: the measured gap of a fit (surfaces facing each other across a small gap
#   on both sides of an axis: a shaft in a larger bore), file units; --cost entropy.
# blocking: direction -> part -> the parts it hits translating along it to infinity;
#   only one of each pair of opposite directions is listed, the reader adds the reverse.
# not watertight (blocking from the outer surface): ʦ:V, Pr_:V, P:V#2
# fasteners recognised (part: kind, why):
#   S:V: bolt, shape: a cylinder with a head 1.8x the shank
#   V#3: washer, shape: a ring around V#5's axis, round rim (0.98)
#   P:V#1: nut, shape: a ring around b:V's axis, polygonal rim (0.86)
#   Ħ:V: nut, shape: a ring around u:V's axis, polygonal rim (0.88)
#   UϦ:V: nut, shape: a ring around V#5's axis, polygonal rim (0.87)
#   ئ:V: washer, shape: a ring around V#5's axis, round rim (0.99)
#   Pک:V: washer, shape: a ring around p_Ŧ:V's axis, round rim (0.97)
#   V#5: bolt, shape: a cylinder with a head 1.8x the shank
#   V#6: washer, shape: a ring around p_:V's axis, round rim (0.97)
#   x:V: washer, shape: a ring around V#5's axis, round rim (0.99)
#   V#7: nut, shape: a ring around p_:V's axis, polygonal rim (0.85)
#   L: bolt, shape: a cylinder with a head 1.8x the shank
#   P_Ϧ:V: washer, shape: a ring around b:V's axis, round rim (0.99)
#   V#9: bolt, shape: a cylinder with a head 1.8x the shank
#   V#10: washer, shape: a ring around p_Ŧ:V's axis, round rim (0.97)
#   Pl:V: nut, shape: a ring around b:V's axis, polygonal rim (0.90)
#   V#11: nut, shape: a ring around p_:V's axis, round rim (0.98), modelled thread: right-hand helix, pitch 0.00398
#   V#12: bolt, shape: a cylinder with a head 1.8x the shank
#   i:V: washer, shape: a ring around u:V's axis, round rim (0.97)
#   d:V: nut, shape: a ring around V#20's axis, round rim (0.98), modelled thread: right-hand helix, pitch 0.004
#   ȋ:V: washer, shape: a ring around p_Ŧ:V's axis, round rim (0.98)
#   І_:V: bolt, shape: a cylinder with a head 1.8x the shank
#   p:V: washer, shape: a ring around b:V's axis, round rim (0.98)
#   V#14: bolt, shape: a cylinder with a head 1.8x the shank
#   V#15: nut, shape: a ring around V#5's axis, polygonal rim (0.94)
#   h:V#1: bolt, shape: a cylinder with a head 1.8x the shank
#   Pm:V: washer, shape: a ring around b:V's axis, round rim (0.99)
#   u:V: bolt, shape: a cylinder with a head 1.8x the shank
#   V#17: bolt, shape: a cylinder with a head 1.8x the shank
#   Ђ_:V: nut, shape: a ring around V#14's axis, polygonal rim (0.87)
#   P5:V: bolt, shape: a cylinder with a head 1.8x the shank
#   tq:V: nut, shape: a ring around V#20's axis, polygonal rim (0.94), modelled thread: right-hand helix, pitch 0.004
#   V#18: washer, shape: a ring around b:V's axis, round rim (0.96)
#   p_:V: bolt, shape: a cylinder with a head 1.8x the shank
#   Ph:V: washer, shape: a ring around p_:V's axis, round rim (0.98)
#   3:V: nut, shape: a ring around p_:V's axis, round rim (0.98), modelled thread: left-hand helix, pitch 0.00399
#   W:V: nut, shape: a ring around V#20's axis, polygonal rim (0.87)
#   PAw:V: rivet, shape: a cylinder with a round head through Ϳ:V, ٦:V, its tail free
#   hI:V: bolt, shape: a cylinder with a head 1.8x the shank
#   0_:V#2: washer, shape: a ring around V#5's axis, round rim (0.97)
#   0N_:V: washer, shape: a ring around V#14's axis, round rim (0.98)
#   V#20: bolt, shape: a cylinder with a head 1.8x the shank
#   b:V: bolt, shape: a cylinder with a head 1.8x the shank
#   Y:V: washer, shape: a ring around p_Ŧ:V's axis, round rim (0.98)
#   0:V: washer, shape: a ring around V#20's axis, round rim (0.99)
#   LI:V: nut, shape: a ring around V#20's axis, polygonal rim (0.92)
#   0_Z:V: washer, shape: a ring around p_:V's axis, round rim (0.95)
#   R:V: washer, shape: a ring around V#20's axis, round rim (0.96)
#   thread: P:V#1 on b:V, unscrews along +z (a nut around it)
#   thread: Ħ:V on u:V, unscrews along +z (a nut around it)
#   thread: UϦ:V on V#5, unscrews along +z (a nut around it)
#   thread: V#7 on p_:V, unscrews along +z (a nut around it)
#   thread: Pl:V on b:V, unscrews along +z (a nut around it)
#   thread: V#11 on p_:V, unscrews along +z (a nut around it; modelled thread: right-hand helix, pitch 0.00398)
#   thread: d:V on V#20, unscrews along +z (a nut around it; modelled thread: right-hand helix, pitch 0.004)
#   thread: V#15 on V#5, unscrews along +z (a nut around it)
#   thread: Ђ_:V on V#14, unscrews along +z (a nut around it)
#   thread: tq:V on V#20, unscrews along +z (a nut around it; modelled thread: right-hand helix, pitch 0.004)
#   thread: 3:V on p_:V, unscrews along +z (a nut around it; modelled thread: left-hand helix, pitch 0.00399)
#   thread: W:V on V#20, unscrews along +z (a nut around it)
#   thread: LI:V on V#20, unscrews along +z (a nut around it)
#   thread: S:V on C:V, unscrews along -y (its tip is in this part)
#   thread: L on C:V, unscrews along +y (its tip is in this part)
#   thread: V#9 on C:V, unscrews along -y (its tip is in this part)
#   thread: V#12 on C:V, unscrews along -y (its tip is in this part)
#   thread: І_:V on C:V, unscrews along +y (its tip is in this part)
#   thread: h:V#1 on C:V, unscrews along -y (its tip is in this part)
#   thread: V#17 on Pr_:V, unscrews along +y (its tip is in this part)
#   thread: P5:V on C:V, unscrews along +y (its tip is in this part)
#   thread: hI:V on C:V, unscrews along +y (its tip is in this part)
name: push_device
source: ../../tests/cad/corpus/push_device/push_device.step   # the meshes the report's 3D viewer draws
import_options: {tolerance: 0.0005, directions: auto, split: auto, resolution: 400, drop_small: 0.0, all_in_contact: false, deflection: 0.0001}   # the report reads the source so again
parts: [V#1, V#2, 'S:V', V#3, 'P:V#1', V#4, "P\u02A6:V", "\u0126:V", "U\u03E6:V", "\u0626:V", "P\u06A9:V", "\u02A6:V", "p_\u0166:V", "\u0666:V", V#5, V#6, 'x:V', '0_:V#1', V#7, V#8, L, "P_\u03E6:V", 'C:V', V#9, V#10, 'Pl:V', V#11, V#12, "\u0430c:V", 'i:V', 'd:V', V#13, "\u020B:V", "\u0406_:V", 'p:V', V#14, V#15, 'h:V#1', V#16, 'Pm:V', 'h:V#2', 'u:V', V#17, "\u0402_:V", 'P5:V', 'tq:V', 'Pr_:V', V#18, 'p_:V', V#19, 'Ph:V', '3:V', 'W:V', 'PAw:V', '0E:V', 'hI:V', '0_:V#2', '0N_:V', "\u037F:V", V#20, 'P:V#2', 'b:V', 'Y:V', '0:V', 'LI:V', '0_Z:V', 'R:V']
contacts:
  - {parts: [V#1, V#6], free: [-z], depth: 8.663e-06}
  - {parts: [V#1, 'C:V'], free: [-x, +y, -y], depth: 8.847e-05}
  - {parts: [V#1, '0_Z:V'], free: [+z], depth: 2.193e-05}
  - {parts: [V#2, "p_\u0166:V"], free: [-y], depth: 1.922e-05}
  - {parts: [V#2, V#10], free: [+x, -x, -y, +z, -z]}
  - {parts: ['S:V', 'C:V'], free: [+y, -y], depth: 0.000202}
  - {parts: ['S:V', 'P:V#2'], free: [-y], clearance: 9.805e-05}
  - {parts: [V#3, V#4], free: [+z], depth: 8.665e-06}
  - {parts: [V#3, "U\u03E6:V"], free: [+x, -x, +y, -y, -z]}
  - {parts: [V#3, V#5], free: [+z, -z], depth: 1.043e-05}
  - {parts: [V#3, 'x:V'], free: [+x, -x, +y, -y, +z]}
  - {parts: ['P:V#1', 'p:V'], free: [+x, -x, +y, -y, +z]}
  - {parts: ['P:V#1', 'b:V'], free: [+z, -z], depth: 8.101e-06}
  - {parts: [V#4, "\u0626:V"], free: [+z], depth: 2.228e-05}
  - {parts: [V#4, 'C:V'], free: [-x, +y, -y], depth: 9.588e-05}
  - {parts: ["P\u02A6:V", "\u0126:V"], free: [-z], clearance: 9.358e-05}
  - {parts: ["P\u02A6:V", "p_\u0166:V"], free: [+y, -y]}
  - {parts: ["P\u02A6:V", V#14], free: [+z, -z], clearance: 4.831e-05}
  - {parts: ["P\u02A6:V", 'u:V'], free: [+z, -z], clearance: 4.67e-05}
  - {parts: ["P\u02A6:V", "\u0402_:V"], free: [-z], clearance: 7.616e-05}
  - {parts: ["\u0126:V", 'u:V'], free: [+z], depth: 1.383e-05}
  - {parts: ["U\u03E6:V", V#5], free: [+z], depth: 1.27e-05}
  - {parts: ["\u0626:V", V#5], free: [+z, -z], depth: 1.072e-05}
  - {parts: ["\u0626:V", 'x:V'], free: [+x, -x, +y, -y, -z]}
  - {parts: ["\u0626:V", '0_:V#2'], free: [+x, -x, +y, -y, +z]}
  - {parts: ["P\u06A9:V", "p_\u0166:V"], free: [+y, -y], clearance: 0.0002491}
  - {parts: ["P\u06A9:V", V#19], free: [+x, -x, -y, +z, -z]}
  - {parts: ["P\u06A9:V", 'Y:V'], free: [+x, -x, +y, +z, -z]}
  - {parts: ["\u02A6:V", V#8], free: [+x, -x, -y, +z, -z]}
  - {parts: ["p_\u0166:V", V#10], free: [+y, -y], clearance: 0.000252}
  - {parts: ["p_\u0166:V", "\u020B:V"], free: [+y, -y]}
  - {parts: ["p_\u0166:V", 'h:V#2'], free: [-y], depth: 4.913e-05}
  - {parts: ["p_\u0166:V", 'Pr_:V'], free: [+y, -y], clearance: 0.001576}
  - {parts: ["p_\u0166:V", V#19], free: [+y, -y], depth: 1.533e-05}
  - {parts: ["p_\u0166:V", 'P:V#2'], free: [+y, -y], clearance: 0.001576}
  - {parts: ["p_\u0166:V", 'Y:V'], free: [+y], depth: 1.97e-05}
  - {parts: ["\u0666:V", V#16], free: [+x, -x, +y, +z, -z]}
  - {parts: ["\u0666:V", 'h:V#2'], free: [+y, -y], depth: 2.06e-05}
  - {parts: ["\u0666:V", V#17], free: [-y], clearance: 4.954e-05}
  - {parts: ["\u0666:V", 'PAw:V'], free: [-y], clearance: 5.039e-05}
  - {parts: ["\u0666:V", "\u037F:V"], free: [+x, -x, +y, +z, -z]}
  - {parts: [V#5, 'x:V'], free: [-z], depth: 8.392e-06}
  - {parts: [V#5, V#15], free: [+z, -z], clearance: 4.733e-05}
  - {parts: [V#5, '0E:V'], free: [-z], clearance: 4.691e-05}
  - {parts: [V#5, '0_:V#2'], free: [-z], depth: 7.799e-06}
  - {parts: [V#6, V#7], free: [+x, -x, +y, -y, -z]}
  - {parts: [V#6, 'p_:V'], free: [+z, -z], depth: 1.032e-05}
  - {parts: [V#6, '3:V'], free: [+x, -x, +y, -y, +z]}
  - {parts: ['0_:V#1', V#8], free: [+y, -y], clearance: 0.002004}
  - {parts: ['0_:V#1', V#14], free: [+x, -x, +y, -y, -z]}
  - {parts: ['0_:V#1', 'u:V'], free: [+x, -x, +y, -y, -z]}
  - {parts: ['0_:V#1', 'p_:V'], free: [+x, -x, +y, -y, -z]}
  - {parts: ['0_:V#1', '0E:V'], free: [+x, -x, +y, -y, -z]}
  - {parts: ['0_:V#1', 'b:V'], free: [+x, -x, +y, -y, -z]}
  - {parts: [V#7, 'p_:V'], free: [+z, -z], depth: 1.27e-05}
  - {parts: [L, 'C:V'], free: [+y, -y], depth: 0.0002018}
  - {parts: [L, 'Pr_:V'], free: [+y], clearance: 9.782e-05}
  - {parts: ["P_\u03E6:V", 'p:V'], free: [+x, -x, +y, -y, -z]}
  - {parts: ["P_\u03E6:V", V#18], free: [+x, -x, +y, -y, +z]}
  - {parts: ["P_\u03E6:V", 'b:V'], free: [+z], depth: 1.213e-05}
  - {parts: ['C:V', V#9], free: [+y, -y], depth: 0.0002052}
  - {parts: ['C:V', V#12], free: [+y, -y], depth: 0.0002027}
  - {parts: ['C:V', "\u0430c:V"], free: [-x, +y, -y], depth: 8.58e-05}
  - {parts: ['C:V', V#13], free: [-x, +y, -y], depth: 7.082e-05}
  - {parts: ['C:V', "\u0406_:V"], free: [+y, -y], depth: 0.0002034}
  - {parts: ['C:V', 'h:V#1'], free: [+y, -y], depth: 0.0002019}
  - {parts: ['C:V', 'P5:V'], free: [+y, -y], depth: 0.0002023}
  - {parts: ['C:V', 'Pr_:V'], free: [+x, -x, -y, +z, -z]}
  - {parts: ['C:V', 'hI:V'], free: [-y], depth: 0.0002021}
  - {parts: ['C:V', 'P:V#2'], free: [+x, -x, +y, +z, -z]}
  - {parts: [V#9, 'P:V#2'], free: [-y], clearance: 9.795e-05}
  - {parts: [V#10, "\u020B:V"], free: [+x, -x, -y, +z, -z]}
  - {parts: ['Pl:V', 'Pm:V'], free: [+x, -x, +y, -y, -z]}
  - {parts: ['Pl:V', '0E:V'], free: [+z], clearance: 4.598e-05}
  - {parts: ['Pl:V', 'b:V'], free: [+z, -z], depth: 1.049e-05}
  - {parts: [V#11, 'p_:V'], free: [+z], depth: 7.773e-06}
  - {parts: [V#11, 'Ph:V'], free: [+x, -x, +y, -y, +z]}
  - {parts: [V#11, '0_Z:V'], free: [+x, -x, +y, -y, -z]}
  - {parts: [V#12, 'P:V#2'], free: [-y], clearance: 9.787e-05}
  - {parts: ["\u0430c:V", 'p:V'], free: [-z], depth: 8.648e-06}
  - {parts: ["\u0430c:V", V#18], free: [+z], depth: 2.178e-05}
  - {parts: ['i:V', 'u:V'], free: [+z, -z], clearance: 4.626e-05}
  - {parts: ['i:V', '0E:V'], free: [+x, -x, +y, -y, +z]}
  - {parts: ['d:V', V#20], free: [+z], depth: 1.211e-05}
  - {parts: ['d:V', '0:V'], free: [+x, -x, +y, -y, +z]}
  - {parts: ['d:V', 'R:V'], free: [+x, -x, +y, -y, -z]}
  - {parts: [V#13, '0:V'], free: [+z], depth: 2.195e-05}
  - {parts: [V#13, 'R:V'], free: [-z], depth: 8.727e-06}
  - {parts: ["\u020B:V", 'Pr_:V'], free: [-y], clearance: 4.922e-05}
  - {parts: ["\u0406_:V", 'Pr_:V'], free: [+y], clearance: 9.796e-05}
  - {parts: ['p:V', 'b:V'], free: [+z, -z], depth: 1.28e-05}
  - {parts: [V#14, "\u0402_:V"], free: [-z], depth: 1.523e-05}
  - {parts: [V#14, '0E:V'], free: [-z], clearance: 4.756e-05}
  - {parts: [V#14, '0N_:V'], free: [+z, -z], clearance: 4.633e-05}
  - {parts: [V#15, '0E:V'], free: [+x, -x, +y, -y, +z]}
  - {parts: [V#15, '0_:V#2'], free: [+x, -x, +y, -y, -z]}
  - {parts: ['h:V#1', 'P:V#2'], free: [-y], clearance: 9.782e-05}
  - {parts: [V#16, V#17], free: [+y, -y], clearance: 4.67e-05}
  - {parts: [V#16, 'Pr_:V'], free: [+x, -x, +y, +z, -z]}
  - {parts: ['Pm:V', V#18], free: [+x, -x, +y, -y, -z]}
  - {parts: ['Pm:V', 'b:V'], free: [], depth: 1.005e-05}
  - {parts: ['u:V', '0E:V'], free: [-z], clearance: 4.784e-05}
  - {parts: [V#17, 'Pr_:V'], free: [+y], depth: 0.000398}
  - {parts: ['P5:V', 'Pr_:V'], free: [+y], clearance: 9.788e-05}
  - {parts: ['tq:V', V#20], free: [+z], depth: 9.954e-06}
  - {parts: ['tq:V', '0:V'], free: [+x, -x, +y, -y, -z]}
  - {parts: ['tq:V', 'LI:V'], free: [+x, -x, +y, -y, +z]}
  - {parts: ['Pr_:V', 'PAw:V'], free: [-y], depth: 0.0003981}
  - {parts: ['Pr_:V', 'hI:V'], free: [-y], clearance: 9.795e-05}
  - {parts: ['Pr_:V', "\u037F:V"], free: [+x, -x, -y, +z, -z]}
  - {parts: [V#18, 'b:V'], free: [+z, -z], depth: 1.017e-05}
  - {parts: ['p_:V', 'Ph:V'], free: [+z, -z], clearance: 4.72e-05}
  - {parts: ['p_:V', '3:V'], free: [+z, -z], depth: 8.482e-06}
  - {parts: ['p_:V', '0E:V'], free: [-z], clearance: 4.727e-05}
  - {parts: ['p_:V', '0_Z:V'], free: [+z, -z], depth: 1.064e-05}
  - {parts: ['Ph:V', '0E:V'], free: [+x, -x, +y, -y, +z]}
  - {parts: ['3:V', '0_Z:V'], free: [+x, -x, +y, -y, +z]}
  - {parts: ['W:V', V#20], free: [+z, -z], depth: 8.306e-06}
  - {parts: ['W:V', 'R:V'], free: [+x, -x, +y, -y, +z]}
  - {parts: ['PAw:V', "\u037F:V"], free: [+y, -y], clearance: 4.748e-05}
  - {parts: ['0E:V', '0N_:V'], free: [+x, -x, +y, -y, -z]}
  - {parts: ['0E:V', V#20], free: [+x, -x, +y, -y, +z]}
  - {parts: ['0E:V', 'b:V'], free: [+x, -x, +y, -y, +z]}
  - {parts: ['0E:V', 'LI:V'], free: [-z], clearance: 4.39e-05}
  - {parts: [V#20, '0:V'], free: [-z], depth: 1.023e-05}
  - {parts: [V#20, 'LI:V'], free: [+z, -z], depth: 1.045e-05}
  - {parts: [V#20, 'R:V'], free: [+z, -z], depth: 1.272e-05}
  - {parts: ['P:V#2', 'Y:V'], free: [-y], clearance: 5.929e-05}
# attachments: from the fasteners recognised (a thread unscrews along axis)
attachments:
  - {parts: ['P:V#1', 'b:V'], kind: thread, axis: +z, name: 'P:V#1 on b:V'}
  - {parts: ["\u0126:V", 'u:V'], kind: thread, axis: +z, name: "\u0126:V on u:V"}
  - {parts: ["U\u03E6:V", V#5], kind: thread, axis: +z, name: "U\u03E6:V on V#5"}
  - {parts: [V#7, 'p_:V'], kind: thread, axis: +z, name: 'V#7 on p_:V'}
  - {parts: ['Pl:V', 'b:V'], kind: thread, axis: +z, name: 'Pl:V on b:V'}
  - {parts: [V#11, 'p_:V'], kind: thread, axis: +z, name: 'V#11 on p_:V'}
  - {parts: ['d:V', V#20], kind: thread, axis: +z, name: 'd:V on V#20'}
  - {parts: [V#15, V#5], kind: thread, axis: +z, name: V#15 on V#5}
  - {parts: ["\u0402_:V", V#14], kind: thread, axis: +z, name: "\u0402_:V on V#14"}
  - {parts: ['tq:V', V#20], kind: thread, axis: +z, name: 'tq:V on V#20'}
  - {parts: ['3:V', 'p_:V'], kind: thread, axis: +z, name: '3:V on p_:V'}
  - {parts: ['W:V', V#20], kind: thread, axis: +z, name: 'W:V on V#20'}
  - {parts: ['LI:V', V#20], kind: thread, axis: +z, name: 'LI:V on V#20'}
  - {parts: ['S:V', 'C:V'], kind: thread, axis: -y, name: 'S:V on C:V'}
  - {parts: [L, 'C:V'], kind: thread, axis: +y, name: 'L on C:V'}
  - {parts: [V#9, 'C:V'], kind: thread, axis: -y, name: 'V#9 on C:V'}
  - {parts: [V#12, 'C:V'], kind: thread, axis: -y, name: 'V#12 on C:V'}
  - {parts: ["\u0406_:V", 'C:V'], kind: thread, axis: +y, name: "\u0406_:V on C:V"}
  - {parts: ['h:V#1', 'C:V'], kind: thread, axis: -y, name: 'h:V#1 on C:V'}
  - {parts: [V#17, 'Pr_:V'], kind: thread, axis: +y, name: 'V#17 on Pr_:V'}
  - {parts: ['P5:V', 'C:V'], kind: thread, axis: +y, name: 'P5:V on C:V'}
  - {parts: ['hI:V', 'C:V'], kind: thread, axis: +y, name: 'hI:V on C:V'}
  - {parts: ['PAw:V', "\u0666:V", 'Pr_:V', "\u037F:V"], kind: rivet, name: 'PAw:V'}
# groups: parts that plan as one (trapped_1: parts trapped inside others, found by the import)
groups:
  trapped_1: ['Pl:V', 'Pm:V', '0E:V', 'b:V']
# no clear up direction (31 of 42 face contacts lie across z; the largest part, C:V, is on the +z side; not set: under gravity +z no first operation leaves both sides standing, while without it the product comes apart): stability by contacts
blocking:
  +x:
    V#1: [V#6, 'C:V', 'p_:V', '3:V', '0_Z:V']
    V#2: ["p_\u0166:V", L, 'C:V']
    'S:V': ["P\u06A9:V", "p_\u0166:V", 'C:V', 'h:V#1', V#19, 'P:V#2', 'Y:V']
    V#3: [V#4, V#5, 'C:V']
    'P:V#1': [V#7, 'C:V', 'p_:V', 'b:V']
    V#4: [V#3, "\u0626:V", V#5, 'x:V', 'C:V']
    "P\u02A6:V": ["\u0126:V", "p_\u0166:V", 'C:V', V#14, 'u:V', "\u0402_:V"]
    "\u0126:V": ["P\u02A6:V", 'C:V', 'u:V']
    "U\u03E6:V": [V#5, 'C:V']
    "\u0626:V": [V#4, V#5, 'C:V']
    "P\u06A9:V": ["p_\u0166:V", 'C:V', 'h:V#1']
    "\u02A6:V": [V#8]
    "p_\u0166:V": [V#1, V#2, V#3, V#4, "P\u02A6:V", "\u0126:V", "\u0626:V", "P\u06A9:V", V#5, V#6, 'x:V', L, 'C:V', V#10, V#11, "\u020B:V", V#15, 'h:V#1', 'h:V#2', 'u:V', 'Pr_:V', 'p_:V', V#19, 'Ph:V', '3:V', '0_:V#2', 'P:V#2', 'Y:V', '0_Z:V']
    "\u0666:V": ['h:V#2', V#17, 'PAw:V']
    V#5: [V#3, V#4, "U\u03E6:V", "\u0626:V", 'x:V', 'C:V', V#15, '0E:V', '0_:V#2']
    V#6: [V#1, 'C:V', 'p_:V']
    'x:V': [V#4, V#5, 'C:V']
    '0_:V#1': [V#8]
    V#7: ['C:V', 'p_:V']
    V#8: ["\u02A6:V", '0_:V#1']
    L: ['C:V', 'Pr_:V']
    "P_\u03E6:V": [V#1, "p_\u0166:V", 'C:V', "\u0430c:V", 'p_:V', '3:V', 'b:V']
    'C:V': [V#2, 'S:V', V#3, 'P:V#1', "P\u02A6:V", "\u0126:V", "U\u03E6:V", "\u0626:V", "P\u06A9:V", "p_\u0166:V", V#5, V#6, 'x:V', V#7, L, "P_\u03E6:V", V#9, V#10, 'Pl:V', V#11, V#12, "\u0430c:V", 'i:V', 'd:V', V#13, "\u020B:V", "\u0406_:V", 'p:V', V#14, V#15, 'h:V#1', 'Pm:V', 'u:V', "\u0402_:V", 'P5:V', 'tq:V', V#18, 'p_:V', V#19, 'Ph:V', '3:V', 'W:V', 'hI:V', '0_:V#2', '0N_:V', V#20, 'b:V', '0:V', 'LI:V', '0_Z:V', 'R:V']
    V#9: ['C:V', V#12, 'P:V#2']
    V#10: ["p_\u0166:V", L, 'C:V']
    'Pl:V': ["p_\u0166:V", 'C:V', 'p_:V', 'Ph:V', '0E:V', 'b:V']
    V#11: ['C:V', 'p_:V']
    V#12: ['C:V', 'P:V#2']
    "\u0430c:V": [V#1, "p_\u0166:V", V#6, "P_\u03E6:V", 'p:V', V#18, 'p_:V', '3:V', 'b:V', '0_Z:V']
    'i:V': ['C:V', 'u:V']
    'd:V': [V#4, "p_\u0166:V", V#5, 'x:V', 'C:V', V#13, V#20]
    V#13: [V#3, V#4, "\u0626:V", "p_\u0166:V", V#5, 'x:V', 'd:V', V#20, '0:V', 'R:V']
    "\u020B:V": ["p_\u0166:V", L, 'C:V', 'Pr_:V']
    "\u0406_:V": ['C:V', V#17, 'Pr_:V']
    'p:V': [V#1, "p_\u0166:V", V#6, 'C:V', "\u0430c:V", 'p_:V', 'b:V']
    V#14: ["P\u02A6:V", "\u0126:V", "p_\u0166:V", 'C:V', 'i:V', 'u:V', "\u0402_:V", '0E:V', '0N_:V']
    V#15: [V#5, 'C:V']
    'h:V#1': ['C:V', 'P:V#2']
    V#16: [V#17]
    'Pm:V': ["p_\u0166:V", 'C:V', V#11, 'p_:V', 'b:V']
    'h:V#2': ["p_\u0166:V", "\u0666:V"]
    'u:V': ["P\u02A6:V", "\u0126:V", 'C:V', 'i:V', '0E:V']
    V#17: ["\u0666:V", V#16, 'Pr_:V']
    "\u0402_:V": ["P\u02A6:V", "\u0126:V", "p_\u0166:V", 'C:V', V#14, 'u:V']
    'P5:V': [V#2, "p_\u0166:V", L, 'C:V', V#10, "\u020B:V", 'Pr_:V']
    'tq:V': ["p_\u0166:V", V#5, 'C:V', '0_:V#2', V#20]
    'Pr_:V': ["p_\u0166:V", L, "\u020B:V", "\u0406_:V", V#17, 'P5:V', 'PAw:V', 'hI:V']
    V#18: [V#1, "p_\u0166:V", 'C:V', "\u0430c:V", 'p_:V', 'b:V', '0_Z:V']
    'p_:V': [V#1, V#6, V#7, 'C:V', V#11, 'Ph:V', '3:V', '0E:V', '0_Z:V']
    V#19: ["p_\u0166:V", 'C:V', 'h:V#1']
    'Ph:V': ['C:V', 'p_:V']
    '3:V': [V#1, 'C:V', 'p_:V']
    'W:V': ["U\u03E6:V", V#5, 'C:V', V#20]
    'PAw:V': ["\u0666:V", "\u0406_:V", V#16, V#17, 'Pr_:V', 'hI:V', "\u037F:V"]
    '0E:V': [V#5, 'Pl:V', V#14, 'u:V', 'p_:V', V#20, 'b:V', 'LI:V']
    'hI:V': ['C:V', "\u0406_:V", V#17, 'Pr_:V']
    '0_:V#2': [V#5, 'C:V']
    '0N_:V': ['C:V', 'i:V', V#14, 'u:V']
    "\u037F:V": [V#16, V#17, 'PAw:V']
    V#20: [V#3, V#4, "U\u03E6:V", "\u0626:V", "p_\u0166:V", V#5, 'x:V', 'C:V', 'd:V', V#13, V#15, 'tq:V', 'W:V', '0E:V', '0_:V#2', '0:V', 'LI:V', 'R:V']
    'P:V#2': ['S:V', "p_\u0166:V", V#9, V#12, 'h:V#1', 'Y:V']
    'b:V': [V#1, 'P:V#1', "p_\u0166:V", V#6, V#7, "P_\u03E6:V", 'C:V', 'Pl:V', V#11, "\u0430c:V", 'p:V', 'Pm:V', V#18, 'p_:V', 'Ph:V', '3:V', '0E:V', '0_Z:V']
    'Y:V': ["p_\u0166:V", 'h:V#1', 'P:V#2']
    '0:V': [V#4, "\u0626:V", "p_\u0166:V", V#5, 'C:V', V#13, V#20]
    'LI:V': ["p_\u0166:V", V#5, 'C:V', V#15, '0E:V', V#20]
    '0_Z:V': [V#1, 'C:V', 'p_:V']
    'R:V': [V#3, V#4, "p_\u0166:V", V#5, 'C:V', V#13, V#20]
  +y:
    V#1: [V#2, V#3, V#4, "P\u02A6:V", "\u0126:V", "\u0626:V", "\u0666:V", V#5, V#6, 'x:V', "\u020B:V", 'h:V#2', 'u:V', 'Pr_:V', 'p_:V', '3:V', '0_Z:V']
    V#2: ["p_\u0166:V", "\u0666:V", V#10, "\u020B:V", 'h:V#2', 'Pr_:V']
    'S:V': ["\u0666:V", 'C:V', 'P5:V', 'Pr_:V', 'P:V#2']
    V#3: [V#4, "\u0666:V", V#5, 'h:V#2', 'Pr_:V']
    'P:V#1': ["\u0666:V", 'Pr_:V', 'W:V', V#20, 'b:V']
    V#4: [V#2, V#3, "\u0626:V", "\u0666:V", V#5, 'x:V', "\u020B:V", 'h:V#2', 'Pr_:V']
    "P\u02A6:V": [V#2, V#3, V#4, "\u0126:V", "\u0626:V", "\u0666:V", V#5, 'x:V', V#10, 'd:V', V#13, "\u020B:V", V#14, V#15, 'h:V#2', 'u:V', "\u0402_:V", 'tq:V', 'Pr_:V', '0_:V#2', V#20, '0:V', 'LI:V', 'R:V']
    "\u0126:V": [V#2, V#3, V#4, "P\u02A6:V", "\u0626:V", "\u0666:V", V#5, 'x:V', "\u020B:V", 'h:V#2', 'u:V', 'Pr_:V']
    "U\u03E6:V": ["\u0666:V", V#5, 'Pr_:V']
    "\u0626:V": [V#4, "\u0666:V", V#5, 'h:V#2', 'Pr_:V']
    "P\u06A9:V": [V#2, "P\u02A6:V", "\u0666:V", V#10, "\u020B:V", 'h:V#2', 'Pr_:V', V#19]
    "\u02A6:V": [V#2, "P\u02A6:V", "P\u06A9:V", "\u0666:V", V#5, '0_:V#1', V#8, V#10, 'Pl:V', 'i:V', "\u020B:V", V#14, V#15, 'h:V#2', 'u:V', 'Pr_:V', 'p_:V', V#19, 'Ph:V', '0E:V', '0N_:V', V#20, 'P:V#2', 'b:V', 'Y:V', 'LI:V']
    "p_\u0166:V": ["\u0666:V", 'h:V#2']
    "\u0666:V": [V#17, 'PAw:V']
    V#5: [V#3, V#4, "U\u03E6:V", "\u0626:V", "\u0666:V", 'x:V', V#15, 'Pr_:V', '0E:V', '0_:V#2']
    V#6: [V#1, V#3, V#4, "P\u02A6:V", "\u0126:V", "\u0666:V", V#5, 'h:V#2', 'u:V', 'Pr_:V', 'p_:V']
    'x:V': [V#4, "\u0666:V", V#5, 'Pr_:V']
    '0_:V#1': ["\u0666:V", 'Pr_:V']
    V#7: ["U\u03E6:V", "\u0666:V", V#5, 'Pr_:V', 'p_:V']
    V#8: ["\u0666:V", '0_:V#1']
    L: ["\u0666:V"]
    "P_\u03E6:V": ["P\u02A6:V", "\u0666:V", "\u0430c:V", 'd:V', V#13, V#14, "\u0402_:V", 'Pr_:V', V#20, 'b:V']
    'C:V': ["\u0666:V", L, "\u0406_:V", V#16, V#17, 'P5:V', 'Pr_:V', 'PAw:V', 'hI:V', "\u037F:V"]
    V#9: ["\u0666:V", 'C:V', 'Pr_:V', 'hI:V', 'P:V#2']
    V#10: ["\u0666:V", "\u020B:V", 'h:V#2', 'Pr_:V']
    'Pl:V': ["P\u02A6:V", "\u0666:V", V#14, 'Pr_:V', '0E:V', '0N_:V', V#20, 'b:V', 'LI:V']
    V#11: ["P\u02A6:V", "\u0666:V", V#5, 'u:V', 'Pr_:V', 'p_:V', '0_:V#2']
    V#12: ["\u0666:V", 'C:V', "\u0406_:V", 'Pr_:V', 'P:V#2']
    "\u0430c:V": [V#2, "P\u02A6:V", "\u0666:V", "P_\u03E6:V", 'd:V', V#13, "\u020B:V", 'p:V', V#14, 'h:V#2', "\u0402_:V", 'Pr_:V', V#18, V#20, 'b:V', '0:V', 'R:V']
    'i:V': ["\u0666:V", V#5, V#15, 'h:V#2', 'u:V', 'Pr_:V']
    'd:V': ["\u0666:V", V#13, 'Pr_:V', V#20]
    V#13: [V#2, "\u0666:V", 'd:V', "\u020B:V", 'h:V#2', 'Pr_:V', V#20, '0:V', 'R:V']
    "\u020B:V": ["\u0666:V", 'h:V#2', 'Pr_:V']
    "\u0406_:V": ["\u0666:V"]
    'p:V': ["P\u02A6:V", "\u0666:V", "\u0430c:V", V#13, V#14, 'h:V#2', "\u0402_:V", 'Pr_:V', V#20, 'b:V', 'R:V']
    V#14: ["P\u02A6:V", "\u0666:V", 'd:V', V#13, "\u020B:V", 'h:V#2', "\u0402_:V", 'tq:V', 'Pr_:V', '0E:V', '0N_:V', V#20, '0:V', 'LI:V', 'R:V']
    V#15: ["\u0666:V", V#5, 'h:V#2', 'Pr_:V']
    'h:V#1': ["\u0666:V", L, 'C:V', 'Pr_:V', 'P:V#2']
    V#16: ["\u0666:V", V#17]
    'Pm:V': ["P\u02A6:V", "\u0666:V", V#14, 'tq:V', 'Pr_:V', V#20, 'b:V']
    'h:V#2': ["\u0666:V"]
    'u:V': [V#3, V#4, "P\u02A6:V", "\u0126:V", "\u0626:V", "\u0666:V", V#5, 'x:V', 'i:V', "\u020B:V", V#15, 'h:V#2', 'Pr_:V', '0E:V', '0_:V#2']
    "\u0402_:V": [V#2, "P\u02A6:V", "\u0666:V", 'd:V', V#13, "\u020B:V", V#14, 'h:V#2', 'Pr_:V', V#20, '0:V', 'R:V']
    'P5:V': ["\u0666:V"]
    'tq:V': ["\u0666:V", 'Pr_:V', V#20]
    'Pr_:V': ["\u0666:V", L, "\u0406_:V", V#16, 'h:V#2', V#17, 'P5:V', 'PAw:V', 'hI:V', "\u037F:V"]
    V#18: ["P\u02A6:V", "\u0666:V", "\u0430c:V", V#13, V#14, 'h:V#2', "\u0402_:V", 'Pr_:V', V#20, 'b:V', '0:V']
    'p_:V': [V#1, V#3, V#4, "P\u02A6:V", "\u0126:V", "U\u03E6:V", "\u0626:V", "\u0666:V", V#5, V#6, 'x:V', V#7, V#11, 'i:V', V#15, 'u:V', 'Pr_:V', 'Ph:V', '3:V', '0E:V', '0_:V#2', '0_Z:V']
    V#19: [V#1, V#2, V#4, "P\u02A6:V", "\u0126:V", "\u0666:V", V#10, "\u0430c:V", V#13, "\u020B:V", 'h:V#2', "\u0402_:V", 'Pr_:V']
    'Ph:V': ["P\u02A6:V", "\u0666:V", V#5, 'i:V', V#15, 'h:V#2', 'u:V', 'Pr_:V', 'p_:V']
    '3:V': [V#1, V#4, "P\u02A6:V", "\u0126:V", "\u0666:V", V#5, 'x:V', 'u:V', 'Pr_:V', 'p_:V']
    'W:V': ["\u0666:V", 'Pr_:V', V#20]
    '0E:V': ["\u0666:V", V#5, 'Pl:V', V#14, 'h:V#2', 'u:V', 'Pr_:V', 'p_:V', V#20, 'b:V', 'LI:V']
    'hI:V': ["\u0666:V"]
    '0_:V#2': ["\u0666:V", V#5, 'Pr_:V']
    '0N_:V': ["\u0666:V", V#14, 'h:V#2', 'Pr_:V', V#20, 'LI:V']
    "\u037F:V": ["\u0666:V", 'PAw:V']
    V#20: ["\u0666:V", 'd:V', V#13, 'tq:V', 'Pr_:V', 'W:V', '0E:V', '0:V', 'LI:V', 'R:V']
    'P:V#2': [V#1, V#2, V#3, 'P:V#1', V#4, "P\u02A6:V", "\u0126:V", "U\u03E6:V", "\u0626:V", "P\u06A9:V", "\u0666:V", V#5, V#6, 'x:V', '0_:V#1', V#7, L, "P_\u03E6:V", 'C:V', V#10, 'Pl:V', V#11, "\u0430c:V", 'i:V', 'd:V', V#13, "\u020B:V", "\u0406_:V", 'p:V', V#14, V#15, V#16, 'Pm:V', 'h:V#2', 'u:V', V#17, "\u0402_:V", 'P5:V', 'tq:V', 'Pr_:V', V#18, 'p_:V', V#19, 'Ph:V', '3:V', 'W:V', 'PAw:V', '0E:V', 'hI:V', '0_:V#2', '0N_:V', "\u037F:V", V#20, 'b:V', 'Y:V', '0:V', 'LI:V', '0_Z:V', 'R:V']
    'b:V': ['P:V#1', "P\u02A6:V", "\u0666:V", "P_\u03E6:V", 'Pl:V', "\u0430c:V", 'd:V', V#13, 'p:V', V#14, 'Pm:V', "\u0402_:V", 'tq:V', 'Pr_:V', V#18, 'W:V', '0E:V', '0N_:V', V#20, '0:V', 'LI:V', 'R:V']
    'Y:V': [V#1, V#2, V#4, "P\u02A6:V", "\u0126:V", "P\u06A9:V", "p_\u0166:V", "\u0666:V", V#10, "\u0430c:V", V#13, "\u020B:V", V#14, 'h:V#2', 'u:V', "\u0402_:V", 'Pr_:V', V#19]
    '0:V': ["\u0666:V", V#13, 'h:V#2', 'Pr_:V', V#20]
    'LI:V': ["\u0666:V", 'Pr_:V', '0E:V', V#20]
    '0_Z:V': [V#1, V#4, "P\u02A6:V", "\u0126:V", "\u0626:V", "\u0666:V", V#5, 'h:V#2', 'u:V', 'Pr_:V', 'p_:V']
    'R:V': ["\u0666:V", V#13, 'h:V#2', 'Pr_:V', V#20]
  +z:
    V#1: [V#6, V#7, 'C:V']
    V#2: ["p_\u0166:V", 'C:V']
    'S:V': ['C:V', 'P:V#2']
    V#3: ["U\u03E6:V", 'C:V']
    'P:V#1': ['C:V']
    V#4: [V#3, "U\u03E6:V", 'C:V']
    "P\u02A6:V": ["\u0126:V", "p_\u0166:V", 'C:V', "\u0402_:V"]
    "\u0126:V": ['C:V']
    "U\u03E6:V": ['C:V']
    "\u0626:V": [V#3, V#4, "U\u03E6:V", 'x:V', 'C:V']
    "P\u06A9:V": ["p_\u0166:V", 'C:V']
    "\u02A6:V": [V#8]
    "p_\u0166:V": [V#2, "P\u02A6:V", "P\u06A9:V", 'C:V', V#10, "\u020B:V", 'h:V#2', 'Pr_:V', V#19, 'P:V#2', 'Y:V']
    "\u0666:V": ['h:V#2', V#17, 'PAw:V', "\u037F:V"]
    V#5: [V#3, V#4, "U\u03E6:V", "\u0626:V", 'x:V', 'C:V', V#15, '0E:V', '0_:V#2']
    V#6: [V#7, 'C:V']
    'x:V': [V#3, "U\u03E6:V", 'C:V']
    '0_:V#1': [V#1, 'P:V#1', "P\u02A6:V", "\u0126:V", "p_\u0166:V", V#6, V#7, V#8, "P_\u03E6:V", 'C:V', 'Pl:V', V#11, "\u0430c:V", 'i:V', 'p:V', V#14, 'Pm:V', 'u:V', "\u0402_:V", V#18, 'p_:V', 'Ph:V', '3:V', '0E:V', '0N_:V', 'b:V', '0_Z:V']
    V#7: ['C:V']
    V#8: ["P\u06A9:V", "\u02A6:V", "p_\u0166:V", '0_:V#1', 'C:V', V#19, 'P:V#2', 'Y:V']
    L: ['C:V', 'Pr_:V']
    "P_\u03E6:V": ['P:V#1', 'C:V', 'p:V']
    'C:V': [V#1, 'S:V', V#4, L, V#9, V#12, "\u0430c:V", V#13, "\u0406_:V", 'h:V#1', 'P5:V', 'hI:V']
    V#9: ['C:V', 'P:V#2']
    V#10: ["p_\u0166:V", 'C:V']
    'Pl:V': ['P:V#1', "P_\u03E6:V", 'C:V', "\u0430c:V", 'p:V', 'Pm:V', V#18]
    V#11: [V#6, V#7, 'C:V', '3:V', '0_Z:V']
    V#12: ['C:V', 'P:V#2']
    "\u0430c:V": ['P:V#1', 'C:V', 'p:V']
    'i:V': ["P\u02A6:V", "\u0126:V", 'C:V']
    'd:V': ['C:V', 'W:V', 'R:V']
    V#13: ['C:V', 'W:V', 'R:V']
    "\u020B:V": ["p_\u0166:V", 'C:V', "\u0406_:V", 'Pr_:V']
    "\u0406_:V": ['C:V', 'Pr_:V']
    'p:V': ['P:V#1', 'C:V']
    V#14: ["P\u02A6:V", 'C:V', "\u0402_:V", '0E:V', '0N_:V']
    V#15: [V#3, V#4, "U\u03E6:V", "\u0626:V", 'x:V', 'C:V', '0_:V#2']
    'h:V#1': ['C:V', 'P:V#2']
    V#16: [V#17]
    'Pm:V': ['P:V#1', "P_\u03E6:V", 'C:V', 'p:V', V#18]
    'h:V#2': ["p_\u0166:V", "\u0666:V"]
    'u:V': ["P\u02A6:V", "\u0126:V", 'C:V', 'i:V', '0E:V']
    V#17: ["\u0666:V", V#16, 'Pr_:V']
    "\u0402_:V": ['C:V']
    'P5:V': ['C:V', 'Pr_:V']
    'tq:V': ['C:V', 'd:V', 'W:V', '0:V', 'R:V']
    'Pr_:V': ["p_\u0166:V", L, "\u020B:V", "\u0406_:V", V#17, 'P5:V', 'PAw:V', 'hI:V']
    V#18: ['P:V#1', "P_\u03E6:V", 'C:V', "\u0430c:V", 'p:V']
    'p_:V': [V#1, V#6, V#7, 'C:V', V#11, 'Ph:V', '3:V', '0E:V', '0_Z:V']
    V#19: ["p_\u0166:V", 'C:V']
    'Ph:V': [V#1, V#6, V#7, 'C:V', V#11, '3:V', '0_Z:V']
    '3:V': [V#6, V#7, 'C:V']
    'W:V': ['C:V']
    'PAw:V': ["\u0666:V", 'Pr_:V', "\u037F:V"]
    '0E:V': [V#1, V#3, 'P:V#1', V#4, "P\u02A6:V", "\u0126:V", "U\u03E6:V", "\u0626:V", "p_\u0166:V", V#6, 'x:V', V#7, "P_\u03E6:V", 'C:V', 'Pl:V', V#11, "\u0430c:V", 'i:V', 'd:V', V#13, 'p:V', V#15, 'Pm:V', "\u0402_:V", 'tq:V', V#18, 'Ph:V', '3:V', 'W:V', '0_:V#2', '0N_:V', '0:V', 'LI:V', '0_Z:V', 'R:V']
    'hI:V': ['C:V', 'Pr_:V']
    '0_:V#2': [V#3, "U\u03E6:V", "\u0626:V", 'x:V', 'C:V']
    '0N_:V': ["P\u02A6:V", 'C:V', "\u0402_:V"]
    "\u037F:V": ['PAw:V']
    V#20: ['C:V', 'd:V', V#13, 'tq:V', 'W:V', '0E:V', '0:V', 'LI:V', 'R:V']
    'P:V#2': ['S:V', "p_\u0166:V", V#9, V#12, 'h:V#1', 'Y:V']
    'b:V': ['P:V#1', "P_\u03E6:V", 'C:V', 'Pl:V', "\u0430c:V", 'p:V', 'Pm:V', V#18, '0E:V']
    'Y:V': ["p_\u0166:V", V#12, 'P:V#2']
    '0:V': ['C:V', 'd:V', V#13, 'W:V', 'R:V']
    'LI:V': ['C:V', 'd:V', V#13, 'tq:V', 'W:V', '0:V', 'R:V']
    '0_Z:V': [V#1, V#6, V#7, 'C:V', '3:V']
    'R:V': ['C:V', 'W:V']
