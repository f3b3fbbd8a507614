# Default parameters of each model, by category and name (the `type` selected in a case).
material:                    # the material of a phase (constant/phaseProperties phases.<name>)
  weaklyCompressible:        # water
    eos: {type: Tait}        # Tait | linear | plugin
    viscosity: {type: none}  # none | MorrisLaminar
    # rho0 [kg/m^3] required: reference density
    # c0   [m/s]    required: reference (numerical) speed of sound, >= 10 x the largest speed
  elastoPlastic:             # soil
    # rho0 [kg/m^3] required: bulk density of the skeleton (dry soil)
    # law  required: {type: linearElastic | DruckerPragerAssociated | DruckerPragerNonAssociated, ...}
    # phi0 [-] initial solid volume fraction: required with a dilatancy closure, optional otherwise
    dilatancy: {type: none}  # none | PailhaPouliquen
    dampingCoefficient: 0    # [1/s] velocity damping xi (a -= xi v), for settling to a static state
    dampingEndTime: 0        # [s] damping acts while t < dampingEndTime; 0 = the whole run
interaction:                 # an interaction between two phases (constant/phaseProperties interactions.<name>)
  twoFluidMixture:           # water-soil mixture, seed paper Eqs. 4, 18-24; phases: [water, soil]
    porePressure: relative   # relative: buoyancy with p' (Eqs. 19-21) | absolute: the naive -phi_s grad p
    drag: {type: Darcy}      # Darcy | plugin
drag:
  Darcy: {hydraulicConductivity: 1.0e-3, referenceGravity: 9.81}  # k [m/s] (Table 1), g of k's definition [m/s^2]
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
shifting:
  none: {}
  Xu: {chi: 0.01}            # chi [-] (Xu et al. 2009; seed paper Eq. 26)
  Lind: {A: 2, surfaceConcentration: 0.75, maxDisplacement: 0.2}   # D = A h |v| dt; free surface below C; cap [h]
timeIntegration:
  Symplectic: {}
  Verlet: {eulerEvery: 40}   # an Euler step every eulerEvery steps
soilLaw:
  linearElastic: {}          # E [Pa], nu [-] required
  DruckerPragerAssociated: {cohesion: 0, cohesionConvention: effectiveStress, fit: auto}     # + E, nu, frictionAngle [deg] required; cohesionConvention: effectiveStress (c on the stored phi_s sigma~) | intrinsicStress (c on sigma~: c_eff = phi_s c)
  DruckerPragerNonAssociated: {cohesion: 0, cohesionConvention: effectiveStress, fit: auto, dilatancyAngle: 0, plasticPotential: criticalState}  # cohesion [Pa], dilatancyAngle [deg]; plasticPotential: criticalState (beta = tan(psi)/6, Eq. 7) | seedPaperEq16 (beta = 3 sin psi)
dilatancy:
  none: {}
  PailhaPouliquen: {K3: 4.09, nonlocalLength: 0, nonlocalWeight: 1, fluidViscosity: 0}  # K3 [-] (Pailha & Pouliquen 2009); phiEq [-] required; nonlocalLength [m], 0: local; nonlocalWeight m [-], 1: the average; fluidViscosity eta_f [Pa s] of phi_eq(J), 0: rate-independent
artificialStress:
  none: {}
  MonaghanGray: {epsilon: 0.3, exponent: 4}   # epsilon [-], exponent n [-] (Gray et al. 2001)
boundaryCondition:
  dynamic: {clampDensity: true, noSlip: true, wallFriction: {type: none}}
  adami: {clampDensity: true, noSlip: true, wallFriction: {type: none}}     # pressure extrapolated from the fluid (Adami et al. 2012)
  overflow: {clampDensity: true, noSlip: true, wallFriction: {type: none}}   # removeBeyond: [{point, normal}] required
  inlet: {clampDensity: true, noSlip: true, bufferPressure: extrapolated}   # phase, exit: {point, normal}, speed [m/s] or speedTable: {time, speed} required
  mirror: {}                 # point, normal [m] required (no entry in constant/geometry)
wallFriction:                # the soil on a wall set (boundaryCondition <set>.wallFriction)
  none: {}                   # the wall carries the soil's extrapolated stress (noSlip decides the shear)
  Coulomb:                   # frictionAngle delta [deg], optional: the soil's own friction angle (rough)
    normalDamping: 0.0       # zeta [-]: the wall's normal dashpot zeta rho c v_n on the rebound (v_n > 0), a share of the soil's impedance rho c
shape:
  box: {}                    # min, max [m] required
  tank: {layers: 0, open: []}   # min, max [m] inner box; layers 0 = enough to cover the kernel support
  cylinder: {innerRadius: 0}   # base, axis, radius [m] required (3D)
