"""The README's "Replanning while moving" figure: a running plan spliced onto a new joint path
at t = 1.6 s. Writes examples/results/fig_splice.png (run from the repository root)."""

import numpy as np

import timejerk as tj
from timejerk import plots

LIMITS = dict(vmax=1.0, amax=2.0, jmax=10.0)
path = np.array([[0.0, 0.0, 0.0], [0.4, -0.2, 0.3], [0.9, 0.1, 0.5], [1.2, 0.5, 0.4],
                 [1.0, 0.9, 0.1]])
running = tj.retime(path, **LIMITS, knots="waypoints")
at = 1.6
q = running.trajectory.spline.evaluate([at], 0)[0]
joined = tj.splice(running, at=at, path=q + np.array([[0.0, 0.0, 0.0], [-0.3, 0.4, 0.2],
                                                       [-0.8, 0.6, 0.1]]))
assert joined.within_limits
plots.save(plots.splice_figure(joined, joint=0), "examples/results/fig_splice.png")
print(f"spliced at {at} s: T = {joined.duration:.3f} s (running plan {running.total_time:.3f} s)")
