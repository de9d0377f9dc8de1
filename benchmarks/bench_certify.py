"""Benchmark of the certified-range kernel on the controller's pieces: the core's
``_core.certified_max_abs`` / ``certified_range`` against the NumPy branch and bound the
controller certificate used before (tests/python/bernstein_reference.py, rtol 1e-9 as it ran),
on identical pieces, timed side by side in one run (ratio = NumPy / core; > 1: the core is
faster). The pieces are those of ``certify_controller``: the executed quintic (and cubic, linear)
of Task.paper()'s uniform trajectory with its waypoints as knots (100 intervals x 6 joints),
differentiated to q', q'', q''' (per-interval maxima) and its position range per joint; and the
whole ``certify_controller`` call. diff/peak: the largest difference of the two upper bounds
over the largest bound (tolerance 1e-6 in the kernel, 1e-9 in the reference; the bare
difference where every bound is 0, as for the linear pieces' q'' and q''').
"""

import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests" / "python"))
import bernstein_reference as bz  # noqa: E402  (the NumPy reference lives with the tests)
from timing import best_time  # noqa: E402

import timejerk as tj  # noqa: E402
from timejerk import _core  # noqa: E402
from timejerk.certify import controller as ctl  # noqa: E402


def pieces(trajectory, mode):
    knots = ctl.knots_at(trajectory, ctl.default_times(trajectory))
    h, pos = ctl.executed_bernstein(knots, mode)
    out, b = [], pos
    for _ in range(3):
        b = (ctl.bernstein_derivative(b, h[:, None]) if b.shape[-1] > 1
             else np.zeros(b.shape[:2] + (1,)))
        out.append(np.ascontiguousarray(b.reshape(-1, b.shape[-1])))
    return out, np.ascontiguousarray(pos.reshape(-1, pos.shape[-1])), pos.shape[1]


def main() -> None:
    trajectory = tj.optimize(tj.Task.paper(), "uniform").trajectory
    print("certified bounds of the controller's pieces: NumPy reference vs the core's kernel")
    print(f"  {'pieces':28s} {'count':>6s} {'NumPy [us]':>11s} {'core [us]':>10s} {'ratio':>7s}"
          f" {'diff/peak':>13s}")
    for mode in ctl.Interpolation:
        derivatives, pos, n = pieces(trajectory, mode)
        for name, b in zip(("q'", "q''", "q'''"), derivatives):
            groups = np.arange(len(b))
            ref = lambda b=b, g=groups: bz.max_abs(b, g, len(b), 1e-9)  # noqa: E731
            core = lambda b=b: _core.certified_max_abs(b)  # noqa: E731
            t_ref, t_core = best_time(ref, repeat=5), best_time(core, repeat=5)
            up_ref, up_core = ref()[0], np.asarray(core()[0])
            peak = np.max(np.abs(up_ref))  # 0 for the linear pieces' q'', q''': absolute
            diff = np.max(np.abs(up_core - up_ref)) / (peak if peak > 0 else 1.0)
            print(f"  {mode.name + ' max |' + name + '| per interval':28s} {len(b):6d} "
                  f"{t_ref * 1e6:11.1f} {t_core * 1e6:10.1f} {t_ref / t_core:7.1f} {diff:13.2e}")
        groups = np.tile(np.arange(n), len(pos) // n)
        ref = lambda: bz.value_range(pos, groups, n, 1e-9)  # noqa: E731
        core = lambda: _core.certified_range(pos, groups, n)  # noqa: E731
        t_ref, t_core = best_time(ref, repeat=5), best_time(core, repeat=5)
        lo_ref, hi_ref = ref()
        lo, hi = (np.asarray(v) for v in core())
        diff = max(np.abs(lo - lo_ref).max(), np.abs(hi - hi_ref).max()) / (hi_ref - lo_ref).max()
        print(f"  {mode.name + ' position range':28s} {len(pos):6d} {t_ref * 1e6:11.1f} "
              f"{t_core * 1e6:10.1f} {t_ref / t_core:7.1f} {diff:13.2e}")
    t = best_time(lambda: ctl.certify_controller(trajectory), repeat=5)
    print(f"  certify_controller(quintic, waypoint knots): {t * 1e3:.2f} ms per call")


if __name__ == "__main__":
    main()
