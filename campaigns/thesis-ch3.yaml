# The isotropic series of SCENES.md 3 (the thesis, chapter 3): initial solid fraction,
# agitation level, meniscus volume, polydisperse agitation, and the rolling-resistance
# series (Phi_0, V, mu_R/d); every sample with 8 specimens at 4000 grains, the thesis'
# protocol, 2 MPI ranks per run. `wetgran_campaign.py estimate campaigns/thesis-ch3.yaml`
# gives its cost; --N, --specimens, --ranks and --pmax scale it to a machine.
name: thesis-ch3
description: the isotropic series of SCENES.md 3 (thesis chapter 3)
N: 4000
specimens: 8
preset: thesis
ranks: 2
options: {}
cluster:
  runtime: 1440
  mem_mb: 4000
series:
  phi0:
    title: initial solid fraction Phi_0 (V1, Vm3)
    parameter: phi0
    samples: [F25V1Vm3, F30V1Vm3, F32V1Vm3, F35V1Vm3, F40V1Vm3, F45V1Vm3]
  agitation:
    title: agitation level V_0/V* (Phi_0 = 0.30, Vm3)
    parameter: v0
    samples: [F30V1Vm3, F30V2Vm3, F30V3Vm3, F30V4Vm3, F30V5Vm3, F30V6Vm3]
  meniscus:
    title: meniscus volume V_m/d^3 (Phi_0 = 0.30, V1)
    parameter: vm
    samples: [F30V1Vm1, F30V1Vm2, F30V1Vm3, F30V1Vm4, F30V1Vm5, F30V1Vm6, F30V1Vm7,
              F30V1Vm8, F30V1Vm9, F30V1Vm10]
  poly-agitation:
    title: polydisperse (d_max = 2 d_min, Phi_0 = 0.24, Soulie law), agitation V_0/V*
    parameter: v0
    samples: [PoV1Vm3, PoV2Vm3, PoV3Vm3, PoV4Vm3, PoV5Vm3, PoV6Vm3]
  mono-poly:
    title: monodisperse (Phi_0 = 0.25) against polydisperse (Phi_0 = 0.24), V1, Vm3
    parameter: poly
    samples: [F25V1Vm3, PoV1Vm3]
  rpr-phi0:
    title: rolling resistance R2, initial solid fraction Phi_0 (V1, Vm3)
    parameter: phi0
    samples: [F25R2V1Vm3, F30R2V1Vm3, F32R2V1Vm3, F35R2V1Vm3, F40R2V1Vm3, F45R2V1Vm3]
  rpr-agitation:
    title: rolling resistance R2, agitation level V_0/V* (Phi_0 = 0.30, Vm3)
    parameter: v0
    samples: [F30R2V1Vm3, F30R2V2Vm3, F30R2V3Vm3, F30R2V4Vm3, F30R2V5Vm3, F30R2V6Vm3]
  rpr-rolling:
    title: rolling resistance mu_R/d (Phi_0 = 0.30, V1, Vm3)
    parameter: mur
    samples: [F30R1V1Vm3, F30R2V1Vm3, F30R3V1Vm3, F30R4V1Vm3]
