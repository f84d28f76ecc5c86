"""urdyn: URDF-driven rigid-body dynamics from numpy.

    import urdyn
    m = urdyn.Model.from_urdf("robot.urdf")          # floating_base=False, mimic="follow", gravity=None
    M = m.mass_matrix(q); tau = m.rnea(q, qd, qdd); qdd = m.forward_dynamics(q, qd, tau)
    TAU = m.rnea_batch(Q, QD, QDD)                   # (N, nv), in parallel

Joint order is the model's (``m.joint_names``); spatial vectors are [linear; angular]; SI
units. See ``help(urdyn.Model)`` for every method with its equation, frames and shapes.
A result that overflows raises FloatingPointError, never returns inf or nan.

Names are the Rust library's: ``gravity_torques``, ``coriolis_matrix``, ``nonlinear_effects``,
``forward_dynamics``; ``gravity_torque``, ``coriolis``, ``nle`` and ``aba`` are aliases (same
arguments, same result), kept for compatibility.
"""

from ._compile import CompiledModel, CompilerNotFoundError, UnsafeCacheError, compile
from ._urdyn import (
    ClosedForm,
    ConstraintError,
    Contact,
    Model,
    SingularError,
    UrdfError,
    compare,
    derive,
)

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
__version__ = "0.1.0"
