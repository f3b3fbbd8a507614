# Defaults of constant/boundaryConditions: one entry per wall set, plus periodic axes.
periodic: []    # axes (x, y, z) along which the domain is periodic
