"""Pneumatic soft continuum arms (Haggerty 2023, Ch. 4).

- ``plants.arm.params``: ``ArmParams`` and ``load_arm`` (``arms.yaml``);
- ``plants.arm.plant``: ``AddPneumaticArm``, the Drake plant and its muscles;
- ``plants.arm.muscles``: force law, valves, ``MuscleActuation`` (generalized forces)
  and ``SpatialMuscleReference`` (the spatial-force reference);
- ``plants.arm.sensors``: the motion-capture markers;
- ``plants.arm.ball``: the ball, tip magnet and pendulum string;
- ``plants.arm.station``: ``ArmScenario`` (``scenarios.yaml``),
  ``LoadArmScenario`` and ``MakeArmStation``, the one builder of arm diagrams;
- ``plants.arm.simulation``: ``ArmSimulation``, the station under sampled inputs;
- ``plants.arm.excitation`` and ``plants.arm.training``: training inputs and episodes;
- ``plants.arm.data``: ``StepTraining``, ``training_episodes`` and the episode cache;
- ``plants.arm.calibration``: steady poses and the muscle force factor fit;
- ``plants.arm.characterisation``: the steady poses of Fig. 4.1, the static map of
  Fig. 4.8C, a step response and held steps for replays;
- ``plants.arm.mujoco_peer``: a MuJoCo arm of the same size, the ``bench`` study's
  speed peer (same size, not the same physics; needs the ``bench`` extra).
- ``plants.arm.speed``: timed step responses and the plant schedules they compare.
"""

__all__ = ["params", "plant", "muscles", "sensors", "ball", "station", "simulation",
           "excitation", "training", "data", "calibration",
           "characterisation", "mujoco_peer", "speed"]
