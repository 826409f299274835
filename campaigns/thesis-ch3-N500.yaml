# The chapter-3 ensembles of the atlas (doc/atlas.md; issue 25): the isotropic series of
# SCENES.md 3 at 500 grains, 4 specimens per sample, the thesis' protocol, one rank per run,
# at the samples that carry each series' finding (the agitation levels V1, V3, V6; Phi_0 =
# 0.25, 0.35, 0.45 beside the reference 0.30; the meniscus volumes Vm1 and Vm10 beside Vm3;
# the polydisperse V1 and V6; mono- against polydisperse at V1). About 13 core-hours (`wetgran campaign estimate
# thesis-ch3-N500`): spread over sessions, it resumes. The rolling-resistance series follow
# when their preparations and stages reach the thesis' criteria at this size (issue 28);
# thesis-ch3.yaml is the thesis' own size (4000 grains, 8 specimens, all 40 samples).
name: thesis-ch3-N500
description: the chapter-3 ensembles of the atlas (500 grains, 4 specimens)
N: 500
specimens: 4
preset: thesis
ranks: 1
options: {}
cluster:
  runtime: 120
  mem_mb: 1000
series:
  reference:
    title: the reference sample (Phi_0 = 0.30, V1, Vm3)
    parameter: v0
    samples: [F30V1Vm3]
  agitation:
    title: agitation level V_0/V* (Phi_0 = 0.30, Vm3)
    parameter: v0
    samples: [F30V1Vm3, F30V3Vm3, F30V6Vm3]
  phi0:
    title: initial solid fraction Phi_0 (V1, Vm3)
    parameter: phi0
    samples: [F25V1Vm3, F30V1Vm3, F35V1Vm3, F45V1Vm3]
  meniscus:
    title: meniscus volume V_m/d^3 (Phi_0 = 0.30, V1)
    parameter: vm
    samples: [F30V1Vm1, F30V1Vm3, F30V1Vm10]
  poly-agitation:
    title: polydisperse (d_max = 2 d_min, Phi_0 = 0.24, Soulie law), agitation V_0/V*
    parameter: v0
    samples: [PoV1Vm3, PoV6Vm3]
  mono-poly:
    title: monodisperse (Phi_0 = 0.25) against polydisperse (Phi_0 = 0.24), V1, Vm3
    parameter: poly
    samples: [F25V1Vm3, PoV1Vm3]
