"""python-control systems as fuzzyslide plants: :func:`plant_from_iosys`, and :func:`discretize` for the loop.

:func:`plant_from_iosys` wraps a continuous python-control system as the plant callback
``f(t, x, u, params)`` of :func:`fuzzyslide.simulate.simulate` (:class:`IOSystemPlant`);
:func:`discretize` samples a continuous plant with its input held, so that
``control.interconnect`` accepts it next to the discrete controller of
:func:`~fuzzyslide.control_interop.to_nlsys`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._typing import ArrayLike, FloatArray
from ..errors import ParameterError
from .support import _control, _real_dt, _same_timebase

__all__ = ["IOSystemPlant", "discretize", "plant_from_iosys"]


class IOSystemPlant:
    """A continuous python-control system as the plant callback of :func:`fuzzyslide.simulate.simulate`.

    Built by :func:`plant_from_iosys`.  Calling it is the system's right-hand side
    ``dx/dt = f(t, x, u, params)``; :meth:`output` is its output function.  A linear
    system is evaluated with its matrices, vectorized over leading batch axes of ``x``
    and ``u`` like any fuzzyslide plant; a nonlinear one through its ``dynamics`` and
    ``output`` methods, one batch row at a time.

    Parameters
    ----------
    system
        A continuous-time ``control.StateSpace`` or ``control.NonlinearIOSystem``.

    Attributes
    ----------
    system
        The python-control system.
    state_labels, input_labels, output_labels : list of str
        Its signal names, in order (``x0`` of the simulation follows ``state_labels``).

    Examples
    --------
    >>> import control
    >>> plant = IOSystemPlant(control.ss([[-1.0]], [[2.0]], [[3.0]], [[0.0]]))
    >>> plant(0.0, np.array([1.0]), np.array(0.5), None).tolist()  # -1 + 2 (0.5)
    [0.0]
    """

    def __init__(self, system: Any) -> None:
        control = _control()
        self.system = system
        self._linear = isinstance(system, control.StateSpace)
        self.state_labels: list[str] = list(system.state_labels)
        self.input_labels: list[str] = list(system.input_labels)
        self.output_labels: list[str] = list(system.output_labels)
        if self._linear:
            self._a, self._b = np.asarray(system.A, dtype=np.float64), np.asarray(system.B, dtype=np.float64)
            self._c, self._d = np.asarray(system.C, dtype=np.float64), np.asarray(system.D, dtype=np.float64)

    def _input(self, x: FloatArray, u: ArrayLike | None) -> FloatArray:
        """``u`` as shape x.shape[:-1] + (m,) (a single input may come without its axis)."""
        m = len(self.input_labels)
        if u is None:
            return np.zeros((*x.shape[:-1], m))
        v = np.asarray(u, dtype=np.float64)
        if m == 1 and v.shape == x.shape[:-1]:
            v = v[..., None]
        if v.shape[-1:] != (m,):
            raise ParameterError(
                f"{type(self).__name__}: expected an input of shape (..., {m}) (or (...,) for one input), "
                f"but got shape {v.shape}"
            )
        return np.broadcast_to(v, (*x.shape[:-1], m))

    def __call__(self, t: float, x: FloatArray, u: FloatArray, params: Any = None) -> FloatArray:
        """``dx/dt`` at ``(t, x, u)``; ``params`` (None: the system's own) as python-control merges them.

        Parameters
        ----------
        t
            Time (s).
        x : ndarray, shape (..., n)
            State(s).
        u : array_like, shape (..., m), or (...,) for one input
            Input(s).
        params : dict, optional
            Parameters of a nonlinear system (ignored by a linear one).

        Returns
        -------
        ndarray, shape (..., n)

        Examples
        --------
        >>> import control
        >>> plant = plant_from_iosys(control.ss([[-1.0]], [[2.0]], [[3.0]], [[0.0]]))
        >>> plant(0.0, np.array([[1.0], [2.0]]), np.array([0.5, 0.0]), None).tolist()  # two at once
        [[0.0], [-2.0]]
        """
        x = np.asarray(x, dtype=np.float64)
        v = self._input(x, u)
        if self._linear:
            result: FloatArray = x @ self._a.T + v @ self._b.T
            return result
        if x.ndim == 1:
            return np.asarray(self.system.dynamics(t, x, v, params), dtype=np.float64)
        out = np.empty(x.shape)
        for index in np.ndindex(x.shape[:-1]):
            out[index] = self.system.dynamics(t, x[index], v[index], params)
        return out

    def output(self, t: float, x: ArrayLike, u: ArrayLike | None = None, params: Any = None) -> FloatArray:
        """The system's output ``y = h(t, x, u)``.

        Parameters
        ----------
        t
            Time (s).
        x : array_like, shape (..., n)
            State(s).
        u : array_like, shape (..., m), or (...,) for one input, optional
            Input(s); None: zero (enough for a plant without feedthrough).
        params : dict, optional
            Parameters of a nonlinear system (ignored by a linear one).

        Returns
        -------
        ndarray, shape (..., p)

        Examples
        --------
        >>> import control
        >>> plant = plant_from_iosys(control.ss([[-1.0]], [[2.0]], [[3.0]], [[0.0]]))
        >>> plant.output(0.0, [1.0]).tolist()
        [3.0]
        """
        states = np.asarray(x, dtype=np.float64)
        v = self._input(states, u)
        if self._linear:
            result: FloatArray = states @ self._c.T + v @ self._d.T
            return result
        if states.ndim == 1:
            return np.asarray(self.system.output(t, states, v, params), dtype=np.float64).reshape(-1)
        out = np.empty((*states.shape[:-1], len(self.output_labels)))
        for index in np.ndindex(states.shape[:-1]):
            out[index] = np.asarray(self.system.output(t, states[index], v[index], params)).reshape(-1)
        return out


def plant_from_iosys(system: Any) -> IOSystemPlant:
    """A continuous python-control system as a plant callback ``f(t, x, u, params)`` for ``simulate``.

    Parameters
    ----------
    system
        A continuous-time ``control.StateSpace``, ``control.TransferFunction`` (converted
        with ``control.ss``: its states are that realization's) or
        ``control.NonlinearIOSystem`` (an interconnection of continuous systems too).

    Returns
    -------
    IOSystemPlant
        Callable as the plant of :func:`fuzzyslide.simulate.simulate`; its ``output``
        method gives the system's outputs from a state.

    Raises
    ------
    ParameterError
        If ``system`` is not one of these, or is discrete-time (``simulate`` integrates
        continuous plants between samples).
    ImportError
        If python-control (>= 0.10) is not installed.

    Examples
    --------
    A first-order lag ``1 / (s + 1)`` driven by ``u = 1``:

    >>> import control, math
    >>> from fuzzyslide.simulate import simulate
    >>> plant = plant_from_iosys(control.tf([1.0], [1.0, 1.0]))
    >>> result = simulate(plant, [0.0], lambda t, x: 1.0, duration=1.0, sample_time=0.1)
    >>> round(float(plant.output(1.0, result.x[-1])[0]), 9), round(1 - math.exp(-1.0), 9)
    (0.632120559, 0.632120559)
    """
    control = _control()
    owner = "plant_from_iosys"
    if isinstance(system, control.TransferFunction):
        system = control.ss(system)
    if not isinstance(system, control.StateSpace | control.NonlinearIOSystem):
        raise ParameterError(
            f"{owner}: expected a control.StateSpace, TransferFunction or NonlinearIOSystem, but got "
            f"{type(system).__name__}"
        )
    if not control.isctime(system, strict=True):
        raise ParameterError(
            f"{owner}: expected a continuous-time system (dt=0), but got dt={system.dt!r}: fuzzyslide.simulate "
            "integrates the plant between samples"
        )
    return IOSystemPlant(system)


def discretize(
    system: Any,
    dt: float,
    *,
    method: str = "DOP853",
    rtol: float = 1e-12,
    atol: float = 1e-14,
    name: str | None = None,
) -> Any:
    """A continuous plant sampled with its input held over each sample (zero-order hold).

    A linear system is sampled exactly, ``control.c2d(system, dt, "zoh")`` (the matrix
    exponential).  A nonlinear one becomes a discrete-time ``control.NonlinearIOSystem``
    whose update integrates the continuous system over one sample with the input held,
    by python-control's own ``input_output_response`` with ``scipy.integrate.solve_ivp``'s
    ``method`` to ``rtol``/``atol``; its output function is the continuous system's (so a
    feedthrough acts at the sample).  Either can then be interconnected with the
    discrete controller of :func:`to_nlsys`, which ``control.interconnect`` refuses to
    do with a continuous plant.

    Parameters
    ----------
    system
        A continuous-time ``StateSpace``, ``TransferFunction`` or ``NonlinearIOSystem``;
        a discrete-time one of sample time ``dt`` is returned as it is.
    dt
        The sample time (s): finite and > 0.
    method
        The ``solve_ivp`` method for a nonlinear system (default ``"DOP853"``, an
        8th-order Runge-Kutta, the most accurate per evaluation for smooth plants).
    rtol, atol
        Its tolerances (defaults 1e-12 and 1e-14: a sampled trajectory within about
        1e-12 of the exact one for a well-scaled smooth plant, which is what makes the
        1e-9 agreement with :func:`fuzzyslide.simulate.simulate` possible).
    name
        The sampled system's name; None: the system's name followed by ``$sampled``, as
        python-control names it.

    Returns
    -------
    control.StateSpace, control.TransferFunction or control.NonlinearIOSystem
        Discrete time, sample time ``dt``, the same signal names.

    Raises
    ------
    ParameterError
        If ``system`` is not one of these, ``dt`` is not > 0, or ``system`` is discrete
        with another sample time.
    ImportError
        If python-control (>= 0.10) is not installed.

    Examples
    --------
    ``dx/dt = -x + u`` sampled at 0.1 s: ``x[k+1] = e^-0.1 x[k] + (1 - e^-0.1) u[k]``, exactly
    for the linear system, to 1e-12 through the nonlinear path:

    >>> import control, math
    >>> linear = discretize(control.ss(-1.0, 1.0, 1.0, 0.0), 0.1)
    >>> round(float(linear.A[0, 0]), 12), round(math.exp(-0.1), 12)
    (0.904837418036, 0.904837418036)
    >>> nonlinear = discretize(control.nlsys(lambda t, x, u, p: -x + u, None, inputs=1, states=1), 0.1)
    >>> round(float(nonlinear.dynamics(0.0, [1.0], [0.0])[0]), 12)
    0.904837418036
    """
    control = _control()
    owner = "discretize"
    sample_time = _real_dt(dt, owner)
    if isinstance(system, control.TransferFunction | control.StateSpace):
        if control.isdtime(system, strict=True):
            return _same_timebase(system, sample_time, owner)
        kwargs = {} if name is None else {"name": name}
        return control.c2d(system, sample_time, "zoh", **kwargs)
    if not isinstance(system, control.NonlinearIOSystem):
        raise ParameterError(
            f"{owner}: expected a control.StateSpace, TransferFunction or NonlinearIOSystem, but got "
            f"{type(system).__name__}"
        )
    if control.isdtime(system, strict=True):
        return _same_timebase(system, sample_time, owner)
    if not control.isctime(system, strict=True):
        raise ParameterError(f"{owner}: expected a continuous-time system (dt=0), but got dt={system.dt!r}")
    continuous = system

    def update(t: float, x: FloatArray, u: FloatArray, params: Any) -> FloatArray:
        held = np.asarray(u, dtype=np.float64).reshape(-1, 1)
        response = control.input_output_response(
            continuous,
            [t, t + sample_time],
            np.hstack([held, held]),
            initial_state=np.asarray(x, dtype=np.float64),
            params=params,
            solve_ivp_method=method,
            solve_ivp_kwargs={"rtol": rtol, "atol": atol},
        )
        end: FloatArray = np.asarray(response.states, dtype=np.float64).reshape(len(x), -1)[:, -1]
        return end

    def output(t: float, x: FloatArray, u: FloatArray, params: Any) -> FloatArray:
        return np.asarray(continuous.output(t, x, u, params), dtype=np.float64).reshape(-1)

    return control.nlsys(
        update,
        output,
        inputs=list(system.input_labels),
        outputs=list(system.output_labels),
        states=list(system.state_labels),
        dt=sample_time,
        name=f"{system.name}$sampled" if name is None else name,
        params=dict(system.params),
    )


