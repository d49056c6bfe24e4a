"""Borrowed array views: arrays a kernel passes down without atomic reference counting.

Why this exists
---------------
Every numba array carries a pointer to its NRT ``MemInfo`` (the reference-counted
owner of its buffer). Each time an array is passed to a compiled function that is not
inlined, numba increments the owner's count on entry and decrements it on exit, and
every increment and decrement is an atomic read-modify-write (``lock add`` /
``lock xadd`` on x86), which also acts as a full memory barrier. The integrator passes
``y``, ``p``, the workspace rows and the mode vector through ``advance_segment`` →
``event_step`` → ``rk4`` → ``rhs`` (and ``guards``, ``project``, ...) several times per
substep, so a PWM period of ~60 substeps did ~7,000 such barriers; they cost more than
half of the plant's time (benchmarks/bench_refcount.py, docs/batch_speed.md).

A *borrowed* view is the same array (same data pointer, shape and strides) with a NULL
MemInfo and a NULL parent. NRT skips reference counting for a NULL MemInfo (it is what
numba's own ``prange`` gufuncs pass to their loop bodies, which is why a ``prange``
batch was faster than the serial loop even on one thread). Nothing else changes: the
arithmetic, and therefore every result, is bit for bit the same.

Safety rule: a borrowed view does not keep its buffer alive. Borrow only arrays whose
owner outlives every use of the view: in practice, the arguments of the function that
borrows them (the caller holds them for the whole call), never a local allocated in
the same function, and never store or return a view.
"""

from numba import types
from numba.core import cgutils
from numba.core.extending import intrinsic


@intrinsic
def borrowed(typingctx, arr):
    """A view of the array ``arr`` without an owner: numba does no reference counting on it.

    Args:
        arr: a numba array (any dtype, dimension and layout).

    Returns:
        An array of the same type sharing ``arr``'s data, with a NULL MemInfo and parent.
    """
    if not isinstance(arr, types.Array):
        return None

    def codegen(context, builder, signature, args):
        src = context.make_array(arr)(context, builder, value=args[0])
        view = context.make_array(arr)(context, builder)
        for field in ("nitems", "itemsize", "data", "shape", "strides"):
            setattr(view, field, getattr(src, field))
        view.meminfo = cgutils.get_null_value(view.meminfo.type)
        view.parent = cgutils.get_null_value(view.parent.type)
        return view._getvalue()

    return arr(arr), codegen
