"""Type stubs of urdyn's Python package (the extension module `urdyn._urdyn`).

Shapes: q (nq,), velocity-space vectors qd, qdd, tau (nv,); batches (N, nq) / (N, nv).
Inputs are numpy float64 arrays or anything numpy converts (lists); outputs are new arrays.
The state methods (mass_matrix … potential_energy_regressor, not fk/jacobian/frame_* nor the
batches) compute in float32 and return float32 when every argument is a 1-D float32 array
(the model cast to f32); any other input computes in float64.
"""

from os import PathLike
from typing import Any, Literal, Optional, Sequence, Tuple, TypedDict, Union, final

import numpy as np
import numpy.typing as npt

from ._compile import CompiledModel as CompiledModel
from ._compile import CompilerNotFoundError as CompilerNotFoundError
from ._compile import UnsafeCacheError as UnsafeCacheError
from ._compile import compile as compile

ArrayLike = Union[npt.ArrayLike, Sequence[float]]
F64 = npt.NDArray[np.float64]
# float64, or float32 when every argument of a state method is a float32 array.
Real = Union[npt.NDArray[np.float64], npt.NDArray[np.float32]]
Convention = Literal["world", "local", "world_aligned", "planar"]
SpatialConvention = Literal["world", "local", "world_aligned"]

class UrdfError(Exception):
    """A URDF that cannot be imported; `line`, `column` locate the element (1-based) or are None."""

    line: Optional[int]
    column: Optional[int]

class SingularError(ArithmeticError):
    """The mass matrix is singular at this state: forward dynamics is undefined. `joint` names
    the joint whose pivot vanished, `pivot` is its value, `row` the batch row (None outside a
    batch)."""

    joint: str
    pivot: float
    row: Optional[int]

__all__ = [
    "Model",
    "CompiledModel",
    "CompilerNotFoundError",
    "UnsafeCacheError",
    "compile",
    "Contact",
    "ClosedForm",
    "UrdfError",
    "SingularError",
    "ConstraintError",
    "derive",
    "compare",
]
__version__: str

class ConstraintError(ValueError):
    """A constraint set that cannot be used (unknown frame, bad gain, a redundant set without
    damping, unconverged iterations); `constraint` names the constraint, or is None."""

    constraint: Optional[str]

@final
class Contact:
    """A point (3d) or frame (6d) contact of `frame` with the world, or with `frame2` a loop
    closure; `placement`, `placement2`, `anchor` are (4, 4) transforms; `kp`, `kd` Baumgarte gains."""

    def __new__(
        cls,
        frame: str,
        type: Literal["3d", "6d"] = "3d",
        reference: Literal["local", "world", "local_world_aligned"] = "local",
        *,
        frame2: Optional[str] = None,
        placement: Optional[npt.NDArray[np.float64]] = None,
        placement2: Optional[npt.NDArray[np.float64]] = None,
        anchor: Optional[npt.NDArray[np.float64]] = None,
        kp: float = 0.0,
        kd: float = 0.0,
        name: Optional[str] = None,
    ) -> "Contact": ...
    @property
    def frame(self) -> str: ...
    @property
    def type(self) -> str: ...
    @property
    def dim(self) -> int: ...
    @property
    def reference(self) -> str: ...
    @property
    def frame2(self) -> Optional[str]: ...
    def __getnewargs_ex__(self) -> Tuple[Tuple[str, str, str], dict[str, Any]]: ...

@final
class ClosedForm:
    """Closed form (M, C, g, FK, task Jacobian) of a planar model."""

    @property
    def text(self) -> str: ...
    @property
    def latex(self) -> str: ...
    @property
    def symbolic(self) -> bool: ...
    def render(self, latex: bool = False, digits: Optional[int] = None, frame: Optional[str] = None) -> str:
        """The equations as text or LaTeX; digits 1-17 (None: every digit); KeyError for an unknown frame."""
    def emit(self, language: str, frame: Optional[str] = None) -> str:
        """The equations as code: python, rust, c, sympy or json. ValueError for another language."""
    def to_sympy(self, frame: Optional[str] = None) -> dict[str, Any]:
        """sympy Matrices mass_matrix, coriolis, gravity, nle, fk, jacobian, expressions
        kinetic_energy, potential_energy, symbols q, qd, and parameters. ImportError without sympy."""

class Quantity(TypedDict):
    name: str
    max_abs: float
    max_rel: float
    compared: int
    skipped: Optional[str]
    non_finite: int

class Comparison(TypedDict):
    passed: bool
    tolerance: float
    quantities: list[Quantity]
    table: str

@final
class Model:
    """A robot model from a URDF with its preallocated buffers; picklable.

    Every method raises FloatingPointError (naming it; in a batch, the lowest failing row)
    rather than return inf or nan, TypeError for bytes, str or complex input, and MemoryError
    past the size limits (nv x nv matrices for nv <= 5000, derivatives and Minv for
    nv <= 1024). Long batches honour Ctrl-C.

    Names are the Rust library's (`gravity_torques`, `coriolis_matrix`, `nonlinear_effects`,
    `forward_dynamics`); `gravity_torque`, `coriolis`, `nle` and `aba` are aliases kept for
    compatibility (same arguments, same result)."""

    def compile(self, algorithms: Optional[Sequence[str]] = None, **kwargs: Any) -> CompiledModel:
        """Straight-line C generated for this robot, compiled and loaded (see
        `urdyn.compile`): an object with this model's methods for the algorithms asked."""
    def _generate_c(
        self,
        algorithms: Optional[Sequence[str]] = None,
        frames: Optional[Sequence[str]] = None,
        convention: SpatialConvention = "world_aligned",
        max_ops: int = 1000000,
    ) -> Tuple[str, str, str, dict[str, Any]]: ...
    @staticmethod
    def from_urdf(
        path: Union[str, PathLike[str]],
        floating_base: bool = False,
        mimic: Literal["follow", "independent"] = "follow",
        gravity: Optional[Sequence[float]] = None,
    ) -> Model:
        """Loads a URDF file (gravity default [0, 0, -9.81] m/s²). Raises OSError
        (FileNotFoundError, …) for a file that cannot be read, UrdfError for an invalid one."""
    @staticmethod
    def from_urdf_string(
        text: str,
        floating_base: bool = False,
        mimic: Literal["follow", "independent"] = "follow",
        gravity: Optional[Sequence[float]] = None,
    ) -> Model:
        """Loads a URDF document given as a string. Raises UrdfError."""
    @property
    def name(self) -> str: ...
    @property
    def nq(self) -> int:
        """Number of configuration coordinates."""
    @property
    def nv(self) -> int:
        """Number of velocity coordinates (degrees of freedom)."""
    @property
    def joint_names(self) -> list[str]:
        """Joints with coordinates, in the order of q and v."""
    @property
    def frame_names(self) -> list[str]:
        """Every link and joint frame."""
    @property
    def gravity(self) -> F64:
        """Gravity in the world frame, m/s², (3,)."""
    @property
    def floating_base(self) -> bool: ...
    @property
    def total_mass(self) -> float:
        """Mass of the moving bodies, kg (the bodies com, Ag/hg and the energies count)."""
    @property
    def fixed_mass(self) -> float:
        """Mass of the links welded to the world, kg (in no dynamics quantity)."""
    @property
    def position_limits(self) -> Tuple[F64, F64]:
        """(lower, upper), each (nq,): URDF limits, ±inf when unlimited, ±1 for quaternions."""
    def neutral(self) -> F64:
        """Neutral configuration (nq,): zeros, identity quaternions [0, 0, 0, 1]."""
    def integrate(self, q: ArrayLike, qd: ArrayLike, dt: float = 1.0) -> F64:
        """q ⊕ qd·dt (nq,): moved along qd on each joint's manifold, quaternions kept unit."""
    def difference(self, q0: ArrayLike, q1: ArrayLike) -> F64:
        """q1 ⊖ q0 (nv,): the v with integrate(q0, v) = q1."""
    def chart_jacobian(self, q: ArrayLike) -> F64:
        """∂(q′ ⊖ q)/∂q′ at q′ = q (nv, nq): tangent derivatives times this are coordinate derivatives."""
    def random_configuration(self, seed: int = 0) -> F64:
        """Seeded random configuration (nq,) within position_limits, unit quaternions."""
    def mass_matrix(self, q: ArrayLike) -> Real:
        """M(q), (nv, nv), full symmetric (CRBA)."""
    def coriolis_matrix(self, q: ArrayLike, qd: ArrayLike) -> Real:
        """Christoffel C(q, qd), (nv, nv): C qd + g = h, Mdot = C + Cᵀ."""
    def coriolis(self, q: ArrayLike, qd: ArrayLike) -> Real:
        """Alias of coriolis_matrix."""
    def gravity_torques(self, q: ArrayLike) -> Real:
        """g(q) = ∂V/∂q, (nv,)."""
    def gravity_torque(self, q: ArrayLike) -> Real:
        """Alias of gravity_torques."""
    def nonlinear_effects(self, q: ArrayLike, qd: ArrayLike) -> Real:
        """h(q, qd) = C qd + g, (nv,)."""
    def nle(self, q: ArrayLike, qd: ArrayLike) -> Real:
        """Alias of nonlinear_effects."""
    def rnea(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> Real:
        """τ = M qdd + C qd + g, (nv,)."""
    def forward_dynamics(self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike) -> Real:
        """qdd = M⁻¹(τ − h), (nv,) (ABA). Raises SingularError."""
    def aba(self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike) -> Real:
        """Alias of forward_dynamics."""
    def kinetic_energy(self, q: ArrayLike, qd: ArrayLike) -> float:
        """½ qdᵀ M qd, J."""
    def potential_energy(self, q: ArrayLike) -> float:
        """−Σ mᵢ gᵀcᵢ, J."""
    def fk(self, q: ArrayLike, frame: str) -> F64:
        """World placement of a frame, 4×4 homogeneous transform."""
    def jacobian(self, q: ArrayLike, frame: str, convention: Convention = "world_aligned") -> F64:
        """(6, nv) Jacobian, rows [v; ω] ("world": body point at the world origin, world axes;
        "local": frame origin, frame axes; "world_aligned": frame origin, world axes);
        "planar": (3, nv) planar task Jacobian of a planar model."""
    def frame_velocity(self, q: ArrayLike, qd: ArrayLike, frame: str, convention: SpatialConvention = "world_aligned") -> F64:
        """Spatial velocity [v; ω] of a frame, (6,): J qd."""
    def frame_acceleration(
        self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, frame: str, convention: SpatialConvention = "world_aligned"
    ) -> F64:
        """Spatial acceleration of a frame, (6,), gravity not included: J qdd + J̇ qd."""
    def frame_classical_acceleration(
        self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, frame: str, convention: SpatialConvention = "world_aligned"
    ) -> F64:
        """Classical acceleration [p̈; α], (6,): of the frame origin ("local", "world_aligned") or of
        the body point at the world origin ("world"), gravity not included."""
    def frame_jacobian_time_variation(self, q: ArrayLike, qd: ArrayLike, frame: str, convention: SpatialConvention = "world_aligned") -> F64:
        """J̇(q, qd), (6, nv)."""
    def rnea_derivatives(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> Tuple[Real, Real]:
        """(∂τ/∂q, ∂τ/∂qd), each (nv, nv); ∂/∂q in the tangent space (q ⊕ δq)."""
    def rnea_vjp(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, tau_bar: ArrayLike) -> Tuple[Real, Real, Real]:
        """(tau_barᵀ ∂τ/∂q, tau_barᵀ ∂τ/∂qd, M tau_bar), each (nv,), in O(n); ∂/∂q in the tangent space."""
    def dtau_dq(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> Real: ...
    def dtau_dqd(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> Real: ...
    def gravity_derivatives(self, q: ArrayLike) -> Real:
        """∂g/∂q, (nv, nv), in the tangent space."""
    def aba_derivatives(self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike) -> Tuple[Real, Real, Real]:
        """(∂qdd/∂q, ∂qdd/∂qd, M⁻¹), each (nv, nv). Raises SingularError."""
    def dqdd_dq(self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike) -> Real: ...
    def dqdd_dqd(self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike) -> Real: ...
    def Minv(self, q: ArrayLike) -> Real:
        """M⁻¹(q), (nv, nv) (recursive, not by inverting M). Raises SingularError."""
    def com(self, q: ArrayLike) -> Real:
        """Centre of mass of the moving bodies, world frame, (3,)."""
    def J_com(self, q: ArrayLike) -> Real:
        """COM Jacobian (3, nv), world frame."""
    def Ag(self, q: ArrayLike) -> F64:
        """Centroidal momentum matrix (6, nv), [linear; angular about the COM], world axes."""
    def hg(self, q: ArrayLike, qd: ArrayLike) -> Real:
        """Centroidal momentum A_g qd, (6,)."""
    def torque_regressor(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> Real:
        """Y(q, qd, qdd), (nv, 10·(nb−1)): τ = Y @ dynamic_parameters()."""
    def kinetic_energy_regressor(self, q: ArrayLike, qd: ArrayLike) -> Real:
        """(10·(nb−1),): T = Y_T @ dynamic_parameters()."""
    def potential_energy_regressor(self, q: ArrayLike) -> Real:
        """(10·(nb−1),): V = Y_V @ dynamic_parameters()."""
    def constrained_forward_dynamics(
        self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike, contacts: Sequence[Contact],
        mu: float = 0.0, max_iter: int = 100, tolerance: float = 1e-10,
    ) -> Tuple[F64, F64]:
        """(qdd, lambda) of M qdd + h = tau + J_cᵀ λ, J_c qdd + γ = a*; λ stacked in the order of contacts.
        max_iter: 1 to 10000 (ConstraintError otherwise), as for every method taking it."""
    def impulse_dynamics(
        self, q: ArrayLike, qd_before: ArrayLike, contacts: Sequence[Contact], restitution: float = 0.0,
        mu: float = 0.0, max_iter: int = 100, tolerance: float = 1e-10,
    ) -> Tuple[F64, F64]:
        """(qd_after, impulse): M Δqd = J_cᵀ Λ, J_c qd⁺ = −e J_c qd⁻."""
    def constrained_dynamics_derivatives(
        self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike, contacts: Sequence[Contact],
        mu: float = 0.0, max_iter: int = 100, tolerance: float = 1e-10,
    ) -> Tuple[F64, F64, F64, F64, F64, F64]:
        """(dqdd_dq, dqdd_dqd, dqdd_dtau, dlambda_dq, dlambda_dqd, dlambda_dtau)."""
    def constraint_jacobian(self, q: ArrayLike, qd: ArrayLike, contacts: Sequence[Contact]) -> Tuple[F64, F64]:
        """(J_c (m, nv), gamma (m,)) in the contacts' references."""
    def contact_inverse_dynamics(
        self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, contacts: Sequence[Contact], dt: float,
        friction: Union[float, ArrayLike], compliance: Union[float, ArrayLike], ncp: bool = True,
        mu: float = 1e-6, max_iter: int = 1000, tolerance: float = 1e-12,
    ) -> Tuple[F64, F64]:
        """(tau, lambda): tau = RNEA − J_cᵀ λ with compliant frictional point contacts."""
    def dynamic_parameters(self) -> F64:
        """(10·(nb−1),): per moving body [m, m·c, Ixx, Ixy, Iyy, Ixz, Iyz, Izz] about its frame origin."""
    def with_dynamic_parameters(self, parameters: ArrayLike) -> "Model":
        """A new Model with these inertial parameters (layout of dynamic_parameters); ValueError on a wrong length, a non-finite number or a negative mass."""
    def rnea_second_derivatives(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> Tuple[F64, F64, F64, F64]:
        """(d2tau_dq2, d2tau_dqd2, d2tau_dqdqd, dM_dq), each (nv, nv, nv), [i, j, k] = ∂²τᵢ/∂qⱼ∂qₖ,
        ∂²τᵢ/∂qdⱼ∂qdₖ, ∂²τᵢ/∂qⱼ∂qdₖ, ∂Mᵢⱼ/∂qₖ; nv ≤ 128."""
    def torque_regressor_derivatives(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> Tuple[F64, F64, F64]:
        """(dY_dq, dY_dqd, dY_dqdd), each (nv, 10·(nb−1), nv): [i, c, k] = ∂Y[i, c]/∂x_k (tangent space), by dual numbers."""
    def kinematic_hessian(self, q: ArrayLike, frame: str, convention: SpatialConvention = "world_aligned") -> F64:
        """(6, nv, nv): [r, j, k] = ∂J[r, j]/∂qₖ (tangent space)."""
    # Batches: N states per call (q (N, nq); qd, qdd, tau (N, nv)), in SIMD lanes (AVX-512,
    # AVX2 or SSE2, detected at run time) on URDYN_THREADS threads (1 to 1024, read at import;
    # default all cores), with the GIL released, on copies of the inputs. `out=`
    # takes preallocated C-contiguous float64 arrays of the result's exact shape (a tuple for
    # several results) and returns them. Every input is checked first: ValueError naming the
    # lowest bad state and the field, nothing written. A singular M (SingularError, `row` the
    # lowest such state): every state before it written, nothing from it on. A result that
    # overflows: FloatingPointError naming the lowest such state, every result written.
    def rnea_batch(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, *, out: Optional[F64] = None) -> F64:
        """(N, nv) torques τ = RNEA(q, qd, qdd) of N states."""
    def nonlinear_effects_batch(self, q: ArrayLike, qd: ArrayLike, *, out: Optional[F64] = None) -> F64:
        """(N, nv) nonlinear effects h(q, qd)."""
    def gravity_torques_batch(self, q: ArrayLike, *, out: Optional[F64] = None) -> F64:
        """(N, nv) generalized gravity g(q)."""
    def mass_matrix_batch(self, q: ArrayLike, *, out: Optional[F64] = None) -> F64:
        """(N, nv, nv) mass matrices."""
    def forward_dynamics_batch(self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike, *, out: Optional[F64] = None) -> F64:
        """(N, nv) accelerations qdd = FD(q, qd, tau). Raises SingularError (lowest row)."""
    def aba_batch(self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike, *, out: Optional[F64] = None) -> F64:
        """Alias of forward_dynamics_batch."""
    def rnea_derivatives_batch(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, *, out: Optional[Tuple[F64, F64]] = None) -> Tuple[F64, F64]:
        """(dtau_dq, dtau_dqd), each (N, nv, nv)."""
    def rnea_vjp_batch(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, tau_bar: ArrayLike, *, out: Optional[Tuple[F64, F64, F64]] = None) -> Tuple[F64, F64, F64]:
        """(tau_barᵀ dtau_dq, tau_barᵀ dtau_dqd, M tau_bar), each (N, nv), in O(n) per state."""
    def aba_derivatives_batch(self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike, *, out: Optional[Tuple[F64, F64, F64]] = None) -> Tuple[F64, F64, F64]:
        """(dqdd_dq, dqdd_dqd, Minv), each (N, nv, nv). Raises SingularError (lowest row)."""
    def minv_batch(self, q: ArrayLike, *, out: Optional[F64] = None) -> F64:
        """(N, nv, nv) inverse mass matrices. Raises SingularError (lowest row)."""
    def fk_batch(self, q: ArrayLike, frame: str, *, out: Optional[F64] = None) -> F64:
        """(N, 4, 4) world placements of a frame."""
    def jacobian_batch(self, q: ArrayLike, frame: str, convention: SpatialConvention = "world_aligned", *, out: Optional[F64] = None) -> F64:
        """(N, 6, nv) Jacobians of a frame ("world", "local", "world_aligned")."""

def derive(model: Model, symbolic: bool = False) -> ClosedForm:
    """Closed form of a planar model from its Lagrangian. Raises ValueError if not planar."""

def compare(model: Model, states: int = 20, seed: int = 1, tolerance: float = 1e-12, symbolic: bool = False) -> Comparison:
    """Closed form vs recursive algorithms at seeded random states."""
