"""mnp_drake: the Multimodal Neural Planner (mixture density networks) for Drake, with OMPL baselines."""

import os

# Drake's batch collision checks use OpenMP; spin-waiting threads make them many times slower when the machine
# has few free cores. Users who want another policy set the variable before importing mnp_drake.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

__version__ = "0.1.0"
