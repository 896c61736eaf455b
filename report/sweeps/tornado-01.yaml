# Sensitivity of condition 1, one factor at a time (docs/sweeps.md, "One factor at a time"):
# 1 + 2 x 17 = 35 runs. Each factor goes to its low and then its high value with every other at
# the base scenario's; the tornado page ranks them by how far each output moves. The drag areas
# are the defaults halved and doubled (10, 1.2, 7 ft^2), THARV the base's 77 deg -/+ 7 deg.
title: "Sensitivity, condition 1"
base: ../conditions/condition-01.yaml
one_at_a_time:
  vary:
    LJTMAX: [1600 lbf, 2400 lbf]
    WTM: [160 lb, 240 lb]
    VRL: [95 ft/s, 135 ft/s]
    TVL: [22.5 lbf/(ft/s), 67.5 lbf/(ft/s)]
    TKL: [1400 lbf/ft, 4200 lbf/ft]
    TTB: [0.01 s, 0.06 s]
    THARV: [70 deg, 84 deg]
    GAMM: [0 deg, 14 deg]
    CFR1C: [0.05, 0.3]
    TL: [8 ft, 12 ft]
    HMA: [0 ft, 1 ft]
    XLM2: [1 ft, 2 ft]
    ACDM1: [5 ft^2, 20 ft^2]
    ACDM2: [0.6 ft^2, 2.4 ft^2]
    ACDM3: [3.5 ft^2, 14 ft^2]
    ROCKET_AERO: [cg, distributed]
    CREW_AERO: [cg, distributed]
