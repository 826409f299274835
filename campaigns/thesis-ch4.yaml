# The oedometric series of SCENES.md 3 (the thesis, chapter 4): agitation level and
# initial solid fraction, and isotropic against oedometric compression of one sample
# (compared at equal mean stress sigma_m*); 8 specimens at 4000 grains, the thesis'
# protocol, 2 MPI ranks per run.
name: thesis-ch4
description: the oedometric series of SCENES.md 3 (thesis chapter 4)
N: 4000
specimens: 8
preset: thesis
ranks: 2
options: {}
cluster:
  runtime: 1440
  mem_mb: 4000
series:
  oedo-agitation:
    title: oedometric, agitation level V_0/V* (Phi_0 = 0.30, Vm3)
    parameter: v0
    samples: [F30OV1Vm3, F30OV2Vm3, F30OV3Vm3, F30OV4Vm3, F30OV5Vm3, F30OV6Vm3]
  oedo-phi0:
    title: oedometric, initial solid fraction Phi_0 (V1, Vm3)
    parameter: phi0
    samples: [F30OV1Vm3, F32OV1Vm3, F35OV1Vm3, F40OV1Vm3]
  iso-oedo:
    title: isotropic against oedometric compression (Phi_0 = 0.30, V1, Vm3)
    parameter: mode
    samples: [F30V1Vm3, F30OV1Vm3]
