# A 40 mm x 20 mm rectangular plate. Two stable resting edges per half turn.
name: rectangle
vertices: [[0, 0], [40, 0], [40, 20], [0, 20]]
