# Defaults of system/sphSchemes.
kernel: {type: WendlandC2}             # smoothing kernel: WendlandC2 | CubicSpline | plugin
hdx: 1.5                               # h / dx, smoothing length over particle spacing [-]
cfl: 0.2                               # Courant number of the adaptive time step, in (0, 1]
timeIntegration: {type: Symplectic}    # Symplectic | Verlet
artificialViscosity: {type: Monaghan}  # Monaghan | none
densityDiffusion: {type: Fourtakas}    # Fourtakas | MolteniColagrossi | none
