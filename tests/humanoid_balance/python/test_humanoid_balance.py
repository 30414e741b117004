"""the python module against hbal itself: the same model as `hbal derive`, the same run as
`hbal run`, the reduced model's structure (eqs. 3, 11, 15), the controller's torques, errors."""
import json
import os
import subprocess

import numpy as np
import pytest

import humanoid_balance as hb

SOURCE = os.environ["HBAL_SOURCE_DIR"]
HBAL = os.environ["HBAL"]
ROBOT_A = os.path.join(SOURCE, "mjcf", "humanoid.xml")


@pytest.fixture(scope="module")
def model():
    return hb.derive(ROBOT_A, pose="stand", order=5)


def test_derive_equals_hbal_derive(model, tmp_path):
    # the same code on the same pose: every matrix equal to the bit (json keeps 17 digits)
    out = tmp_path / "model.json"
    subprocess.run([HBAL, "derive", ROBOT_A, "--pose", "stand", "-k", "5", "-o", str(out)],
                   check=True, capture_output=True)
    saved = json.loads(out.read_text())
    assert model.contacts == saved["contacts"]
    for name in ("qpos0", "tau0", "Sigma", "singular_values"):
        np.testing.assert_array_equal(getattr(model, name), np.array(saved[name]), err_msg=name)
    for name in ("U", "G", "C", "A", "B", "input_map"):
        np.testing.assert_array_equal(getattr(model, name), np.array(saved[name]), err_msg=name)


def test_model_structure(model):
    k, nv = model.k, model.nv
    assert model.U.shape == (nv, k) and model.Phi.shape == (nv, nv)
    assert model.A.shape == (2 * k, 2 * k) and model.B.shape == (2 * k, k)
    # Û's columns orthonormal, Φ₀ symmetric: round-off of a 25 x 25 eigensolve (1e-12)
    np.testing.assert_allclose(model.U.T @ model.U, np.eye(k), atol=1e-12)
    np.testing.assert_allclose(model.Phi, model.Phi.T, atol=1e-12 * np.abs(model.Phi).max())
    # eq. (11): Φ₀ Û = Û Σ̂, and Σ̂ among Φ₀'s eigenvalues (numpy's own eigensolver: 1e-9 of |Φ₀|)
    scale = np.abs(model.Phi).max()
    np.testing.assert_allclose(model.Phi @ model.U, model.U * model.Sigma, atol=1e-9 * scale)
    eigenvalues = np.linalg.eigvalsh(model.Phi)
    for sigma in model.Sigma:
        assert np.min(np.abs(eigenvalues - sigma)) < 1e-9 * scale
    # eq. (3): A = [0 I; −Σ̂Ĝ −Σ̂Ĉ], B = [0; Σ̂], exactly as built
    S = np.diag(model.Sigma)
    np.testing.assert_array_equal(model.A[:k, :k], np.zeros((k, k)))
    np.testing.assert_array_equal(model.A[:k, k:], np.eye(k))
    np.testing.assert_allclose(model.A[k:, :k], -S @ model.G, rtol=1e-14, atol=0)
    np.testing.assert_allclose(model.A[k:, k:], -S @ model.C, rtol=1e-14, atol=0)
    np.testing.assert_array_equal(model.B[k:], S)


def test_controller_torques(model):
    controller = hb.Controller(model)
    rest = np.zeros(model.nv)
    # at the nominal pose, at rest: u* = 0, θ̈* = 0, and the torques are the holding τ₀ but for
    # the optimisation's W_c, which spreads the contact forces a little (robot A: 0.19 % of
    # |τ₀|; 1 % allowed, where a controller off its pose by 0.05 rad differs by tens of %)
    tau = controller.step(model.qpos0, rest)
    assert controller.solved
    np.testing.assert_allclose(controller.u_star, np.zeros(model.k), atol=1e-9)
    assert np.linalg.norm(tau - model.tau0) < 0.01 * np.linalg.norm(model.tau0)
    # leaned along mode 1 (eq. 15, δθ = Û q), the reduced input pushes back: u·q < 0
    leaned = hb.Controller(model)
    qpos = model.qpos0.copy()
    qpos[7:] += (model.U[6:, 0] * 0.05)  # the joints' part of δθ (the base's 6 dofs first)
    leaned.step(qpos, rest)
    assert leaned.u_star[0] < 0


def test_run_equals_hbal_run(tmp_path):
    scenario = os.path.join(SOURCE, "scenarios", "push_trunk_k5_175N.yaml")
    summary = hb.run(scenario, ["duration=2.0"])
    subprocess.run([HBAL, "run", scenario, "--no-render", "--no-plots", "--out",
                    str(tmp_path / "run"), "--set", "duration=2.0"], capture_output=True)
    saved = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["duration"] == 2.0 and saved["duration"] == 2.0
    # deterministic: the same verdict, fall and expectations, to the bit
    for key in ("passed", "fell", "fall_time", "expectations", "switches"):
        assert summary.get(key) == saved.get(key), key


def test_errors_are_humanoid_balance_error(model):
    with pytest.raises(hb.Error, match="no_such_robot.xml"):
        hb.derive(os.path.join(SOURCE, "mjcf", "no_such_robot.xml"))
    with pytest.raises(hb.Error, match=r"order k = 999 is out of range"):
        hb.derive(ROBOT_A, order=999)
    with pytest.raises(hb.Error, match="kp"):
        hb.Controller(model, kp=-1.0)
    with pytest.raises(hb.Error, match="unknown parameter 'gain'"):
        hb.Controller(model, gain=2.0)
    with pytest.raises(hb.Error, match="qpos"):
        hb.Controller(model).step(np.zeros(3), np.zeros(model.nv))
    with pytest.raises(hb.Error, match="duration"):
        hb.run(os.path.join(SOURCE, "scenarios", "stand_k5.yaml"), ["duration=-1"])
