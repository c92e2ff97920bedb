"""The paper's linear Bo-105 written in Python from its data file, as a tss_inverse model.

Everything here comes from data/models/bo105.yaml (Padfield, Helicopter Flight Dynamics, 2nd
ed. 2007, Helisim Bo-105: App. 4B.1 mass and inertia, App. 4B.3 the A and B tables, the
flight-test trim controls of Ch. 4; the control ranges and rates are that file's stated
ASSUMPTIONS) and from the textbook rigid-body equations; it calls nothing of the library but
the solver. It is the protocol's complete example (docs/python-models.md) and the test's
independent path: python/tests/test_python_model.py flies it and the C++ model of the same file
and compares the CSVs.

The model: nonlinear rigid body, gravity and kinematics (north-east-down, flat Earth), with the
aerodynamic force and moment linear in the deviations from the table's trim,
    F/m = f_e + D_F (v_B - v_e, omega_B, u - u_e),   omega_dot_aero = D_M (...),
f_e the specific force that balances gravity at the trim attitude.
"""

from __future__ import annotations

import math
import os

import numpy as np
import yaml

KNOT_MPS = 1852.0 / 3600.0

# Padfield's orders: states [u, w, q, theta, v, p, phi, r]; rows [X, Z, M, theta_dot, Y, L,
# phi_dot, N]; controls [theta_0, theta_1s, theta_1c, theta_0tr].
_U, _W, _Q, _THETA, _V, _P, _PHI, _R = range(8)
# Body-axis rows (X, Y, Z, L, M, N) and columns (u, v, w, p, q, r) of the derivatives.
_AERO = [_U, _V, _W, _P, _Q, _R]
# The library's control roles (delta_A, delta_B, delta_C, delta_P) are these blade pitches.
ROLE_PITCH = ["theta_1c", "theta_1s", "theta_0", "theta_0tr"]
_PITCH_COLUMN = {"theta_0": 0, "theta_1s": 1, "theta_1c": 2, "theta_0tr": 3}
CONTROL_NAMES = ["delta_A", "delta_B", "delta_C", "delta_P"]


def dcm_ib(phi: float, theta: float, psi: float) -> np.ndarray:
    """Body to north-east-down rotation of the 3-2-1 Euler angles."""
    cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                              math.cos(psi), math.sin(psi))
    return np.array([[ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
                     [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
                     [-st, sf * ct, cf * ct]])


class LinearBo105:
    """The 12-state model about the tabulated flight condition nearest to speed_mps."""

    state_size = 12

    def __init__(self, speed_mps: float, path: str | os.PathLike[str]):
        with open(path, encoding="utf-8") as f:
            data = yaml.safe_load(f)
        self.name = data["name"] + " (Python)"
        self.gravity = float(data["gravity_mps2"])
        self.mass = float(data["mass_kg"])
        inertia = data["inertia_kgm2"]
        self.Ixx, self.Iyy, self.Izz, self.Ixz = (float(inertia[k]) for k in ("Ixx", "Iyy", "Izz", "Ixz"))
        self.inertia = np.array([[self.Ixx, 0.0, -self.Ixz], [0.0, self.Iyy, 0.0],
                                 [-self.Ixz, 0.0, self.Izz]])
        limits, rates = data["control_limits_deg"], data["control_rate_limits_deg_s"]
        self.control_limits = {c: tuple(math.radians(v) for v in limits[p])
                               for c, p in zip(CONTROL_NAMES, ROLE_PITCH)}
        self.control_rate_limits = {c: math.radians(rates[p]) for c, p in zip(CONTROL_NAMES, ROLE_PITCH)}

        condition = min(data["flight_conditions"],
                        key=lambda fc: abs(fc["speed_kt"] * KNOT_MPS - speed_mps))
        A, B = np.array(condition["A"], float), np.array(condition["B"], float)
        speed = condition["speed_kt"] * KNOT_MPS
        # The trim attitude from the gravity terms of A: A[Y][phi] = g cos(phi) cos(theta),
        # A[Z][phi] = -g sin(phi) cos(theta), A[X][theta] = -g cos(theta),
        # A[Z][theta] = -g cos(phi) sin(theta).
        self.phi_e = math.atan2(-A[_W, _PHI], A[_V, _PHI])
        self.theta_e = math.atan(math.tan(math.atan2(A[_W, _THETA] / math.cos(self.phi_e),
                                                     A[_U, _THETA])))
        # Level flight without sideslip: the body velocity of the trim.
        w_over_u = math.tan(self.theta_e) / math.cos(self.phi_e)
        U = speed / math.sqrt(1.0 + w_over_u ** 2)
        self.v_e = np.array([U, 0.0, U * w_over_u])
        # The aerodynamic derivatives: A's force and moment rows without the kinematic terms
        # of the linearised body-axis force equations (u_dot = r v - q w + ..., ...).
        self.D_state = A[np.ix_(_AERO, _AERO)].copy()
        W = self.v_e[2]
        self.D_state[0, 4] += W   # X_q
        self.D_state[1, 3] -= W   # Y_p
        self.D_state[1, 5] += U   # Y_r
        self.D_state[2, 4] -= U   # Z_q
        self.D_control = B[np.ix_(_AERO, [_PITCH_COLUMN[p] for p in ROLE_PITCH])]
        trim_deg = condition["trim_controls_deg"]
        self.u_e = np.array([math.radians(trim_deg[p]) for p in ROLE_PITCH])
        g, cf, sf = self.gravity, math.cos(self.phi_e), math.sin(self.phi_e)
        ct, st = math.cos(self.theta_e), math.sin(self.theta_e)
        self.f_e = np.array([g * st, -g * sf * ct, -g * cf * ct])

    def initial_trim_guess(self, speed_mps: float) -> dict:
        """Trim starts from the table's own trim."""
        return {"phi_rad": self.phi_e, "theta_rad": self.theta_e, "controls": list(self.u_e)}

    def derivative(self, x: np.ndarray, u: np.ndarray, air=None) -> np.ndarray:
        """dx/dt; air (tss_inverse.Air): in a wind the tables see the velocity relative to the
        air. They are sea-level derivatives: this model ignores the air's density."""
        V_I, omega = x[0:3], x[3:6]
        if air is not None:
            V_I = V_I - np.asarray(air.wind_ned_mps)
        phi, theta, psi = x[6:9]
        R = dcm_ib(phi, theta, psi)
        deviation = np.concatenate([R.T @ V_I - self.v_e, omega])
        y = self.D_state @ deviation + self.D_control @ (u - self.u_e)
        x_dot = np.empty(12)
        x_dot[0:3] = R @ (self.f_e + y[:3])  # force / mass, in north-east-down
        x_dot[2] += self.gravity
        x_dot[3:6] = self._angular_acceleration(omega, self.inertia @ y[3:])
        ct, st, cf, sf = math.cos(theta), math.sin(theta), math.cos(phi), math.sin(phi)
        p, q, r = omega
        x_dot[6] = p + (sf * q + cf * r) * st / ct
        x_dot[7] = cf * q - sf * r
        x_dot[8] = (sf * q + cf * r) / ct
        x_dot[9:12] = x[0:3]  # over the ground
        return x_dot

    def _angular_acceleration(self, omega: np.ndarray, moment: np.ndarray) -> np.ndarray:
        """Euler's equations, I omega_dot = M - omega x (I omega), with the product Ixz."""
        p, q, r = omega
        Jx, Jy, Jz, Jxz = self.Ixx, self.Iyy, self.Izz, self.Ixz
        det = Jx * Jz - Jxz * Jxz
        Ap = Jxz * p * q + (Jy - Jz) * q * r + moment[0]
        Ar = -Jxz * q * r + (Jx - Jy) * p * q + moment[2]
        return np.array([(Ap * Jz + Ar * Jxz) / det,
                         (Jxz * (r * r - p * p) + (Jz - Jx) * p * r + moment[1]) / Jy,
                         (Ar * Jx + Ap * Jxz) / det])
