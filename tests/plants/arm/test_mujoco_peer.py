import sys

import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder

from plants.arm import mujoco_peer
from plants.arm.params import load_arm
from plants.arm.plant import AddPneumaticArm, joint_damping_for


@pytest.fixture(scope="module")
def robot1():
    return load_arm("robot1")


def _drake_plant(arm):
    """Our arm's plant, and the diagram that owns it."""
    builder = DiagramBuilder()
    handles = AddPneumaticArm(builder, arm)
    return handles.plant, builder.Build()


@pytest.fixture(scope="module")
def drake_arm(robot1):
    return _drake_plant(robot1)


def test_peer_has_our_arms_structure(robot1, drake_arm):
    mujoco = pytest.importorskip("mujoco")
    plant, _ = drake_arm
    model = mujoco_peer.mujoco_model(robot1)
    assert model.nbody - 1 == robot1.segment_count  # body 0 is the world
    assert model.njnt == model.nv == 2 * robot1.segment_count
    assert np.all(model.jnt_type == mujoco.mjtJoint.mjJNT_HINGE)
    assert model.ntendon == model.nu == len(robot1.muscles) == 4
    assert model.opt.timestep == pytest.approx(robot1.time_step_ms * 1e-3)
    total = plant.CalcTotalMass(plant.CreateDefaultContext())
    assert model.body_mass.sum() == pytest.approx(total, rel=1e-10)
    gains = [plant.get_joint_actuator(i).get_controller_gains().p
             for i in plant.GetJointActuatorIndices()]
    np.testing.assert_allclose(model.jnt_stiffness, gains, rtol=1e-10)
    np.testing.assert_allclose(model.dof_damping, joint_damping_for(robot1), rtol=1e-10)


@pytest.mark.parametrize("name", ["robot1", "robot2"])
def test_peer_mass_matrix_is_ours_at_rest(name):
    """Same masses, inertias (tip mass included) and hinge order: the hanging arm's mass
    matrices agree; Robot 2 adds the twist hinge."""
    mujoco = pytest.importorskip("mujoco")
    arm = load_arm(name)
    plant, _diagram = _drake_plant(arm)
    ours = plant.CalcMassMatrix(plant.CreateDefaultContext())
    model = mujoco_peer.mujoco_model(arm)
    assert model.nv == plant.num_velocities() == (3 if arm.twist else 2) * arm.segment_count
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    theirs = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, theirs)
    order = [plant.GetJointByName(model.joint(j).name).velocity_start()
             for j in range(model.njnt)]
    # Only the hinge bodies' own inertia (1e-4 of a segment's mass, on the axes) differs.
    np.testing.assert_allclose(theirs, ours[np.ix_(order, order)], rtol=1e-6,
                               atol=1e-9 * np.abs(ours).max())


def test_peer_step_response_bends_toward_muscle_0(robot1):
    pytest.importorskip("mujoco")
    run = mujoco_peer.step_response(robot1, 0.2)
    assert run.simulated_seconds == pytest.approx(0.2)
    assert run.positions.shape == (2 * robot1.segment_count,)
    assert np.all(np.isfinite(run.positions)) and np.any(run.positions != 0)
    # Muscle 0 runs along +x: pulling, it swings the tip toward +x.
    assert run.tip[0] > 0.01 and abs(run.tip[1]) < 1e-9
    assert run.cpu_seconds >= 0 and run.real_time_factor > 0


def test_step_response_checks_its_arguments(robot1):
    with pytest.raises(ValueError, match="duration_s"):
        mujoco_peer.step_response(robot1, 0.0)
    with pytest.raises(ValueError, match="moment_fraction"):
        mujoco_peer.step_response(robot1, 0.2, moment_fraction=1.5)


def test_xml_needs_no_mujoco_and_the_model_names_the_extra(robot1, monkeypatch):
    monkeypatch.setitem(sys.modules, "mujoco", None)  # import mujoco now fails
    xml = mujoco_peer.mujoco_xml(robot1)
    assert xml.count("<spatial ") == 4 and xml.count('type="hinge"') == 24
    with pytest.raises(ImportError, match=r"soft-robot-studies\[bench\]"):
        mujoco_peer.mujoco_model(robot1)
