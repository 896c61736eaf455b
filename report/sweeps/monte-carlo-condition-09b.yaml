# Monte Carlo of condition 9b (condition 9 at THARV 63°) over the escape
# system's spread and the instant he pulls the handle: crewman weight, rocket thrust, catapult
# velocity, rail friction, and the ejection instant anywhere in the spin's first period
# (P = 2.8 s, docs/conditions.md). Condition 1 succeeds at every sample, so its Monte Carlo said
# nothing; this one's outcome is in doubt. Probability of success with its 95 % interval, and the
# spread of clearance, peak g and DRI.
title: "Monte Carlo, condition 9b: crewman, rocket, catapult and launch-instant spread"
base: ../conditions/condition-09b.yaml
monte_carlo:
  runs: 500
  seed: 10
  vary:
    WTM: {normal: [200 lb, 15 lb]}
    LJTMAX: {uniform: [1800 lbf, 2200 lbf]}
    VRL: {normal: [115 ft/s, 5 ft/s]}
    CFR1C: {uniform: [0.05, 0.15]}
    start: {uniform: [0 s, 2.8 s]}
