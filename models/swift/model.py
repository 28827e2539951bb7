"""The SWIFT-Tyre 1.0 rigid-ring model on a test rig: states and equations of motion.

Equations of motion after docs/readings.md ("In-plane equations of motion"), in rim
axes moving with the axle (x forward along the road, y left, z up; ISO W-axis signs):

belt (relative to the rim)    m_b·ρ̈bx = Fcx − F_bx
                              m_b·ρ̈bz = Fcz − F_bz + F_grv − m_b·z̈_axle
                              I_by·(Ω̇ + ρ̈bθ) = −M_by − R_lb·F_rx + M_y
rim spin                      I_rim·Ω̇ = M_by + T_drive          (or Ω held)
contact patch (along the plane, relative to the belt point at the bottom)
                              m_r·(a_belt,t − R_lb·ρ̈bθ + ρ̈rx) = F_x − F_rx
out of plane                  m_b·ρ̈by = F_ry − F_by
                              I_bx·ρ̈bγ = −M_bx + R_lb·F_ry + M_x + I_by·Ω_b·ρ̇bψ
                              I_bz·ρ̈bψ = −M_bz + M_rz − I_by·Ω_b·ρ̇bγ     (gyroscopic)
                              m_r·(ρ̈by + R_lb·ρ̈bγ + ρ̈ry) = F_y − F_ry
                              I_r·(ρ̈bψ + ρ̈rψ) = M_z − M_rz

with (Fcx, Fcz) the normal force F_n and the residual force F_rx of the contact patch
rotated from the effective plane (height w, angle β) into rim axes, F_n the residual
vertical spring (series pair reproducing (220)) plus VERTICAL_DAMPING, and R_lb the distance
of the belt centre from the effective plane. The slip forces F_x, F_y, M_z, M_y, M_x come
from MF-Tyre 5.2 at the contact patch's transient slips (234)–(235) and the lateral
counterpart of (87) with σc = m·a (232); see :mod:`models.swift.slip`.

Modelling choices that the manual leaves open (each one named here, once):
- :data:`SLIP_FROM_DEFLECTION_RATES`: the contact slip velocities contain the *rates* of
  the belt and residual deflections, not the yaw/camber angles themselves, as (236)–(237)
  imply (their compliances are translation, residual and wind-up/camber only); so steady
  rolling gives exactly the MF steady state at the rig's slip angle and camber;
- the contact patch hangs (through the residual springs) on the belt point at the bottom,
  which moves with the belt's translation and with its wind-up (−R_lb·ρbθ along the
  plane), so F_rx and its torque −R_lb·F_rx on the belt are work-conjugate; the rim's own
  rotation is the rolling, V_c,sx = v_patch − R_e·Ω. In steady state this is the MF slip
  (9), and the compliances in series are those of (236);
- :data:`BELT_STIFFNESS_LAG`: (208)–(210) evaluated at the belt's load (its deflection at
  the nominal stiffness), low-passed;
- :data:`CONTACT_LENGTH_LOAD`: the contact length (231) at the current load (normalised
  by Fz0, note step 7), the normal force F_n, through the FLT_A filter
  (:func:`models.swift.contact.contact_length_rate`), with
  :data:`models.swift.contact.CONTACT_ROOT_BLEND` near zero load;
- :data:`models.swift.vertical.MAX_SERIES_STIFFNESS_RATIO`: where (220) is stiffer than a
  belt in series can follow (a guard: :mod:`models.swift.guards` reports where it acts);
- the adhesion level m of (232)–(233): :func:`models.swift.contact.adhesion_level`;
- the effective plane is evaluated under the belt centre; the road profile is taken along
  the direction of travel even with a slip angle (a 2-D road);
- left out, for want of a formula in the manual: the extra rolling-radius variation over
  obstacles (note, step 8) and the phase-leading network of the aligning moment (Maurice,
  1999) — M_z is the MF aligning moment at the contact patch's transient slips.

The right-hand side works on plain floats (it is the inner loop of the integration).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from models.swift import guards
from models.swift.contact import (
    ADHESION_MIN,
    CONTACT_ROOT_BLEND,
    contact_damping_time,
)
from models.swift.parameters import SwiftParameters
from models.swift.ring import BELT_STIFFNESS_FLOOR, gravity_force
from models.swift.road import MIN_FOLLOWER_SPACING, BasicCurveGrid
from models.swift.slip import SlipForces
from models.swift.vertical import (
    MAX_SERIES_STIFFNESS_RATIO,
    with_bottoming,
)

# See the module docstring. False adds the kinematic slip angle of the yawed belt and patch,
# −Vx·(ρbψ + ρrψ), to the lateral slip velocity (steady rolling then differs from the MF).
SLIP_FROM_DEFLECTION_RATES = True

STATES = (
    "theta", "omega", "rho_bx", "rho_bz", "rho_btheta", "v_bx", "v_bz", "v_btheta",
    "rho_rx", "v_rx", "q_x", "z_axle", "v_axle", "a", "rho_bq",
    "rho_by", "rho_bgamma", "rho_bpsi", "v_by", "v_bgamma", "v_bpsi",
    "rho_ry", "rho_rpsi", "v_ry", "v_rpsi", "zeta_y",
)  # fmt: skip
INDEX = {name: i for i, name in enumerate(STATES)}
OUT_OF_PLANE = tuple(INDEX[n] for n in STATES[15:])

# Quantities the right-hand side reports besides the derivatives, in this order.
OUTPUTS = (
    "w", "beta", "Fz", "Fx", "Fy", "My", "Mz", "Mx", "Fn", "Fx_contact", "Fx_axle",
    "Fy_axle", "Fz_axle", "My_axle", "Re", "Rl", "kappa", "alpha", "rho_rz", "omega_belt",
)  # fmt: skip

# The contact length filter FLT_A ≤ 0 means "no filter": a fast lag of this bandwidth
# [rad/s] stands in for the algebraic loop a → λ_imp → w → Fz → a.
UNFILTERED_BANDWIDTH = 1.0e4
# Lower bound of the contact relaxation length σc = m·a [m] (lift-off gives a = 0); a
# reported guard (models.swift.guards) while the tyre is in contact.
SIGMA_MIN = guards.SIGMA_MIN
# (208)–(210) correct the in-plane belt stiffness "for deflection and speed" (Table 53:
# "change of in-plane belt translation frequency with speed"). Taken with the belt's own
# deflection, 1 − q_bVx·√Qv makes the belt force c·ρ fall with deflection beyond
# √Qv = 1/(1.5·q_bVx): with the example file (Q_BVX ≈ 4) the belt cannot carry FNOMIN at
# 20 m/s at all. We read the deflection in (208) as a measure of the belt's load — the
# deflection at the *nominal* stiffness, |F_b|/c_bx0 (|F_b| the belt spring force) — taken
# at the operating point: low-passed with this time constant [s] (state rho_bq), so the
# belt modes keep their frequency through a cleat. In a steady state rho_bq = |F_b|/c_bx0.
# The stiffness then falls monotonically with speed and load. Inference, ours.
BELT_STIFFNESS_LAG = 0.1
# The load of the contact length (231) (issue 5: "at the current load"; note step 7: Fz/Fz0).
# "normal force": F_n as it is, the manual's (231) at the current load, read literally.
# "settled": the normal force the present total deflection carries with the belt in
# equilibrium on its spring, s·P(ρ̄z − F_grv·cos β/(c_bz·R0))·Fz0 of (220) (F_n in any
# steady state, without the belt's own vibration). The settled load was chosen while the
# example's Q_V2 was taken as printed: (220) was then 2.5–4× stiffer at 10–20 m/s and the
# loop a → λ_imp → w → F_n → a gained more than 1 where the front follower climbs a basic
# function (a → 373 mm and Fz 91 kN over the 20 mm cleat at 20 m/s). With the speed term
# of the ruling (parameters.SPEED_TERM_READING) it no longer runs away. Measured on the
# example tyre (tests/test_swift_contact.py), raw normal force vs settled load: the loop
# gain peaks at 0.19 / 0.14 (10 mm × 50 mm cleat, 20 m/s), 0.21 / 0.15 (40 m/s),
# 0.28 / 0.22 (20 mm × 50 mm, 20 m/s), 0.24 / 0.22 (40 m/s); a peaks at 79 / 73 mm on the
# 20 mm cleat at 40 m/s, and the peak contact Fz differs by less than 2 %. So the evidence
# supports the manual's own reading, and the run uses F_n; "settled" stays as the switch.
CONTACT_LENGTH_LOAD = "normal force"  # or "settled"
CONTACT_LENGTH_READING = (
    "(231) at the current load Fz/Fz0 (half length), the contact's normal force F_n itself "
    "(model.CONTACT_LENGTH_LOAD = 'normal force': with the ruling's speed term the loop "
    "a → λ_imp → w → F_n → a gains at most 0.28 on the presets at 20–40 m/s, no run-away); "
    f"root blended below {CONTACT_ROOT_BLEND}·FNOMIN (contact.CONTACT_ROOT_BLEND, a "
    "reported guard)")


@dataclass(frozen=True)
class Rig:
    """The test rig: how the axle moves and how the rim spins.

    ``axle="height"``: the axle runs at constant height ``height`` [m] (absolute, road
    frame). ``axle="load"``: it is pressed down with ``load`` [N] (the static contact
    load) through a soft suspension spring ``suspension_stiffness`` [N/m] and damper
    ``suspension_damping`` [N·s/m], carrying ``axle_mass`` [kg] plus the rim share M_A·m0;
    ``height`` is then the spring's reference height (its static position).
    ``spin="free"``: the rim spins with inertia I_AY·I0 + ``wheel_inertia`` under
    ``drive_torque`` [N·m] (> 0 drives, < 0 brakes); ``spin="driven"``: Ω is held.
    """

    speed: float  # forward speed of the axle along the road [m/s]
    x0: float = 0.0  # axle position at t = 0 [m]
    slip_angle: float = 0.0  # [rad], ISO: α > 0 gives Fy < 0
    camber: float = 0.0  # [rad]
    axle: str = "height"
    height: float = 0.3
    load: float = 4000.0
    axle_mass: float = 30.0
    suspension_stiffness: float = 20000.0
    suspension_damping: float = 1500.0
    spin: str = "free"
    wheel_inertia: float = 0.8
    drive_torque: float = 0.0
    in_plane: bool = True  # slip forces Fx, My (USE_MODE 21, 23, 24)
    out_of_plane: bool = True  # Fy, Mx, Mz and the lateral ring (22, 23, 24)

    def __post_init__(self) -> None:
        # Plain floats: one numpy scalar here (e.g. a height computed from a state array)
        # would turn every operation of the right-hand side into numpy-scalar arithmetic,
        # several times slower than float arithmetic (and the same numbers).
        for f in fields(self):
            if f.type == "float":
                object.__setattr__(self, f.name, float(getattr(self, f.name)))

    @property
    def Vx(self) -> float:
        return self.speed * math.cos(self.slip_angle)

    @property
    def Vy(self) -> float:
        return self.speed * math.sin(self.slip_angle)


class SwiftModel:
    """States, right-hand side and outputs of one tyre on one rig over one road grid."""

    def __init__(self, p: SwiftParameters, rig: Rig, grid: BasicCurveGrid,
                 slip: SlipForces) -> None:
        self.p, self.rig, self.grid, self.slip = p, rig, grid, slip
        self.rim_inertia = p.I_ay + rig.wheel_inertia
        self.axle_mass = p.m_a + rig.axle_mass
        # preload that makes the static contact load equal rig.load at the reference height
        self.preload = rig.load + (p.m_b + self.axle_mass) * p.c_grv
        self.probe = [0.0, 0.0, 0.0, 0.0]  # last (Fn, κ, α, σc) seen by the right-hand side
        self.steady_residual = math.nan  # set by integrate.steady_state
        # guards.REPORTED[i] changed a value since the integrator last looked (it resets)
        self.guard_hits = [False] * len(guards.REPORTED)
        self.rhs = _make_rhs(self)
        self._uneven = grid.uneven  # prefix counts of the cells where it is not level
        self._level_grid = (float(grid.x0), float(grid.dx), len(self._uneven) - 1)

    def level_between(self, x_lo: float, x_hi: float) -> bool:
        """True when the basic curve is level (no step's function) on [x_lo, x_hi]."""
        gx0, gdx, n = self._level_grid  # (the integrator asks at every long step)
        i = int((x_lo - gx0) / gdx) - 1
        j = int((x_hi - gx0) / gdx) + 2
        i = 0 if i < 0 else n if i > n else i
        j = 0 if j < 0 else n if j > n else j
        return self._uneven[j] == self._uneven[i]

    @property
    def size(self) -> int:
        return len(STATES)

    def frozen(self) -> tuple[int, ...]:
        """Indices whose derivative is identically zero on this rig (held states)."""
        held = []
        if self.rig.spin != "free":
            held.append(INDEX["omega"])
        if self.rig.axle != "load":
            held += [INDEX["z_axle"], INDEX["v_axle"]]
        if not self.rig.out_of_plane:
            held += list(OUT_OF_PLANE)
        return tuple(held)


def _make_rhs(model: SwiftModel):
    """Build the float-only right-hand side ``rhs(t, y, out=None) -> list`` of ``model``.

    The hot formulas of :mod:`ring`, :mod:`vertical`, :mod:`contact` and the basic-curve
    lookup of :class:`BasicCurveGrid` are written out inline here (same equations, cited);
    tests check the inline forms against those functions.
    """
    p, rig, grid, slip = model.p, model.rig, model.grid, model.slip
    sqrt, atan = math.sqrt, math.atan
    z_grid, gx0 = grid.z, grid.x0
    inv_gdx, g_last = 1.0 / grid.dx, len(grid.z) - 1
    R0, Fz0, Omega0 = p.R0, p.Fz0, p.Omega0
    m_b, I_by, I_bx, m_r, I_r = p.m_b, p.I_by, p.I_bx, p.m_r, p.I_r
    c_bx0, c_bt0, q_bvx, q_bvt = p.c_bx0, p.c_bt0, p.q_bvx, p.q_bvt
    k_bx, k_bt, c_by, k_by, c_bg, k_bg = p.k_bx, p.k_bt, p.c_by, p.k_by, p.c_bg, p.k_bg
    c_rx, k_rx, c_ry, k_ry, c_rp, k_rp = p.c_rx, p.k_rx, p.c_ry, p.k_ry, p.c_rp, p.k_rp
    q_a1, q_a2, q_limp1, q_limp2 = p.q_a1, p.q_a2, p.q_limp1, p.q_limp2
    q_re0, q_v1, q_v2, q_fcx, q_fcy = p.q_re0, p.q_v1, p.q_v2, p.q_fcx, p.q_fcy
    q_fz1, q_fz2 = p.q_fz1, p.q_fz2
    Kz = p.Kz
    bottoming = p.bottom_stiff > 0.0
    # vertical.with_bottoming changes F_n only within BOTTOM_TRNSF/2 of the bottoming curve
    bot_k, bot_r, bot_h = p.bottom_stiff, p.rim_radius + p.bottom_offst, 0.5 * p.bottom_trnsf
    flt_a = p.flt_a if p.flt_a > 0.0 else UNFILTERED_BANDWIDTH
    F_grv = gravity_force(p)
    rho_fz0 = Fz0 / p.Cz  # (223)
    breff, dreff, freff = p.breff, p.dreff, p.freff
    floor = BELT_STIFFNESS_FLOOR
    V, x0 = rig.speed, rig.x0
    Vx, Vy = rig.Vx, rig.Vy
    absVx = abs(Vx)
    tau = contact_damping_time(Vx, p.q_kc1, p.q_kc2)  # (235)
    z_ref = rig.height
    load_mode = rig.axle == "load"
    free_spin = rig.spin == "free"
    lateral = rig.out_of_plane
    m_ax, ks, cs = model.axle_mass, rig.suspension_stiffness, rig.suspension_damping
    preload, c_grv = model.preload, p.c_grv
    I_rim, T_drive = model.rim_inertia, rig.drive_torque
    slip_output = slip.output  # SlipForces.output: index i of slip.OUTPUTS
    probe = model.probe
    zeros11 = [0.0] * 11
    inv_lag = 1.0 / BELT_STIFFNESS_LAG
    max_ratio = MAX_SERIES_STIFFNESS_RATIO
    rates_only = SLIP_FROM_DEFLECTION_RATES
    if CONTACT_LENGTH_LOAD not in ("settled", "normal force"):
        raise ValueError(f"CONTACT_LENGTH_LOAD {CONTACT_LENGTH_LOAD!r}")
    settled_load = CONTACT_LENGTH_LOAD == "settled"
    hits = model.guard_hits  # marks of the guards that acted (models.swift.guards)
    blend_load = CONTACT_ROOT_BLEND * Fz0
    sqrt_blend = math.sqrt(CONTACT_ROOT_BLEND)
    min_spacing = MIN_FOLLOWER_SPACING

    def basic(x: float) -> tuple[float, float]:
        # BasicCurveGrid.height: linear interpolation, level beyond the grid
        u = (x - gx0) * inv_gdx
        if u <= 0.0:
            return z_grid[0], 0.0
        i = int(u)
        if i >= g_last:
            return z_grid[g_last], 0.0
        z0 = z_grid[i]
        dz = z_grid[i + 1] - z0
        return z0 + (u - i) * dz, dz * inv_gdx

    def rhs(t: float, y, out: list | None = None) -> list:
        (_, Om, rbx, rbz, rbt, vbx, vbz, vbt, rrx, vrx, qx, za, vza, af, rbq,
         rby, rbg, rbp, vby, vbg, vbp, rry, rrp, vry, vrp, zy) = y
        # -- effective road under the belt centre: two-point follower (notes 6–7, (227)) ---
        xb = x0 + V * t + rbx
        spacing = 2.0 * (q_limp1 * af + q_limp2 * af * af)  # road.follower_spacing (227)
        if spacing < min_spacing:
            spacing = min_spacing
        zr, sr = basic(xb - 0.5 * spacing)
        zf, sf = basic(xb + 0.5 * spacing)
        w = 0.5 * (zr + zf)
        tb = (zf - zr) / spacing  # spacing ≥ road.MIN_FOLLOWER_SPACING
        dwdx = 0.5 * (sr + sf)
        cb = 1.0 / sqrt(1.0 + tb * tb)
        sb = tb * cb
        # distances to the effective plane, the line through (xb, w) at angle β (unit
        # normal (−sin β, cos β)): the belt centre (xb, z_axle + ρbz) and the rim centre
        # (xb − ρbx, z_axle), whose offset from the belt centre along the normal is rbn
        z_axle = z_ref + za
        rbn = rbz * cb - rbx * sb  # belt displacement along the plane normal
        Rlb = (z_axle + rbz - w) * cb  # belt centre to the plane
        Rl = Rlb - rbn  # rim centre to the plane: (z_axle − w)·cos β + ρbx·sin β
        om = Om / Omega0  # Ω̄
        R_om = (q_re0 + q_v1 * om * om) * R0  # (217)–(218), vertical.free_radius_of_spin
        rho_z = R_om - Rl  # (219)
        # -- belt springs (208)–(213), ring.belt_stiffness at the belt-load deflection ----
        rho_b = sqrt(rbx * rbx + rbz * rbz)
        root = sqrt(abs(om) * (rbq if rbq > 0.0 else 0.0) / R0)  # √Qv (208)
        fx = 1.0 - q_bvx * root
        ft = 1.0 - q_bvt * root
        if fx < floor or ft < floor:  # ring.BELT_STIFFNESS_FLOOR, a reported guard
            hits[guards.BELT_FLOOR] = True
            fx, ft = max(fx, floor), max(ft, floor)
        c_bx = c_bx0 * fx  # (209)
        c_bt = c_bt0 * ft  # (210)
        Fbx = c_bx * rbx + k_bx * vbx  # (211)
        Fbz = c_bx * rbz + k_bx * vbz  # (212)
        Mby = c_bt * rbt + k_bt * vbt  # (213)
        # -- residual springs (228)–(230) ------------------------------------------------
        Frx = c_rx * rrx + k_rx * vrx
        Fry = c_ry * rry + k_ry * vry
        Mrz = c_rp * rrp + k_rp * vrp
        # -- normal force: residual spring in series with the belt, vertical.py (220) ----
        rho_r = R_om - Rlb  # = ρz − rbn
        gx, gy = q_fcx * Frx / Fz0, q_fcy * Fry / Fz0
        s = 1.0 + q_v2 * abs(om) - gx * gx - gy * gy  # vertical.load_factor
        if rho_r > 0.0 and s > 0.0:  # vertical.residual_vertical_force
            r = rho_r / R0
            eps = Fz0 / (c_bx * R0)
            slope = eps * (2.0 * q_fz2 * r + q_fz1)
            if s * slope > max_ratio:  # vertical.MAX_SERIES_STIFFNESS_RATIO (reported)
                s = max_ratio / slope
                hits[guards.SERIES_STIFFNESS] = True
            qa = s * q_fz2 * eps * eps
            qb = s * slope - 1.0
            qc = s * (q_fz2 * r * r + q_fz1 * r)
            disc = qb * qb - 4.0 * qa * qc
            denom = -qb + (sqrt(disc) if disc > 0.0 else 0.0)
            if disc > 0.0 and denom > 1e-12:
                Fn = 2.0 * qc / denom * Fz0
            else:  # beyond the fold (vertical.residual_vertical_force), reported
                hits[guards.SERIES_FOLD] = True
                Fn = 2.0 * qc / denom * Fz0 if denom > 1e-12 else qc * Fz0
            if Kz:  # d(Rlb)/dt at the present plane angle (β̇ left out: on the tabulated
                # basic curve it is a train of spikes at the grid nodes)
                rate = (vza + vbz - dwdx * (V + vbx)) * cb
                Fn -= Kz * rate
                if Fn < 0.0:
                    Fn = 0.0
        else:
            Fn = 0.0
        if bottoming and Fn - bot_k * (bot_r - Rl) < bot_h:  # near or past the rim
            Fn_total = with_bottoming(Fn, Rl, p)  # acts on the rim
        else:
            Fn_total = Fn
        F_bot = Fn_total - Fn
        # -- contact length (231) and its filter (FLT_A) ---------------------------------
        # (231) at the current load (CONTACT_LENGTH_LOAD)
        if settled_load:  # s·P(ρ̄) of (220) at the deflection with the belt settled
            r = (rho_z - F_grv * cb / c_bx) / R0
            F_a = s * (q_fz2 * r * r + q_fz1 * r) * Fz0 if r > 0.0 and s > 0.0 else 0.0
        else:
            F_a = Fn
        if 0.0 < F_a < blend_load:  # contact.CONTACT_ROOT_BLEND, a reported guard
            hits[guards.ROOT_BLEND] = True
        fz = F_a / Fz0 if F_a > 0.0 else 0.0  # contact.half_contact_length_scalar
        if fz >= CONTACT_ROOT_BLEND:
            root = sqrt(fz)
        else:  # contact._blended_root
            u = fz / CONTACT_ROOT_BLEND
            root = sqrt_blend * u * (1.5 - 0.5 * u)
        a_target = R0 * (q_a2 * fz + q_a1 * root)  # (231)
        da = flt_a * (a_target - af)  # contact.contact_length_rate, the FLT_A reading
        # -- contact slip (234)–(235); lateral like (87); σc = m·a (232) -------------------
        rd = rho_z / rho_fz0 if rho_z > 0.0 else 0.0
        Re = R_om - rho_fz0 * (dreff * atan(breff * rd) + freff * rd)  # (222)–(224)
        Om_b = Om + vbt
        if Rlb > R_om:  # the lever of the contact forces: at most the free radius (a
            Rlb = R_om  # lifted tyre's patch stays on the belt)
        # the patch hangs on the belt point at the bottom (belt translation and wind-up);
        # the rim's rotation is the rolling: V_c,sx = v_patch − Re·Ω
        Vsx = (Vx + vbx) * cb + (vza + vbz) * sb - Rlb * vbt + vrx - Re * Om
        m = slip.m
        sigma = m * af
        if Fn > 0.0:  # reported guards, in contact (off the road no slip force acts)
            if m <= ADHESION_MIN:
                hits[guards.ADHESION_FLOOR] = True
            if sigma < SIGMA_MIN:
                hits[guards.SIGMA_FLOOR] = True
        if sigma < SIGMA_MIN:
            sigma = SIGMA_MIN
        D = sigma + tau * absVx
        kappa = qx - tau / D * Vsx
        dqx = (-Vsx * sigma / D - absVx * qx) / D
        if lateral:
            Vsy = Vy + vby + Rlb * vbg + vry  # deflection rates (SLIP_FROM_DEFLECTION_RATES)
            if not rates_only:
                Vsy -= Vx * (rbp + rrp)
            dzy = (Vsy - absVx * zy) / sigma
        alpha = atan(zy)
        probe[0], probe[1], probe[2], probe[3] = Fn, kappa, alpha, sigma
        # -- slip forces: MF-Tyre 5.2 expansion (zero at lift-off) ----------------------
        if Fn > 0.0:
            pt = slip.point
            d0, d1, d2 = Fn - pt[0], kappa - pt[1], alpha - pt[2]
            Fx, My = slip_output(0, d0, d1, d2), slip_output(3, d0, d1, d2)
            if lateral:
                Fy, Mz = slip_output(1, d0, d1, d2), slip_output(2, d0, d1, d2)
                Mx = slip_output(4, d0, d1, d2)
            else:
                Fy = Mz = Mx = 0.0
        else:
            Fx = Fy = Mz = My = Mx = 0.0
        # -- accelerations ---------------------------------------------------------------
        Fcx = Frx * cb - Fn * sb  # contact patch on the belt, in rim axes
        Fcz = Frx * sb + Fn * cb
        if load_mode:
            aza = (Fbz + F_bot * cb + m_ax * c_grv - preload - ks * za - cs * vza) / m_ax
        else:
            aza = 0.0
        abx = (Fcx - Fbx) / m_b
        abz = (Fcz - Fbz + F_grv) / m_b - aza
        spin_acc = (-Mby - Rlb * Frx + My) / I_by  # belt, absolute
        dOm = (Mby + T_drive) / I_rim if free_spin else 0.0
        arx = (Fx - Frx) / m_r - (abx * cb + (abz + aza) * sb - Rlb * (spin_acc - dOm))
        if lateral:
            Fby = c_by * rby + k_by * vby  # (214)
            Mbx = c_bg * rbg + k_bg * vbg  # (215)
            Mbz = c_bg * rbp + k_bg * vbp  # (216)
            gyro = I_by * Om_b
            aby = (Fry - Fby) / m_b
            abg = (-Mbx + Rlb * Fry + Mx + gyro * vbp) / I_bx
            abp = (-Mbz + Mrz - gyro * vbg) / I_bx
            ary = (Fy - Fry) / m_r - (aby + Rlb * abg)
            arp = (Mz - Mrz) / I_r - abp
            lat = [vby, vbg, vbp, aby, abg, abp, vry, vrp, ary, arp, dzy]
        else:
            Fby = 0.0
            lat = zeros11
        if out is not None:
            Fz_road = Fx * sb + Fn_total * cb
            Fx_road = Fx * cb - Fn_total * sb
            out[:] = (w, atan(tb), Fz_road, Fx_road, Fy, My, Mz, Mx, Fn_total, Fx, Fbx,
                      Fby, Fbz + F_bot * cb, Mby, Re, Rl, kappa, alpha, rho_r, Om_b)
        return [Om, dOm, vbx, vbz, vbt, abx, abz, spin_acc - dOm, vrx, arx, dqx,
                vza if load_mode else 0.0, aza, da, (c_bx * rho_b / c_bx0 - rbq) * inv_lag,
                *lat]

    return rhs
