"""What a run costs, measured: the estimates of a campaign before any of its runs has
finished, and the preparation's estimate of the time it has left."""

# measured costs on the 2-core VM of doc/campaigns.md (F30V1Vm3, thesis preset, N = 500,
# 1 rank, 4 specimens, doc/results.md): the cost of one step per grain and rank, and the
# steps of the preparation and of a stage; used by `wetgran campaign estimate` when no run
# has finished and by the study's progress lines of the preparation
RATES = {"grain_steps_per_core_s": 3.6e6,   # 7.3k steps/s at N = 500 on one rank
         "preparation_steps": 4.7e6,        # aggregation, mean of 4 specimens
         "stage_steps": 3.7e4,              # 2.10M steps / 57 stages (the stage windows
                                            # of 20000 steps, doc/benchmarks.md 1)
         "two_rank_efficiency": 0.89,       # N = 4000, doc/benchmarks.md
         # the rolling-resistance samples (linear contacts, a 10 times smaller time step):
         # the means of F30R2V1Vm3 and F30R2V6Vm3 at N = 500, 4 specimens each (doc/results.md
         # 9.1, 9.2: 10.4M and 1.45M preparation steps, 38.3M and 9.1M stage steps over 49
         # stages, 4.6e6 and 5.7e6 grain-steps per core-second on a shared core)
         "classes": {"RPR isotropic": {"preparation_steps": 5.9e6,
                                       "stage_steps": 4.8e5,
                                       "grain_steps_per_core_s": 4.6e6}}}
