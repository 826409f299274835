# The chapter-4 ensembles of doc/results.md section 8: the oedometric program of SCENES.md
# 2-3 at 500 grains, 4 specimens per sample, the thesis' protocol, one rank per run (a
# 2-core machine runs two at a time and takes about 3 hours): the agitation levels V1, V4,
# V6 and the initial solid fractions 0.30-0.40 loaded oedometrically, and the V1 and V6
# specimens loaded both ways (the isotropic runs take the oedometric runs' preparations).
# thesis-ch4.yaml is the thesis' own size (4000 grains, 8 specimens, every agitation level).
name: thesis-ch4-N500
description: the chapter-4 ensembles of doc/results.md 8 (500 grains, 4 specimens)
N: 500
specimens: 4
preset: thesis
ranks: 1
options: {}
cluster:
  runtime: 120
  mem_mb: 1000
series:
  oedo-agitation:
    title: oedometric, agitation level V_0/V* (Phi_0 = 0.30, Vm3)
    parameter: v0
    samples: [F30OV1Vm3, F30OV4Vm3, F30OV6Vm3]
  oedo-phi0:
    title: oedometric, initial solid fraction Phi_0 (V1, Vm3)
    parameter: phi0
    samples: [F30OV1Vm3, F32OV1Vm3, F35OV1Vm3, F40OV1Vm3]
  iso-oedo:
    title: isotropic against oedometric compression (Phi_0 = 0.30, V1, Vm3)
    parameter: mode
    samples: [F30V1Vm3, F30OV1Vm3]
  iso-oedo-agitated:
    title: isotropic against oedometric compression (Phi_0 = 0.30, V6, Vm3)
    parameter: mode
    samples: [F30V6Vm3, F30OV6Vm3]
