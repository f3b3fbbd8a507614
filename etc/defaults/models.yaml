# Default parameters of each model, by category and name (the `type` selected in a case).
kernel:
  WendlandC2: {}
  CubicSpline: {}
eos:
  Tait: {gamma: 7}           # gamma [-]: the exponent (the seed paper's lambda, Eq. 9)
  linear: {}
viscosity:
  none: {}
  MorrisLaminar: {}          # nu [m^2/s] required: kinematic viscosity
artificialViscosity:
  Monaghan: {alpha: 0.01, beta: 0.0, walls: true}   # alpha, beta [-]; walls: also against walls
  none: {}
densityDiffusion:
  Fourtakas: {delta: 0.1}    # delta [-]
  MolteniColagrossi: {delta: 0.1}
  none: {}
timeIntegration:
  Symplectic: {}
  Verlet: {eulerEvery: 40}   # an Euler step every eulerEvery steps
soilLaw:
  linearElastic: {}          # E [Pa], nu [-] required
  DruckerPragerAssociated: {cohesion: 0, fit: auto}     # + E, nu, frictionAngle [deg] required
  DruckerPragerNonAssociated: {cohesion: 0, fit: auto, dilatancyAngle: 0, potentialFromClosure: true}  # cohesion [Pa], dilatancyAngle [deg]
dilatancy:
  none: {}
  PailhaPouliquen: {K3: 4.09}  # K3 [-] (Pailha & Pouliquen 2009); phiEq [-] required
artificialStress:
  none: {}
  MonaghanGray: {epsilon: 0.3, exponent: 4}   # epsilon [-], exponent n [-] (Gray et al. 2001)
boundaryCondition:
  dynamic: {clampDensity: true, noSlip: true}
shape:
  box: {}                    # min, max [m] required
  tank: {layers: 0, open: []}   # min, max [m] inner box; layers 0 = enough to cover the kernel support
