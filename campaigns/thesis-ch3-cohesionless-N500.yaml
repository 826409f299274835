# The cohesionless reference of the atlas (thesis Figs. 3.9b, 3.15; doc/atlas.md): the
# isotropic program of F30V1Vm3 with the capillary force off from the end of the mixing on
# (wetgran_study.py --cohesionless 1: no aggregation, the mixed gas at rest, every stage
# dry; P* in the wet material's units), 500 grains, 4 specimens. The agitation is not used
# without an aggregation, so one sample is the whole series; against the wet sample:
# wetgran_ensemble.py compare C3/runs/F30V1Vm3 C3D/runs/F30V1Vm3 (thesis-ch3-N500 in C3).
name: thesis-ch3-cohesionless-N500
description: the cohesionless reference of the atlas (500 grains, 4 specimens)
N: 500
specimens: 4
preset: thesis
ranks: 1
options:
  cohesionless: 1
cluster:
  runtime: 60
  mem_mb: 1000
series:
  reference:
    title: the cohesionless reference (Phi_0 = 0.30, capillary force off)
    parameter: v0
    samples: [F30V1Vm3]
