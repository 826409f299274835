# A few small runs to try the campaign machinery end to end in minutes (ctest runs it):
# two series of two samples, two specimens each, 32 grains, the thesis' protocol up to
# P* = 1e-2 (the oedometric pair at sigma_1* up to 1e-2).
name: smoke
description: the campaign machinery end to end at 32 grains, P* up to 1e-2
N: 32
specimens: 2
preset: thesis
ranks: 1
options:
  pmax: 0.01
cluster:
  runtime: 30
  mem_mb: 1000
series:
  agitation:
    title: agitation level V_0/V* (Phi_0 = 0.30, Vm3)
    parameter: v0
    samples: [F30V1Vm3, F30V2Vm3]
  iso-oedo:
    title: isotropic against oedometric compression (Phi_0 = 0.30, V1, Vm3)
    parameter: mode
    samples: [F30V1Vm3, F30OV1Vm3]
