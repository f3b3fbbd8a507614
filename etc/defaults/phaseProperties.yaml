# Defaults of constant/phaseProperties.
# gravity  [m/s^2] required: body acceleration vector, D components
# phases   required: the phases by name (the names geometry blocks and the output use), each a
#          dictionary with its material and that material's keys (etc/defaults/models.yaml, material)
# material required: the material of a phase: weaklyCompressible | elastoPlastic | plugin
# interactions  optional: the interactions between phases by name, each a dictionary with
#          type (twoFluidMixture | plugin), phases [fluid, solid] (two phase names) and the keys of
#          its type (etc/defaults/models.yaml, interaction); a case of several phases needs one
#          interaction per pair of phases
