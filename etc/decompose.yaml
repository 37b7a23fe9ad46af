# Defaults for system/decompose.yaml: how a parallel run is split. mpirun -np must match.
format: 1
numberOfRanks: 1
method: slabs             # slabs | blocks
direction: z              # slabs: the axis cut into slabs (x | y | z)
blocks: [1, 1, 1]         # blocks: ranks along x, y, z (product = numberOfRanks)
