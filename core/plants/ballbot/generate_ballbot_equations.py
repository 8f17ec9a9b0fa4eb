#!/usr/bin/env python3
"""Derives the 3D ballbot's equations of motion from its Lagrangian (SPEC.md 3.3) and writes
them as C++ (ballbot_equations.inc beside this file).

    python3 core/plants/ballbot/generate_ballbot_equations.py [OUTPUT]

Without OUTPUT it writes core/plants/ballbot/ballbot_equations.inc; the test
plants.ballbot_equations_current runs it into a temporary file and compares, so the committed
output never goes stale. Needs Debian's python3-sympy; the output is deterministic for one
sympy version (the committed file was made with Debian 12's).

The model (Fankhauser and Gwerder 2010's minimal coordinates):
  q = (phi_x, phi_y, phi_z, theta_x, theta_y)
  - Body orientation R = Rz(phi_z) Ry(phi_y) Rx(phi_x) (yaw, pitch, roll); its angular velocity
    in body axes w_b = vee(R^T dR/dt).
  - The ball rolls without slipping and without spinning about the vertical (ground friction):
    its angular velocity is w_k = (theta_x_dot, theta_y_dot, 0) in world axes and its centre
    moves with v_k = r_K (theta_y_dot, -theta_x_dot, 0) (rotation about +x rolls it to -y).
  - The body (with the wheels' masses; inertias Theta_x, Theta_y, Theta_z about the ball centre)
    has its centre of mass l above the ball centre along the body's z axis.
  - Omniwheel i touches the ball at n_i = (sin a cos b_i, sin a sin b_i, cos a) (body axes,
    zenith a, azimuth b_i = 0, 120, 240 deg) and drives along t_i = (-sin b_i, cos b_i, 0); its
    axle is u_i = n_i x t_i. Rolling without slip in t_i: r_W psi_dot_i = -r_K (w_k^b - w_b) . u_i
    (the wheel turns against the ball like meshed gears), w_k^b = R^T w_k. The wheel's spin about
    its axle is w_b . u_i + psi_dot_i; only its axial inertia Theta_W adds to the body's.
  - Motor i applies tau_i between body and wheel i: virtual power sum tau_i psi_dot_i, so the
    generalised force is J_psi^T tau with psi_dot = J_psi(q) q_dot.
  - V = m_AW g l cos(phi_x) cos(phi_y).

Lagrange's equations M(q) q_dd = J_psi^T tau - h(q, q_dot),
  h_i = sum_jk (dM_ij/dq_k - 1/2 dM_jk/dq_i) q_dot_j q_dot_k + dV/dq_i.
theta_x and theta_y are cyclic (M, h and J_psi depend on the three body angles only).
"""

import os
import sys

import sympy as sp


def derive():
    phi = sp.symbols("phi_x phi_y phi_z", real=True)
    theta = sp.symbols("theta_x theta_y", real=True)
    q = list(phi) + list(theta)
    qd = list(sp.symbols("phi_x_dot phi_y_dot phi_z_dot theta_x_dot theta_y_dot", real=True))
    tau = sp.symbols("tau_1 tau_2 tau_3", real=True)
    (r_k, m_k, inertia_k, r_w, inertia_w, m_b, l, inertia_x, inertia_y, inertia_z, g,
     sin_a, cos_a) = sp.symbols(
         "c.r_k c.m_k c.inertia_k c.r_w c.inertia_w c.m_b c.l c.inertia_x c.inertia_y "
         "c.inertia_z c.g c.sin_a c.cos_a", positive=True)

    def rot_x(a):
        return sp.Matrix([[1, 0, 0], [0, sp.cos(a), -sp.sin(a)], [0, sp.sin(a), sp.cos(a)]])

    def rot_y(a):
        return sp.Matrix([[sp.cos(a), 0, sp.sin(a)], [0, 1, 0], [-sp.sin(a), 0, sp.cos(a)]])

    def rot_z(a):
        return sp.Matrix([[sp.cos(a), -sp.sin(a), 0], [sp.sin(a), sp.cos(a), 0], [0, 0, 1]])

    rotation = rot_z(phi[2]) * rot_y(phi[1]) * rot_x(phi[0])
    rotation_dot = sp.zeros(3, 3)
    for j in range(3):
        rotation_dot += rotation.diff(phi[j]) * qd[j]
    skew = sp.simplify(rotation.T * rotation_dot)
    w_body = sp.Matrix([skew[2, 1], skew[0, 2], skew[1, 0]])

    w_ball = sp.Matrix([qd[3], qd[4], 0])
    v_ball = r_k * sp.Matrix([qd[4], -qd[3], 0])
    v_com = v_ball + rotation_dot * sp.Matrix([0, 0, l])

    body_com_inertia = sp.diag(inertia_x - m_b * l**2, inertia_y - m_b * l**2, inertia_z)
    kinetic = (sp.Rational(1, 2) * m_k * (v_ball.T * v_ball)[0]
               + sp.Rational(1, 2) * inertia_k * (w_ball.T * w_ball)[0]
               + sp.Rational(1, 2) * m_b * (v_com.T * v_com)[0]
               + sp.Rational(1, 2) * (w_body.T * body_com_inertia * w_body)[0])

    ratio = r_k / r_w
    w_ball_body = rotation.T * w_ball
    psi_dot = []
    half_sqrt3 = sp.sqrt(3) / 2
    for cos_b, sin_b in ((1, 0), (-sp.Rational(1, 2), half_sqrt3), (-sp.Rational(1, 2), -half_sqrt3)):
        n = sp.Matrix([sin_a * cos_b, sin_a * sin_b, cos_a])
        t = sp.Matrix([-sin_b, cos_b, 0])
        u = n.cross(t)
        rate = -ratio * ((w_ball_body - w_body).T * u)[0]
        psi_dot.append(rate)
        spin = (w_body.T * u)[0] + rate
        kinetic += sp.Rational(1, 2) * inertia_w * spin**2
    potential = m_b * g * l * sp.cos(phi[0]) * sp.cos(phi[1])

    kinetic = sp.expand(kinetic)
    mass = sp.zeros(5, 5)
    for i in range(5):
        for j in range(i, 5):
            entry = sp.expand(kinetic.diff(qd[i]).diff(qd[j]))
            mass[i, j] = entry
            mass[j, i] = entry
    wheel_jacobian = sp.Matrix([[sp.expand(rate.diff(qd[j])) for j in range(5)] for rate in psi_dot])

    bias = []
    for i in range(5):
        total = potential.diff(q[i])
        for j in range(5):
            for k in range(5):
                coefficient = mass[i, j].diff(q[k]) - sp.Rational(1, 2) * mass[j, k].diff(q[i])
                if coefficient != 0:
                    total += coefficient * qd[j] * qd[k]
        bias.append(total)
    generalised_force = wheel_jacobian.T * sp.Matrix(tau)
    rhs = [generalised_force[i] - bias[i] for i in range(5)]
    energy = kinetic + potential
    return phi, qd, tau, mass, rhs, wheel_jacobian, energy


TRIG_NAMES = ("sx", "cx", "sy", "cy", "sz", "cz")


def trig_names(expression, phi):
    """Replaces sin and cos of the body angles by the variables the C++ computes once, then
    removes every sin^2 with sin^2 = 1 - cos^2, so that the polynomial is canonical."""
    replacements = {}
    for name, angle in zip(("x", "y", "z"), phi):
        replacements[sp.sin(angle)] = sp.Symbol("s" + name)
        replacements[sp.cos(angle)] = sp.Symbol("c" + name)
    expression = sp.expand(sp.sympify(expression).xreplace(replacements))
    for name in ("x", "y", "z"):
        s, c = sp.Symbol("s" + name), sp.Symbol("c" + name)
        expression = sp.expand(sp.rem(expression, s**2 + c**2 - 1, s))
    return expression


class Constants:
    """Every parameter-only coefficient becomes a named constant k[i], computed once when the
    plant is built (BallbotCoefficients), so a step multiplies numbers, not parameters."""

    def __init__(self):
        self.values = []
        self.index = {}

    def symbol(self, value):
        value = sp.nsimplify(value) if value.is_number else sp.factor(value)
        if value.is_number:
            return value
        negative = value.could_extract_minus_sign()
        key = -value if negative else value
        if key not in self.index:
            self.index[key] = len(self.values)
            self.values.append(key)
        constant = sp.Symbol(f"k[{self.index[key]}]")
        return -constant if negative else constant


def with_constants(expression, variables, constants):
    polynomial = sp.Poly(expression, *variables)
    total = 0
    for monomial, coefficient in polynomial.terms():
        term = constants.symbol(coefficient)
        for variable, power in zip(variables, monomial):
            term *= variable**power
        total += term
    return total


def emit(name, signature, expressions, outputs, variables, constants):
    temporaries, reduced = sp.cse(expressions, symbols=sp.numbered_symbols("t"),
                                  optimizations="basic")
    lines = [f"BPS_BALLBOT_INLINE void {name}({signature}) {{"]
    for symbol, value in temporaries:
        lines.append(f"  const double {symbol} = {sp.ccode(value)};")
    for output, value in zip(outputs, reduced):
        lines.append(f"  {output} = {sp.ccode(value)};")
    lines.append("}")
    return "\n".join(lines)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    output = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "ballbot_equations.inc")
    phi, qd, tau, mass, rhs, wheel_jacobian, energy = derive()
    trig = [sp.Symbol(name) for name in TRIG_NAMES]
    variables = trig + list(qd) + list(tau)
    constants = Constants()

    def prepared(expressions):
        return [with_constants(trig_names(e, phi), variables, constants) for e in expressions]

    upper = [(i, j) for i in range(5) for j in range(i, 5)]
    mass_code = prepared([mass[i, j] for i, j in upper])
    rhs_code = prepared(rhs)
    wheel_code = prepared([sum(wheel_jacobian[i, j] * qd[j] for j in range(5)) for i in range(3)])
    energy_code = prepared([energy])

    angles = "const double* k, double sx, double cx, double sy, double cy, double sz, double cz"
    rates = ", ".join(f"double {symbol}" for symbol in qd)
    coefficient_lines = [f"inline void BallbotCoefficients(const BallbotConstants& c, double* k) {{"]
    for i, value in enumerate(constants.values):
        coefficient_lines.append(f"  k[{i}] = {sp.ccode(value)};")
    coefficient_lines.append("}")
    parts = [
        "// Generated by core/plants/ballbot/generate_ballbot_equations.py from the ballbot's",
        "// Lagrangian (see that script); do not edit. sx = sin(phi_x), cx = cos(phi_x), and so on;",
        "// k[] holds the parameter products BallbotCoefficients computes once. The includer",
        "// defines BPS_BALLBOT_INLINE (forced inlining lets a loop over particles vectorise).",
        f"// sympy {sp.__version__}.",
        "",
        f"inline constexpr int kBallbotCoefficientCount = {len(constants.values)};",
        "",
        "\n".join(coefficient_lines),
        "",
        "// M(q), the upper triangle row by row: m[0] = M00, m[1] = M01, ..., m[14] = M44.",
        emit("BallbotMassMatrix", f"{angles}, double* m", mass_code,
             [f"m[{k}]" for k in range(len(upper))], variables, constants),
        "",
        "// J_psi^T tau - h(q, q_dot): the right-hand side of M q_dd = J_psi^T tau - h.",
        emit("BallbotRightHandSide",
             f"{angles}, {rates}, double tau_1, double tau_2, double tau_3, double* rhs",
             rhs_code, [f"rhs[{i}]" for i in range(5)], variables, constants),
        "",
        "// psi_dot = J_psi(q) q_dot: each wheel's rate relative to the body (rad/s).",
        emit("BallbotWheelRates", f"{angles}, {rates}, double* psi_dot", wheel_code,
             [f"psi_dot[{i}]" for i in range(3)], variables, constants),
        "",
        "// T + V (J), V measured from the ball centre's height.",
        emit("BallbotEnergy", f"{angles}, {rates}, double* energy", energy_code, ["*energy"],
             variables, constants),
        "",
    ]
    with open(output, "w", encoding="utf-8") as handle:
        handle.write("\n".join(parts))


if __name__ == "__main__":
    main()
