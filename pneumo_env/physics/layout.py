"""Named positions in the flat float64 arrays the numba kernels work on.

The kernels never see a Python object: the plant state is one float64 vector and
the parameters are one float64 vector. These constants name every slot; the
parameter dataclasses in :mod:`pneumo_env.params` fill them and a test keeps the
two in step. The integrator's work vectors are named here too: the integer mode
vector (``M_*``), the guard vector (``G_*``) and the substep-trace columns
(``TRACE_*``). A slot that differs between the two valves is a tuple indexed by the
valve index k (``SUPPLY`` = 0, ``EXHAUST`` = 1), e.g. ``VALVE_LIFT[k]``: kernels never
compute a slot by arithmetic. ``tests/physics/test_layout.py`` checks that the slots
are distinct and in range.

State vector (thesis (2.31), plus three slots the thesis does not need):

====  ==========  =====  ===================================================
slot  name        unit   meaning
====  ==========  =====  ===================================================
0     I_SUP       A      x1, supply-valve coil current
1     X_SUP       m      x2, supply-valve plunger lift (0 = seated/closed)
2     V_SUP       m/s    x3, supply-valve plunger velocity
3     I_EXH       A      x4, exhaust-valve coil current
4     X_EXH       m      x5, exhaust-valve plunger lift
5     V_EXH       m/s    x6, exhaust-valve plunger velocity
6     X_CYL       m      x7, piston position (0 = retracted)
7     V_CYL       m/s    x8, piston velocity
8     P_CYL       Pa     x9, cylinder pressure (absolute)
9     T_GAS       K      cylinder gas temperature (only moves with the
                         optional thermal model of section 5.3)
10    ARMED_SUP   --     1 while the supply plunger has re-seated since its
                         last counted opening (opening-count hysteresis)
11    ARMED_EXH   --     same for the exhaust plunger
====  ==========  =====  ===================================================
"""

# ----------------------------------------------------------------------------- state
I_SUP = 0
X_SUP = 1
V_SUP = 2
I_EXH = 3
X_EXH = 4
V_EXH = 5
X_CYL = 6
V_CYL = 7
P_CYL = 8
T_GAS = 9
ARMED_SUP = 10
ARMED_EXH = 11
N_STATE = 12

# ------------------------------------------------------------------ per valve
# Valve index k: 0 supply, 1 exhaust. Every per-valve slot is a tuple indexed by k.
SUPPLY = 0
EXHAUST = 1
N_VALVES = 2
#: State slot of valve k's coil current [A].
VALVE_CURRENT = (I_SUP, I_EXH)
#: State slot of valve k's plunger lift [m].
VALVE_LIFT = (X_SUP, X_EXH)
#: State slot of valve k's plunger velocity [m/s].
VALVE_VELOCITY = (V_SUP, V_EXH)
#: State slot of valve k's armed flag (opening-count hysteresis).
VALVE_ARMED = (ARMED_SUP, ARMED_EXH)

STATE_NAMES = (
    "supply_current_a",
    "supply_lift_m",
    "supply_velocity_m_s",
    "exhaust_current_a",
    "exhaust_lift_m",
    "exhaust_velocity_m_s",
    "piston_position_m",
    "piston_velocity_m_s",
    "cylinder_pressure_pa",
    "gas_temperature_k",
    "supply_armed",
    "exhaust_armed",
)

# ------------------------------------------------------------------- valve block
# One block per valve; the supply block starts at 0, the exhaust block at NV.
VP_R_COIL = 0  # Ω, coil resistance at the coil temperature, (5.1) evaluated
VP_L0 = 1  # H, L_0 of (2.7)
VP_ALPHA_L = 2  # H/m, α_L of (2.7)
VP_K_MAG = 3  # N·m²/A², μ0·A_p·N²/2 of (2.13)
VP_X0 = 4  # m, x_0 of (2.12)
VP_X_MAX = 5  # m, x_p,max
VP_MASS = 6  # kg, m_p
VP_K_SPRING = 7  # N/m, k_p
VP_F_PRELOAD = 8  # N, F_pld
VP_DAMPING = 9  # N·s/m, b_p
VP_A_ORIFICE = 10  # m², π(d_o/2)² of (2.14)
VP_CIRCUMFERENCE = 11  # m, π·d_o of (2.16)
VP_CD = 12  # -, C_d of (2.19)
VP_V_ON = 13  # V, coil voltage in the PWM on-phase (2.28a)
VP_V_OFF = 14  # V, coil voltage in the off-phase while current flows (<= 0)
VP_OFF_BLOCKS = 15  # 1: current stops at zero in the off-phase (diode/clamp)
VP_OPEN_THRESHOLD = 16  # m, lift above which a seated plunger counts as opened
VP_COIL_MODEL = 17  # 0: thesis coil (2.7)-(2.8); 1: energy-consistent L(x) with full (2.6)
VP_L_LEAK = 18  # H, L_leak of the energy-consistent inductance law
VP_L_SEATED = 19  # H, inductance of the active coil model at x_p = 0 (quiet path)
NV = 20

# ------------------------------------------------------------------ common block
PC_BASE = 2 * NV
PC_P_SUP = PC_BASE + 0  # Pa, supply pressure (absolute)
PC_P_ATM = PC_BASE + 1  # Pa, atmospheric pressure
PC_T_AIR = PC_BASE + 2  # K, supply-air and wall temperature
PC_R_GAS = PC_BASE + 3  # J/(kg·K), specific gas constant of air
PC_GAMMA = PC_BASE + 4  # -, c_p/c_v
PC_PSI_LIN = PC_BASE + 5  # -, pressure ratio above which Ψ is linear (2.22)
PC_PR_CRIT = PC_BASE + 6  # -, P_cr of (2.18)
PC_PSI_CHOKED = PC_BASE + 7  # -, Ψ for P_r <= P_cr (2.20)
PC_PSI_AT_LIN = PC_BASE + 8  # -, Ψ(PC_PSI_LIN), anchor of the linear part
PC_EXP_A = PC_BASE + 9  # -, 2/γ of (2.20)
PC_EXP_B = PC_BASE + 10  # -, (γ+1)/γ of (2.20)
PC_PSI_COEF = PC_BASE + 11  # -, 2γ/(γ-1) of (2.20)
PC_A_CYL = PC_BASE + 12  # m², A_cyl
PC_X_CYL_MAX = PC_BASE + 13  # m, piston stroke
PC_M_PISTON = PC_BASE + 14  # kg, m_piston
PC_K_CYL = PC_BASE + 15  # N/m, k_cyl
PC_F_CYL_PRELOAD = PC_BASE + 16  # N, F_cylpld
PC_F_STATIC = PC_BASE + 17  # N, F_s of (2.24)
PC_F_COULOMB = PC_BASE + 18  # N, Coulomb part of F(v) in (2.24)
PC_B_VISCOUS = PC_BASE + 19  # N·s/m, viscous part of F(v) in (2.24)
PC_DV_KARNOPP = PC_BASE + 20  # m/s, Δv of (2.24)
PC_V_DEAD = PC_BASE + 21  # m³, V_d of (2.27)
PC_THERMAL = PC_BASE + 22  # 1: gas-temperature state with wall heat exchange (5.3)
PC_HEAT_CONDUCTANCE = PC_BASE + 23  # W/K, h·A between gas and walls
PC_CV = PC_BASE + 24  # J/(kg·K), c_v = R/(γ-1)
PC_PERIOD = PC_BASE + 25  # s, PWM period T
PC_H_FINE = PC_BASE + 26  # s, substep while a plunger is in flight
PC_H_COARSE = PC_BASE + 27  # s, substep while only coils and pressure move
PC_H_PISTON = PC_BASE + 28  # s, substep while the piston slides (plungers pinned)
N_PARAMS = PC_BASE + 29

SUPPLY_BLOCK = 0
EXHAUST_BLOCK = NV
#: Offset of valve k's parameter block: slot ``VALVE_BLOCK[k] + VP_*``.
VALVE_BLOCK = (SUPPLY_BLOCK, EXHAUST_BLOCK)

# ---------------------------------------------------------------- mode vector
# Integer vector of the hybrid modes, frozen for one substep (physics/rhs.py fills it).
M_SUP = 0  # plunger mode of the supply valve: FLYING, SEATED or OPEN
M_EXH = 1  # same for the exhaust valve
M_PISTON_HELD = 2  # 1 while static friction or an end stop holds the piston
M_BLOCK_SUP = 3  # 1 while the supply coil current is held at zero (diode/clamp off-phase)
M_BLOCK_EXH = 4  # same for the exhaust coil
M_PISTON_DIR = 5  # ±1, sign of piston motion frozen for a substep
M_BAND = 6  # 1 while a sliding piston is inside the Karnopp band |v| < Δv
N_MODES = 7
#: Mode slot of valve k's plunger mode.
VALVE_MODE = (M_SUP, M_EXH)
#: Mode slot of valve k's blocked-coil flag.
VALVE_BLOCKED = (M_BLOCK_SUP, M_BLOCK_EXH)

# Values of a plunger-mode slot.
FLYING = 0  # free between the stops
SEATED = 1  # pinned on the seat (x_p = 0) by a non-positive net force
OPEN = 2  # pinned at full lift by a non-negative net force

# --------------------------------------------------------------------- guards
# A guard is positive while its mode lasts; the integrator locates its zero crossing.
# Guards that belong to modes that exclude each other still get their own slot, and an
# inactive guard holds INACTIVE. The order matters only for ties (two guards crossing at
# the same fraction of a substep: the lower slot wins).
#: Flying plunger of valve k reaches its seat: x_p.
G_SEAT = (0, 4)
#: Seated plunger of valve k lifts off: −F_net(x_p = 0), (2.15).
G_LIFT_OFF = (1, 5)
#: Plunger of valve k pinned at full lift is released: F_net(x_p,max).
G_RELEASE = (2, 6)
#: Flying plunger of valve k reaches full lift: x_p,max − x_p.
G_FULL_LIFT = (3, 7)
G_PISTON_BREAKAWAY = 8  # held piston: F_s − |F_e| (at a stop: F_s ∓ F_e), (2.24)
G_PISTON_LOW_STOP = 9  # sliding piston reaches x = 0: x
G_PISTON_HIGH_STOP = 10  # sliding piston reaches full stroke: x_cyl,max − x
G_PISTON_REVERSAL = 11  # sliding piston's velocity through zero: v·direction
#: Coil current of valve k reaches zero behind a diode or clamp in the off-phase: i.
G_COIL_ZERO = (12, 13)
G_KARNOPP_EXIT = 14  # sliding piston leaves the Karnopp band: Δv − |v|, (2.24)
#: Armed flying plunger of valve k crosses its open threshold: x_open − x_p.
G_OPEN_THRESHOLD = (15, 16)
N_GUARDS = 17
#: Value of a guard that cannot fire in the current mode.
INACTIVE = 1e300

# ---------------------------------------------------------------- energy audit
# Columns of the (N_VALVES, N_ENERGY) accumulator of physics/energy.py, per valve [J].
EN_ELECTRIC = 0  # ∫u·i dt, electrical work delivered to the coil
EN_RESISTIVE = 1  # ∫R·i² dt, heat in the coil resistance
EN_MAGNET = 2  # ∫F_M·ẋ_p dt, work of the magnetic force on the plunger
EN_PRESSURE = 3  # ∫F_prs·ẋ_p dt, work of the pressure force (2.14) on the plunger
EN_DAMPING = 4  # ∫b_p·ẋ_p² dt, heat in the plunger damping
EN_IMPACT = 5  # kinetic + spring energy removed by projections (plastic impacts on a stop)
EN_CLAMP = 6  # magnetic energy removed by projections (current or lift clamped)
N_ENERGY = 7

# -------------------------------------------------------------- substep trace
# One row per substep: time, the state vector, the two coil voltages.
TRACE_TIME = 0  # s, time since the start of the period
TRACE_STATE = 1  # first state column: state slot j is column TRACE_STATE + j
#: Trace column of valve k's coil voltage [V].
TRACE_VOLTAGE = (TRACE_STATE + N_STATE, TRACE_STATE + N_STATE + 1)
N_TRACE_COLS = TRACE_STATE + N_STATE + 2
