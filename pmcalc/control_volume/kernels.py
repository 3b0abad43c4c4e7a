"""Equation kernels of the compiled solver, GENERATED from pmcalc's sympy objects by
pmcalc.control_volume.codegen (run tools/generate_kernels.py); do not edit by hand."""

import math

from numba import njit


@njit(cache=True)
def rise_z_harmonic(S, m, theta):
    """z on the rise of the harmonic law (m)."""
    return S*(1/2 - 1/2*math.cos(m*theta))


@njit(cache=True)
def rise_v_harmonic(S, m, theta):
    """dz/dtheta on the rise of the harmonic law (m/rad)."""
    return (1/2)*S*m*math.sin(m*theta)


@njit(cache=True)
def rise_z_cycloidal(S, m, theta):
    """z on the rise of the cycloidal law (m)."""
    x_0 = 1/math.pi
    x_1 = m*theta
    return S*(x_0*x_1 - 1/2*x_0*math.sin(2*x_1))


@njit(cache=True)
def rise_v_cycloidal(S, m, theta):
    """dz/dtheta on the rise of the cycloidal law (m/rad)."""
    x_0 = 1/math.pi
    return S*(-m*x_0*math.cos(2*m*theta) + m*x_0)


@njit(cache=True)
def rise_z_polynomial345(S, m, theta):
    """z on the rise of the polynomial345 law (m)."""
    return S*(6*m**5*theta**5/math.pi**5 - 15*m**4*theta**4/math.pi**4 + 10*m**3*theta**3/math.pi**3)


@njit(cache=True)
def rise_v_polynomial345(S, m, theta):
    """dz/dtheta on the rise of the polynomial345 law (m/rad)."""
    return S*(30*m**5*theta**4/math.pi**5 - 60*m**4*theta**3/math.pi**4 + 30*m**3*theta**2/math.pi**3)


@njit(cache=True)
def orifice(k, dp, p_cr):
    """Eq. (25), signed and regularised (m**3/s)."""
    return dp*k/(dp**2 + p_cr**2)**(1/4)


@njit(cache=True)
def orifice_slope(k, dp, p_cr):
    """d Q / d dp of eq. (25)."""
    x_0 = dp**2
    x_1 = p_cr**2 + x_0
    return -1/2*k*x_0/x_1**(5/4) + k/x_1**(1/4)


@njit(cache=True)
def beta_e(P, K_0, K_1, P_e, p_v, x_g0, n_g, K_c):
    """The chamber's effective bulk modulus (Pa)."""
    x_0 = 1/K_0
    x_1 = K_1*x_0*(P - P_e) + 1
    x_2 = x_1**(-1/K_1)
    x_3 = -p_v
    x_4 = 1/(P + x_3)
    x_5 = 1/n_g
    x_6 = x_g0*(x_4*(P_e + x_3))**x_5
    return 1/((-x_0*x_2/x_1 - x_4*x_5*x_6)/(-x_2 - x_6) + 1/K_c)


@njit(cache=True)
def beta_e_slope(P, K_0, K_1, P_e, p_v, x_g0, n_g, K_c):
    """d beta_e / dP."""
    x_0 = 1/K_0
    x_1 = K_1*x_0*(P - P_e) + 1
    x_2 = x_1**(-1/K_1)
    x_3 = -p_v
    x_4 = P + x_3
    x_5 = 1/x_4
    x_6 = 1/n_g
    x_7 = x_g0*(x_5*(P_e + x_3))**x_6
    x_8 = -x_2 - x_7
    x_9 = 1/x_8
    x_10 = x_6*x_7
    x_11 = -x_0*x_2/x_1 - x_10*x_5
    x_12 = x_4**(-2)
    x_13 = x_2/(K_0**2*x_1**2)
    return (-x_11**2/x_8**2 - x_9*(K_1*x_13 + x_10*x_12 + x_13 + x_12*x_7/n_g**2))/(x_11*x_9 + 1/K_c)**2


@njit(cache=True)
def eq24(beta_f, V, Q, omega, dV_dtheta):
    """Eq. (24): dP/dtheta."""
    return (beta_f/V)*(Q/omega - dV_dtheta)


@njit(cache=True)
def chamber_rhs(P_A, P_B, z, v, rise, ret, V0, A, S, k, omega, P_s, P_e, drag, q_sA, q_eA, q_sB, q_eB, q_ab, q_gA, q_gB,
        b_A, b_B):
    """Eq. (24) for chambers A and B: (dP_A/dtheta, dP_B/dtheta) (pmcalc.equations.chamber_rhs)."""
    x_0 = A*v
    x_1 = 1/omega
    x_2 = drag*v + q_ab
    return (
        b_A*(-x_0 + x_1*(q_eA - q_gA + q_sA - x_2))/(A*z + V0),
        b_B*(x_0 + x_1*(q_eB - q_gB + q_sB + x_2))/(A*(S - z) + V0),
    )


@njit(cache=True)
def chamber_jac(P_A, P_B, z, v, rise, ret, V0, A, S, k, omega, P_s, P_e, drag, q_sA, q_eA, q_sB, q_eB, q_ab, q_gA, q_gB,
        b_A, b_B, dq_sA, dq_eA, dq_sB, dq_eB, dq_ab, dq_gA, dq_gB, db_A, db_B):
    """The Jacobian of chamber_rhs in (P_A, P_B): (J_AA, J_AB, J_BA, J_BB), by sympy."""
    x_0 = 1/omega
    x_1 = 1/(A*z + V0)
    x_2 = b_A*x_0*x_1
    x_3 = A*v
    x_4 = drag*v + q_ab
    x_5 = 1/(A*(S - z) + V0)
    x_6 = b_B*x_0*x_5
    return (
        db_A*x_1*(x_0*(q_eA - q_gA + q_sA - x_4) - x_3) + x_2*(-dq_ab - dq_eA - dq_gA - dq_sA),
        dq_ab*x_2,
        dq_ab*x_6,
        db_B*x_5*(x_0*(q_eB - q_gB + q_sB + x_4) + x_3) + x_6*(-dq_ab - dq_eB - dq_gB - dq_sB),
    )
