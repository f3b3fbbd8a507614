# Defaults of constant/phaseProperties.
# gravity  [m/s^2] required: body acceleration vector, D components
water:
  eos: {type: Tait}          # Tait | linear | plugin
  viscosity: {type: none}    # none | MorrisLaminar
  # rho0 [kg/m^3] required: reference density
  # c0   [m/s]    required: reference (numerical) speed of sound, >= 10 x the largest speed
