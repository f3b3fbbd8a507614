# Defaults of constant/geometry.
# dimension        required: 2 or 3
# particleSpacing  [m] required: initial lattice spacing dx
# domain: {min, max} [m] required: box that holds every particle (cell-list extent)
# blocks: list of {name, phase, shape, ...shape keys, hydrostatic}
# walls:  list of {name, shape, ...shape keys}
walls: []
blockEntry:          # defaults of each entry of blocks
  hydrostatic: true  # water blocks: start at hydrostatic density below the block's top surface
  initialStress: []  # soil blocks: [xx, yy, zz, xy] (2D) or [xx, yy, zz, xy, xz, yz] (3D) [Pa]; [] = zero
  geostatic: {}      # soil blocks: {K0: ratio}: add the geostatic stress below the block's top surface; {} = none
