"""The chapter's quarter-car models written independently of the FMUs (section 26.4):
M q'' + C q' + K q = F_h h + F_hdot h', with parameter values of Examples 26.1 and 26.3."""
import numpy as np

# Example 26.1 (1 DOF) and Example 26.3 (2 DOF: adds m_u and the tire stiffness k_t = P).
SPRUNG_MASS = 250.0  # m, m_s [kg]
SPRING_STIFFNESS = 25e3  # K [N/m]
DAMPING_COEFFICIENT = 2150.0  # c [N s/m]
UNSPRUNG_MASS = 25.0  # m_u [kg]
TIRE_STIFFNESS = 100e3  # P [N/m]


def one_dof(m=SPRUNG_MASS, k=SPRING_STIFFNESS, c=DAMPING_COEFFICIENT):
    """Eq. 26.7: m z'' + c z' + K z = c h' + K h."""
    return dict(M=np.array([[m]]), C=np.array([[c]]), K=np.array([[k]]),
                F_h=np.array([k]), F_hdot=np.array([c]))


def two_dof(ms=SPRUNG_MASS, mu=UNSPRUNG_MASS, k=SPRING_STIFFNESS, c=DAMPING_COEFFICIENT,
            p=TIRE_STIFFNESS, cp=0.0):
    """Eq. 26.22, q = (z_s, z_u)."""
    return dict(M=np.diag([ms, mu]),
                C=np.array([[c, -c], [-c, c + cp]]),
                K=np.array([[k, -k], [-k, k + p]]),
                F_h=np.array([0.0, p]), F_hdot=np.array([0.0, cp]))


MODELS = {"QuarterCar1DOF": one_dof, "QuarterCar2DOF": two_dof}


def first_order(model):
    """y = [q; q'], y' = A y + b_h h + b_r h' (A from M, C, K; no FMU code involved)."""
    minv = np.linalg.inv(model["M"])
    n = len(minv)
    a = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-minv @ model["K"], -minv @ model["C"]]])
    b_h = np.concatenate([np.zeros(n), minv @ model["F_h"]])
    b_r = np.concatenate([np.zeros(n), minv @ model["F_hdot"]])
    return a, b_h, b_r


def amplitude_1dof(omega, m=SPRUNG_MASS, k=SPRING_STIFFNESS, c=DAMPING_COEFFICIENT):
    """|z_0/h_0|, Eq. 26.11."""
    return np.sqrt((k**2 + c**2 * omega**2) / ((k - m * omega**2) ** 2 + c**2 * omega**2))


def amplitude_2dof(omega, ms=SPRUNG_MASS, mu=UNSPRUNG_MASS, k=SPRING_STIFFNESS,
                   c=DAMPING_COEFFICIENT, p=TIRE_STIFFNESS):
    """|z_s0/h_0|, Eq. 26.24 (c_p = 0), k = K and m = m_s."""
    f = ms * mu * omega**4 - (p * ms + k * (ms + mu)) * omega**2 + k * p
    g = (ms + mu) * omega**2 - p
    return p * np.sqrt((k**2 + c**2 * omega**2) / (f**2 + c**2 * omega**2 * g**2))
