"""Line, Arc and Path against closed forms, numeric integration, finite differences and SciPy."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.spatial.transform import Rotation, Slerp

import timejerk
from timejerk import Arc, Line, Path

SEED = 7


def unit(v):
    return v / np.linalg.norm(v)


def circumcircle(a, b, c):
    """Centre (barycentric closed form), radius (abc / 4 area) and unit normal of a triangle."""
    la, lb, lc = np.linalg.norm(b - c), np.linalg.norm(c - a), np.linalg.norm(a - b)
    wa = la**2 * (lb**2 + lc**2 - la**2)
    wb = lb**2 * (lc**2 + la**2 - lb**2)
    wc = lc**2 * (la**2 + lb**2 - lc**2)
    center = (wa * a + wb * b + wc * c) / (wa + wb + wc)
    radius = la * lb * lc / math.sqrt((la + lb + lc) * (-la + lb + lc) * (la - lb + lc)
                                      * (la + lb - lc))
    return center, radius, unit(np.cross(b - a, c - a))


def random_triangles(n, seed=SEED):
    """Three points in a 1 m cube, none of the angles below 5 deg (well conditioned)."""
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        p = rng.uniform(-0.5, 0.5, (3, 3))
        sines = [np.linalg.norm(np.cross(unit(p[(i + 1) % 3] - p[i]), unit(p[(i + 2) % 3] - p[i])))
                 for i in range(3)]
        if min(sines) > math.sin(math.radians(5)):
            out.append(p)
    return out


def rotation_angle(q0, q1):
    return (Rotation.from_quat(q0).inv() * Rotation.from_quat(q1)).magnitude()


def polyline_length(curve, length, n):
    p = curve.position(np.linspace(0.0, length, n + 1))
    return np.sum(np.linalg.norm(np.diff(p, axis=0), axis=1))


def richardson_length(curve, length, n=4000):
    """Chord sums converge as O(h^2): (4 L(h/2) - L(h)) / 3 is accurate to O(h^4)."""
    return (4.0 * polyline_length(curve, length, 2 * n) - polyline_length(curve, length, n)) / 3.0


# ---- arcs through three points ----

def test_arc_through_three_random_points_is_their_circumcircle():
    for p0, via, p1 in random_triangles(1000):
        arc = Arc(p0, via, p1)
        center, radius, normal = circumcircle(p0, via, p1)
        np.testing.assert_allclose(arc.center, center, rtol=0, atol=1e-12)
        assert arc.radius == pytest.approx(radius, rel=1e-12)
        assert abs(abs(arc.axis @ normal) - 1.0) < 1e-12  # the plane of the three points
        # It passes through all three, starting at p0 and ending at p1 exactly.
        np.testing.assert_array_equal(arc.position(0.0), p0)
        np.testing.assert_array_equal(arc.position(arc.length), p1)
        s = np.linspace(0.0, arc.length, 2001)
        gaps = np.linalg.norm(arc.position(s) - via, axis=1)
        k = int(np.argmin(gaps))
        # The nearest point: where (p(s) - via) is normal to the curve (sign change of the
        # projection on a finite-difference direction), solved to machine precision.
        def normal_component(x):
            return (arc.position(x) - via) @ (arc.position(x + 1e-7) - arc.position(x - 1e-7))

        s_via = brentq(normal_component, s[k - 1], s[k + 1], xtol=1e-15)
        assert np.linalg.norm(arc.position(s_via) - via) < 1e-12
        assert 0.0 < s_via < arc.length
        # Every point is on the circle.
        points = arc.position(s)
        np.testing.assert_allclose(np.linalg.norm(points - center, axis=1), radius, atol=1e-12)
        np.testing.assert_allclose((points - center) @ normal, 0.0, atol=1e-12)


def test_arc_length_matches_numeric_integration_of_the_pose():
    for p0, via, p1 in random_triangles(60, seed=SEED + 1):
        path = Path([Arc(p0, via, p1)])
        assert richardson_length(path, path.length) == pytest.approx(path.length, rel=1e-11)
        # Arc-length parametrisation: |dp/ds| = 1 (central differences of the pose).
        s = np.linspace(1e-3, path.length - 1e-3, 101) * 1.0
        h = 1e-6
        step = path.pose(s + h)[:, :3, 3] - path.pose(s - h)[:, :3, 3]
        speed = np.linalg.norm(step, axis=1) / (2 * h)
        np.testing.assert_allclose(speed, 1.0, atol=1e-8)


def test_from_center_equals_the_three_point_arc():
    rng = np.random.default_rng(SEED + 2)
    for _ in range(200):
        axis = rng.normal(size=3) * rng.uniform(0.1, 3.0)
        angle = rng.uniform(0.05, 2 * math.pi - 0.05) * rng.choice([-1.0, 1.0])
        arc = Arc.from_center(rng.uniform(-1, 1, 3), axis, angle, rng.uniform(-1, 1, 3))
        again = Arc(arc.start, arc.via, arc.end)
        np.testing.assert_allclose(again.center, arc.center, atol=1e-9)
        np.testing.assert_allclose(again.axis, arc.axis, atol=1e-9)
        assert again.angle == pytest.approx(abs(angle), abs=1e-9)
        np.testing.assert_allclose(arc.axis, np.sign(angle) * unit(axis), atol=1e-15)
        # The end is start rotated by angle about the axis through the centre.
        rotated = Rotation.from_rotvec(angle * unit(axis)).apply(arc.start - arc.center)
        np.testing.assert_allclose(arc.end, arc.center + rotated, atol=1e-12)


@pytest.mark.parametrize("segment", [
    Line([0.1, -0.2, 0.3], [0.9, 0.4, -0.2]),
    Arc([1, 0, 0], [0, 1, 0.5], [-1, 0, 1]),
    Arc.from_center([0, 0, 0], [1, 1, 0], 5.5, [0, 0, 0.7]),
])
def test_tangent_is_the_derivative_of_position(segment):
    s = np.linspace(0.01, segment.length - 0.01, 77)
    h = 1e-6
    derivative = (segment.position(s + h) - segment.position(s - h)) / (2 * h)
    np.testing.assert_allclose(segment.tangent(s), derivative, atol=1e-8)
    np.testing.assert_allclose(np.linalg.norm(segment.tangent(s), axis=1), 1.0, atol=1e-14)


# ---- orientation ----

def test_slerp_hits_both_ends_and_matches_scipy():
    rng = np.random.default_rng(SEED + 3)
    for k in range(200):
        r0, r1 = Rotation.random(2, random_state=rng.integers(2**31))
        arc = Arc([0, 0, 0], [0.3, 0.2, 0.1], [0.5, 0.0, 0.4], r0.as_matrix(), r1.as_quat())
        assert rotation_angle(arc.orientation(0.0), r0.as_quat()) < 1e-14
        assert rotation_angle(arc.orientation(arc.length), r1.as_quat()) < 1e-14
        reference = Slerp([0.0, arc.length], Rotation.concatenate([r0, r1]))  # shortest arc
        s = np.linspace(0.0, arc.length, 23)
        ours = Rotation.from_quat(arc.orientation(s))
        assert np.max((ours.inv() * reference(s)).magnitude()) < 1e-12


def test_orientation_inputs_are_equivalent_and_normalised():
    r = Rotation.from_euler("xyz", [0.3, -1.1, 2.0])
    from_matrix = Line([0, 0, 0], [1, 0, 0], r.as_matrix())
    from_quaternion = Line([0, 0, 0], [1, 0, 0], 3.7 * r.as_quat())  # (x, y, z, w), any norm
    for line in (from_matrix, from_quaternion):
        assert np.linalg.norm(line.start_orientation) == pytest.approx(1.0, abs=1e-15)
        assert rotation_angle(line.start_orientation, r.as_quat()) < 1e-14
        np.testing.assert_array_equal(line.end_orientation, line.start_orientation)  # default
        np.testing.assert_allclose(Path([line]).pose(0.4)[:3, :3], r.as_matrix(), atol=1e-14)
    default = Line([0, 0, 0], [1, 0, 0])
    np.testing.assert_array_equal(default.start_orientation, [0, 0, 0, 1])


@pytest.mark.parametrize("orientation, message", [
    ([0, 0, 0, 0], "Line: start_orientation must be a quaternion with non-zero norm, got norm 0"),
    ([0, 0, math.nan, 1], r"Line: start_orientation must be a finite quaternion, got "
                          r"\(x, y, z, w\) = \(0, 0, nan, 1\)"),
    ([1, 0, 0], r"Line: start_orientation must be a \(3, 3\) rotation matrix or a \(4,\) "
                r"quaternion \(x, y, z, w\), got an array of shape \(3,\)"),
    (np.diag([1.0, 1.0, -1.0]), r"Line: start_orientation must be a rotation matrix "
                                r"\(orthonormal, det \+1\)"),
    (2 * np.eye(3), r"Line: start_orientation must be a rotation matrix"),
    ("identity", "Line: start_orientation must be an array of numbers, got 'identity'"),
])
def test_bad_orientations_raise_value_error(orientation, message):
    with pytest.raises(ValueError, match=f"^{message}"):
        Line([0, 0, 0], [1, 0, 0], orientation)


def test_end_orientation_is_named():
    with pytest.raises(ValueError, match="^Arc: end_orientation must be a quaternion with non-"):
        Arc([0, 0, 0], [1, 1, 0], [2, 0, 0], None, [0, 0, 0, 0])


# ---- segment validation ----

@pytest.mark.parametrize("make, message", [
    (lambda: Line([0, 0, 0], [0, 0, 0]),
     r"Line: end coincides with start \(0 m apart; at least 1e-09 m needed\)"),
    (lambda: Line([0, math.nan, 0], [1, 0, 0]), r"Line: start\[1\] must be finite, got nan"),
    (lambda: Line([0, 0, 0], [1, 0, math.inf]), r"Line: end\[2\] must be finite, got inf"),
    (lambda: Line([0, 0], [1, 0, 0]), "Line: start must have 3 entries, got 2"),
    (lambda: Arc([0, 0, 0], [1, 1, 1], [2, 2, 2]),
     r"Arc: via is collinear with start and end \(sine of the angle at via .* < 1e-09\); use a "
     r"Line"),
    (lambda: Arc([0, 0, 0], [0, 0, 0], [1, 0, 0]), r"Arc: via coincides with start \(0 m apart"),
    (lambda: Arc([0, 0, 0], [1, 0, 0], [1, 0, 0]), r"Arc: end coincides with via"),
    (lambda: Arc([0, 0, 0], [1, 1, 0], [0, 0, 0]), r"Arc: end coincides with start"),
    (lambda: Arc([0, 0, 0], [1, 1, math.nan], [2, 0, 0]), r"Arc: via\[2\] must be finite, got nan"),
    (lambda: Arc.from_center([0, 0, 0], [0, 0, 0], 1.0, [1, 0, 0]),
     "Arc: axis must be non-zero, got norm 0"),
    (lambda: Arc.from_center([0, 0, 0], [0, 0, 1], 2 * math.pi, [1, 0, 0]),
     r"Arc: angle must satisfy 0 < \|angle\| < 2 pi \[rad\], got 6.28"),
    (lambda: Arc.from_center([0, 0, 0], [0, 0, 1], math.nan, [1, 0, 0]),
     "Arc: angle must be finite, got nan"),
    (lambda: Arc.from_center([0, 0, 0], [0, 0, 1], 1.0, [0, 0, 3]),
     r"Arc: start lies on the axis \(0 m from it; at least 1e-09 m needed\)"),
])
def test_degenerate_segments_raise_value_error_naming_the_segment(make, message):
    with pytest.raises(ValueError, match=f"^{message}"):
        make()


# ---- paths ----

def random_path(rng, n_segments=6):
    """A tangent-continuous, non-planar chain of lines and arcs; the orientation varies along it."""
    p, t = np.zeros(3), unit(rng.normal(size=3))
    q = Rotation.random(random_state=rng.integers(2**31))
    segments = []
    for k in range(n_segments):
        q_end = q * Rotation.from_rotvec(rng.uniform(-0.5, 0.5, 3))
        if k % 2 == 0:
            segment = Line(p, p + rng.uniform(0.1, 0.5) * t, q.as_quat(), q_end.as_quat())
        else:
            n = unit(np.cross(t, rng.normal(size=3)))  # rotation axis normal to the tangent
            radius = rng.uniform(0.05, 0.4)
            center = p - radius * np.cross(t, n)  # so that n x (p - center) / radius = t
            segment = Arc.from_center(center, n, rng.uniform(0.3, 3.0), p, q.as_quat(),
                                      q_end.as_quat())
        segments.append(segment)
        p, t, q = segment.end, segment.tangent(segment.length), q_end
    return segments


def test_path_length_pose_and_vectorisation():
    rng = np.random.default_rng(SEED + 4)
    for _ in range(30):
        segments = random_path(rng)
        path = Path(segments)
        lengths = [x.length for x in segments]
        assert path.length == pytest.approx(math.fsum(lengths), rel=1e-15)
        np.testing.assert_allclose(path.segment_starts, np.cumsum([0.0] + lengths[:-1]), atol=1e-15)
        s = rng.uniform(0.0, path.length, 50)
        poses = path.pose(s)
        assert poses.shape == (50, 4, 4)
        for si, pose in zip(s, poses):
            np.testing.assert_array_equal(pose, path.pose(si))
            k = np.searchsorted(path.segment_starts, si, side="right") - 1
            local = si - path.segment_starts[k]
            np.testing.assert_allclose(pose[:3, 3], segments[k].position(local), atol=1e-14)
            expected = Rotation.from_quat(segments[k].orientation(local)).as_matrix()
            np.testing.assert_allclose(pose[:3, :3], expected, atol=1e-14)
            np.testing.assert_array_equal(pose[3], [0, 0, 0, 1])
        np.testing.assert_allclose(poses[:, :3, :3] @ poses[:, :3, :3].transpose(0, 2, 1),
                                   np.broadcast_to(np.eye(3), (50, 3, 3)), atol=1e-14)
        np.testing.assert_allclose(path.position(s), poses[:, :3, 3], atol=0)
        assert richardson_length(path, path.length) == pytest.approx(path.length, rel=1e-10)


def test_path_is_continuous_across_junctions():
    rng = np.random.default_rng(SEED + 5)
    path = Path(random_path(rng, 8))
    eps = 1e-7
    for s in path.segment_starts[1:]:
        before, after = path.pose(s - eps), path.pose(s + eps)
        assert np.linalg.norm(after[:3, 3] - before[:3, 3]) == pytest.approx(2 * eps, rel=1e-6)
        assert np.linalg.norm(path.tangent(s + eps) - path.tangent(s - eps)) < 1e-5
        assert Rotation.from_matrix(before[:3, :3].T @ after[:3, :3]).magnitude() < 1e-5
    # The tangent is the derivative of the position along the whole path.
    s = np.linspace(1e-3, path.length - 1e-3, 301)
    derivative = (path.position(s + 1e-6) - path.position(s - 1e-6)) / 2e-6
    interior = np.min(np.abs(s[:, None] - path.segment_starts[None, 1:]), axis=1) > 1e-5
    np.testing.assert_allclose(path.tangent(s)[interior], derivative[interior], atol=1e-8)


def test_query_shapes_and_range():
    path = Path([Line([0, 0, 0], [1, 0, 0]), Arc([1, 0, 0], [1.5, 0.5, 0], [1, 1, 0])])
    assert path.pose(0.5).shape == (4, 4)
    assert path.pose(np.zeros((2, 3))).shape == (2, 3, 4, 4)
    assert path.position([0.0, 1.0]).shape == (2, 3)
    assert path.tangent(1.2).shape == (3,)
    assert path.orientation([0.1]).shape == (1, 4)
    np.testing.assert_array_equal(path.pose(path.length + 5e-10), path.pose(path.length))
    np.testing.assert_array_equal(path.position(-5e-10), [0, 0, 0])
    length_text = r"\[0, 2.5707963267948966\] m \(the path length\)"
    with pytest.raises(ValueError, match=rf"^s must be in {length_text}, got 3$"):
        path.pose(3.0)
    with pytest.raises(ValueError, match=r"^s\[2\] must be in \[0, 2.57.*\] m .*, got -0.25$"):
        path.position([0.0, 1.0, -0.25])
    with pytest.raises(ValueError, match=r"^s must be in .* got nan$"):
        path.tangent(math.nan)
    with pytest.raises(ValueError, match="^s must be an array of numbers"):
        path.pose(None)
    # A segment clamps its own arc length.
    line = path.segments[0]
    np.testing.assert_array_equal(line.position(-1.0), [0, 0, 0])
    np.testing.assert_array_equal(line.position(9.0), [1, 0, 0])


def test_segments_and_repr():
    line = Line([0, 0, 0], [1, 0, 0])
    arc = Arc([1, 0, 0], [1.5, 0.5, 0], [1, 1, 0])
    path = Path(x for x in (line, arc))  # any iterable
    kinds = [type(x) for x in path.segments]
    assert kinds == [Line, Arc]
    np.testing.assert_array_equal(path.segments[1].via, arc.via)
    assert repr(path) == "<Path of 2 segments (Line, Arc), length 2.5708 m>"
    assert repr(line) == ("Line(start=[0, 0, 0], end=[1, 0, 0], start_orientation=[0, 0, 0, 1], "
                          "end_orientation=[0, 0, 0, 1])")
    again = eval(repr(arc), {"Arc": Arc})
    np.testing.assert_allclose(again.center, arc.center, atol=1e-6)


def corner_path(degrees):
    """Line, Line, Line with a turn of `degrees` between the 2nd and 3rd."""
    c = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return [Line([0, 0, 0], [1, 0, 0]), Line([1, 0, 0], [2, 0, 0]),
            Line([2, 0, 0], [2 + c[0], c[1], 0])]


@pytest.mark.parametrize("segments, message", [
    ([], r"segments must hold at least one Line or Arc, got none"),
    (corner_path(37.2), r"between segments 2 and 3: tangent turns 37.2 deg \(at most 1 deg "
                        r"allowed\); insert an arc"),
    (corner_path(1.05), r"between segments 2 and 3: tangent turns 1.05 deg"),
    (corner_path(180.0), r"between segments 2 and 3: tangent turns 180 deg"),
    ([Line([0, 0, 0], [1, 0, 0]), Line([1, 2e-9, 0], [2, 0, 0])],
     r"between segments 1 and 2: segment 2's start is 2e-09 m from the end of the previous "
     r"segment \(at most 1e-09 m allowed\)"),
    ([Line([0, 0, 0], [1, 0, 0]), Arc([1, 0, 0], [2, 1, 0], [1, 2, 0]),
      Line([1, 2, 0], [0, 2, 0], [0, 0, math.sin(0.01), math.cos(0.01)])],
     r"between segments 2 and 3: orientation jumps 0.02 rad \(1.15 deg; at most 1e-09 rad "
     r"allowed\); start the segment with the end orientation of the previous one"),
    ([Line([0, 0, 0], [1, 0, 0]), "arc"],
     r"segment 2 \(segments\[1\]\) must be a timejerk.Line or timejerk.Arc, got 'arc'"),
])
def test_continuity_errors_name_the_junction(segments, message):
    with pytest.raises(ValueError, match=f"^{message}"):
        Path(segments)


def test_continuity_tolerances_admit_rounding():
    q = Rotation.from_euler("z", 0.3).as_quat()
    turn = math.radians(0.99)
    Path([Line([0, 0, 0], [1, 0, 0], q),
          Line([1, 0.9e-9, 0], [1 + math.cos(turn), math.sin(turn), 0], -q)])  # -q == q
    with pytest.raises(ValueError, match="^segments must be an iterable"):
        Path(3)


def test_exported():
    for name in ("Line", "Arc", "Path"):
        assert name in timejerk.__all__
