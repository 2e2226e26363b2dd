"""Pneumatic soft continuum arms (Haggerty 2023, Ch. 4).

- ``plants.arm.params``: ``ArmParams`` and ``load_arm`` (``arms.yaml``);
- ``plants.arm.plant``: ``AddPneumaticArm``, the Drake plant and its muscles;
- ``plants.arm.sensors``: the motion-capture markers;
- ``plants.arm.ball``: the ball, tip magnet and pendulum string;
- ``plants.arm.station``: ``ArmScenario`` (``scenarios.yaml``),
  ``LoadArmScenario`` and ``MakeArmStation``, the one builder of arm diagrams;
- ``plants.arm.simulation``: ``ArmSimulation``, the station under sampled inputs;
- ``plants.arm.excitation`` and ``plants.arm.training``: training inputs and episodes;
- ``plants.arm.data``: ``StepTraining``, ``training_episodes`` and the episode cache.
"""

__all__ = ["params", "plant", "muscles", "sensors", "ball", "station", "simulation",
           "excitation", "training", "data", "calibration"]
