"""Meshes of the SWIFT 3-D view, built with trimesh (no viser here).

Axes are the road's (ISO 8855 / the manual's): x forward along the road, y to the left,
z up. The wheel meshes are in the wheel's own frame: origin at the wheel centre, spin
axis along y. All lengths are SI (metres).

Every part is a ``trimesh.Trimesh`` with one colour in ``mesh.visual.face_colors``;
the scene hands vertices, faces and that colour to viser's ``add_mesh_simple``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import trimesh

Color = tuple[int, int, int]

# Colours chosen to read on viser's light background under software WebGL.
CARCASS: Color = (38, 38, 42)
TREAD: Color = (70, 70, 76)
SIDEWALL_MARK: Color = (245, 200, 40)
RIM: Color = (196, 200, 206)
HUB: Color = (120, 124, 130)
ROAD: Color = (150, 150, 146)
ROAD_SIDE: Color = (105, 105, 100)
ROAD_RAISED: Color = (225, 160, 40)  # above the stretch's base height: cleats, planks
ROAD_SUNK: Color = (95, 120, 160)  # below it: potholes, down-steps


@dataclass(frozen=True)
class TyreDimensions:
    """The [DIMENSION] section, in metres, with the fall-backs a drawing needs."""

    unloaded_radius: float  # R0, UNLOADED_RADIUS
    width: float  # WIDTH (section width)
    aspect_ratio: float  # ASPECT_RATIO: section height / width
    rim_radius: float  # RIM_RADIUS
    rim_width: float  # RIM_WIDTH; 0 in many files

    @classmethod
    def from_params(cls, params: Mapping[str, float]) -> TyreDimensions:
        """From a tyre's flat SI parameter mapping (``Tyre.params``)."""
        r0 = float(params.get("UNLOADED_RADIUS") or 0.3)
        width = float(params.get("WIDTH") or 0.65 * r0)
        rim = float(params.get("RIM_RADIUS") or 0.0)
        aspect = float(params.get("ASPECT_RATIO") or 0.0)
        # Files often leave one of the two out: each follows from the other through
        # R0 = RIM_RADIUS + WIDTH·ASPECT_RATIO.
        if not 0.0 < rim < r0:
            aspect = aspect if 0.0 < aspect < 1.5 else 0.55
            rim = max(r0 - width * aspect, 0.3 * r0)
        if not 0.0 < aspect < 1.5:
            aspect = (r0 - rim) / width
        rim_width = float(params.get("RIM_WIDTH") or 0.0)
        if not 0.0 < rim_width <= width:
            rim_width = 0.75 * width  # a typical rim is about 3/4 of the section width
        return cls(r0, width, aspect, rim, rim_width)

    @property
    def section_height(self) -> float:
        return self.unloaded_radius - self.rim_radius

    @property
    def tread_depth(self) -> float:
        """Depth of the drawn tread blocks (drawing only; ~8 mm on a car tyre)."""
        return min(0.008, 0.07 * self.section_height)

    @property
    def ring_radius(self) -> float:
        """Radius at which the rigid ring (the belt) is drawn: under the tread."""
        return self.unloaded_radius - 0.3 * self.section_height


def _colors(mesh: trimesh.Trimesh) -> trimesh.visual.ColorVisuals:
    """The colour visuals of a mesh built here (a Trimesh without texture has them)."""
    visual = mesh.visual
    if not isinstance(visual, trimesh.visual.ColorVisuals):
        raise TypeError(f"a part's mesh has {type(visual).__name__}, not colour visuals")
    return visual


def _colored(vertices: np.ndarray, faces: np.ndarray, color: Color) -> trimesh.Trimesh:
    mesh = trimesh.Trimesh(vertices=vertices, faces=faces, process=False)
    _colors(mesh).face_colors = np.array([*color, 255], dtype=np.uint8)
    return mesh


def mesh_color(mesh: trimesh.Trimesh) -> Color:
    """The single colour a part was built with."""
    r, g, b = (int(c) for c in _colors(mesh).face_colors[0][:3])
    return (r, g, b)


def _grid_faces(n_rows: int, n_cols: int, *, wrap_cols: bool) -> np.ndarray:
    """Two triangles per quad of a (rows × cols) vertex grid, row-major."""
    i, j = np.meshgrid(np.arange(n_rows - 1), np.arange(n_cols if wrap_cols else n_cols - 1),
                       indexing="ij")
    j1 = (j + 1) % n_cols
    a, b = i * n_cols + j, i * n_cols + j1
    c, d = (i + 1) * n_cols + j1, (i + 1) * n_cols + j
    return np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3),
                           np.stack([a, c, d], -1).reshape(-1, 3)])


def section_profile(dims: TyreDimensions, n: int = 28) -> np.ndarray:
    """The tyre's cross-section from bead to bead as (radius, y) points.

    A superellipse (exponent 3.5: a boxy car-tyre section) between the rim and the
    tread base, widest (±WIDTH/2) at mid-height; beads sit on the rim flange.
    """
    half_w = dims.width / 2
    r_low = dims.rim_radius
    r_top = dims.unloaded_radius - dims.tread_depth
    r_c, half_h = (r_low + r_top) / 2, (r_top - r_low) / 2
    # φ = 0 and π are the widest points; the section runs from below one to below the
    # other, ending 85 % of the way down toward the rim (the beads), over the tread.
    bead = np.arcsin(0.85)
    phi = np.union1d(np.linspace(-bead, np.pi + bead, n), [0.0, np.pi])
    e = 2 / 3.5
    cos, sin = np.cos(phi), np.sin(phi)
    y = half_w * np.sign(cos) * np.abs(cos) ** e
    r = r_c + half_h * np.sign(sin) * np.abs(sin) ** e
    # Pull the beads onto the rim flange so tyre and rim meet without a gap.
    y = np.where(r < r_c, np.clip(y, -dims.rim_width / 2 - 0.01, dims.rim_width / 2 + 0.01), y)
    return np.stack([r, -y], axis=1)  # phi runs from the -y side to the +y side


def revolve(profile: np.ndarray, n_theta: int) -> tuple[np.ndarray, np.ndarray]:
    """Revolve (radius, y) points about the y axis: vertices (x, y, z) and faces."""
    theta = np.linspace(0, 2 * np.pi, n_theta, endpoint=False)
    r, y = profile[:, 0, None], profile[:, 1, None]
    vertices = np.stack(np.broadcast_arrays(r * np.cos(theta), y, r * np.sin(theta)), -1)
    # Outward normals for a profile running from −y over the top to +y.
    faces = _grid_faces(len(profile), n_theta, wrap_cols=True)[:, ::-1]
    return vertices.reshape(-1, 3), faces


def _curved_blocks(theta0: np.ndarray, dtheta: float, r_in: float, r_out: float,
                   y0: np.ndarray, y1: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """N blocks bounded by two angles, two radii and two y values (one box each)."""
    th = np.stack([theta0, theta0 + dtheta], -1)  # (N, 2)
    # Corner k = (ia, ir, iy) over angle, radius, y; 8 corners per block.
    ia, ir, iy = np.meshgrid([0, 1], [0, 1], [0, 1], indexing="ij")
    ia, ir, iy = ia.ravel(), ir.ravel(), iy.ravel()
    ang = th[:, ia]
    rad = np.array([r_in, r_out])[ir][None, :]
    yy = np.stack([y0, y1], -1)[:, iy]
    vertices = np.stack([rad * np.cos(ang), yy, rad * np.sin(ang)], -1).reshape(-1, 3)
    # Corner index = 4·ia + 2·ir + iy; the six faces of the box as triangles.
    box = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5],  # angle 0 / angle 1
                    [0, 4, 5], [0, 5, 1], [2, 3, 7], [2, 7, 6],  # inner / outer
                    [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])  # y0 / y1
    faces = (box[None] + 8 * np.arange(len(theta0))[:, None, None]).reshape(-1, 3)
    return vertices, faces


def tyre_parts(dims: TyreDimensions, *, n_theta: int = 120,
               n_blocks: int = 40) -> dict[str, trimesh.Trimesh]:
    """The tyre (the belt body): carcass, tread blocks and sidewall marks.

    The tread blocks (two staggered rows) and three coloured marks on each sidewall
    make the belt's rotation visible from any side.
    """
    vertices, faces = revolve(section_profile(dims), n_theta)
    carcass = _colored(vertices, faces, CARCASS)

    pitch = 2 * np.pi / n_blocks
    r_base = dims.unloaded_radius - dims.tread_depth - 0.002  # sunk into the carcass
    half_tread = 0.42 * dims.width
    groove = 0.03 * dims.width
    theta = np.arange(n_blocks) * pitch
    rows = []
    for sign, stagger in ((-1.0, 0.0), (1.0, 0.5)):
        y_in, y_out = sign * groove, sign * half_tread
        rows.append(_curved_blocks(theta + stagger * pitch, 0.62 * pitch, r_base,
                                   dims.unloaded_radius, np.full(n_blocks, min(y_in, y_out)),
                                   np.full(n_blocks, max(y_in, y_out))))
    tread = _colored(*_concat(rows), TREAD)

    # Three radial marks on each sidewall, just proud of its widest point.
    marks_theta = np.arange(3) * 2 * np.pi / 3 - 0.04
    r_c = (dims.rim_radius + dims.unloaded_radius) / 2
    h = dims.section_height
    y_side = dims.width / 2 + 0.001
    marks = _colored(*_concat([
        _curved_blocks(marks_theta, 0.08, r_c - 0.28 * h, r_c + 0.3 * h,
                       np.full(3, s * y_side), np.full(3, s * (y_side + 0.003)))
        for s in (-1.0, 1.0)]), SIDEWALL_MARK)
    return {"carcass": carcass, "tread": tread, "marks": marks}


def _concat(parts: list[tuple[np.ndarray, np.ndarray]]) -> tuple[np.ndarray, np.ndarray]:
    offsets = np.cumsum([0] + [len(v) for v, _ in parts[:-1]])
    return (np.concatenate([v for v, _ in parts]),
            np.concatenate([f + o for (_, f), o in zip(parts, offsets, strict=True)]))


def rim_parts(dims: TyreDimensions, *, n_theta: int = 72,
              n_spokes: int = 5) -> dict[str, trimesh.Trimesh]:
    """The rim: barrel with flanges at RIM_RADIUS, a hub and spokes on the −y face."""
    half = dims.rim_width / 2
    r = dims.rim_radius
    flange = 0.012
    barrel_profile = np.array([[r + flange, -half - 0.004], [r, -half], [r, half],
                               [r + flange, half + 0.004]])
    barrel = _colored(*revolve(barrel_profile, n_theta), RIM)

    # Spokes lie in the outboard face (−y, the side the camera looks at).
    y0, y1 = -half + 0.01, -half + 0.035
    hub_r = 0.28 * r
    spoke_w = 0.22  # angular width at the hub, radians
    theta = np.arange(n_spokes) * 2 * np.pi / n_spokes
    spokes = _colored(*_curved_blocks(theta - spoke_w / 2, spoke_w, hub_r * 0.9, r * 0.97,
                                      np.full(n_spokes, y0), np.full(n_spokes, y1)), RIM)
    hub_profile = np.array([[1e-4, y0 - 0.012], [hub_r, y0 - 0.006], [hub_r, y1],
                            [1e-4, y1]])
    hub = _colored(*revolve(hub_profile, 36), HUB)
    return {"barrel": barrel, "spokes": spokes, "hub": hub}


def road_mesh(x: np.ndarray, z: np.ndarray, *, width: float,
              thickness: float = 0.05) -> trimesh.Trimesh:
    """A solid slab whose top follows the profile z(x) across the full width.

    ``x`` may repeat a value (a vertical step edge). The slab's bottom lies
    ``thickness`` below the lowest point.
    """
    x = np.asarray(x, dtype=float)
    z = np.asarray(z, dtype=float)
    n = len(x)
    bottom = float(z.min()) - thickness
    half = width / 2
    # Four vertex rows along x: top near (−y), top far (+y), bottom far, bottom near.
    rows = np.stack([
        np.stack([x, np.full(n, -half), z], -1),
        np.stack([x, np.full(n, half), z], -1),
        np.stack([x, np.full(n, half), np.full(n, bottom)], -1),
        np.stack([x, np.full(n, -half), np.full(n, bottom)], -1),
    ])  # (4, n, 3)
    vertices = rows.reshape(-1, 3)
    k = np.arange(n - 1)
    # Each pair of rows (a, b) spans one long face; (a, b) are ordered so that the
    # triangles wind counter-clockwise seen from outside.
    quads = [np.stack([a * n + k, a * n + k + 1, b * n + k + 1, b * n + k], -1)
             for a, b in ((1, 0), (2, 1), (3, 2), (0, 3))]  # top, far, bottom, near
    q = np.concatenate(quads)
    caps = np.array([[0, 3 * n, 2 * n], [0, 2 * n, n],
                     [n - 1, 2 * n - 1, 3 * n - 1], [n - 1, 3 * n - 1, 4 * n - 1]])
    faces = np.concatenate([q[:, [0, 2, 1]], q[:, [0, 3, 2]], caps[:, ::-1]])
    # Unshared vertices so that each face keeps its own colour in the GLB.
    mesh = trimesh.Trimesh(vertices=vertices[faces].reshape(-1, 3),
                           faces=np.arange(3 * len(faces)).reshape(-1, 3), process=False)
    _colors(mesh).face_colors = _road_colors(mesh, base=float(np.median(z)))
    return mesh


def _road_colors(mesh: trimesh.Trimesh, *, base: float, tol: float = 1e-3) -> np.ndarray:
    """Asphalt grey; obstacle faces above/below the base height in their own colours."""
    normals = mesh.face_normals
    top = mesh.triangles[:, :, 2]
    colors = np.tile(np.array([*ROAD_SIDE, 255], np.uint8), (len(normals), 1))
    up = normals[:, 2] > 0.05  # the running surface (flat or slanted)
    vertical_edge = (np.abs(normals[:, 0]) > 0.95)  # step faces across the road
    colors[up] = [*ROAD, 255]
    raised = (up | vertical_edge) & (top.max(axis=1) > base + tol)
    sunk = up & (top.max(axis=1) < base - tol)
    colors[raised] = [*ROAD_RAISED, 255]
    colors[sunk] = [*ROAD_SUNK, 255]
    return colors


def road_window(x: np.ndarray, z: np.ndarray, x_min: float,
                x_max: float) -> tuple[np.ndarray, np.ndarray]:
    """The part of a polyline profile within [x_min, x_max], ends interpolated."""
    x = np.asarray(x, dtype=float)
    z = np.asarray(z, dtype=float)
    inside = (x > x_min) & (x < x_max)
    z_ends = np.interp([x_min, x_max], x, z)
    return (np.concatenate([[x_min], x[inside], [x_max]]),
            np.concatenate([[z_ends[0]], z[inside], [z_ends[1]]]))


def circle_segments(radius: float, *, y: float = 0.0, n: int = 72) -> np.ndarray:
    """A circle about the y axis as (n, 2, 3) line segments in the x-z plane."""
    theta = np.linspace(0, 2 * np.pi, n + 1)
    pts = np.stack([radius * np.cos(theta), np.full(n + 1, y), radius * np.sin(theta)], -1)
    return np.stack([pts[:-1], pts[1:]], axis=1)


def polyline_segments(points: np.ndarray) -> np.ndarray:
    """(N, 3) points → (N−1, 2, 3) segments for ``add_line_segments``."""
    points = np.asarray(points, dtype=float)
    return np.stack([points[:-1], points[1:]], axis=1)


def plane_mesh(length: float, width: float) -> trimesh.Trimesh:
    """A flat rectangle in the x-y plane centred on the origin (the effective plane)."""
    hl, hw = length / 2, width / 2
    vertices = np.array([[-hl, -hw, 0], [hl, -hw, 0], [hl, hw, 0], [-hl, hw, 0]], float)
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    return trimesh.Trimesh(vertices=vertices, faces=faces, process=False)


def patch_mesh(half_length: float, width: float, thickness: float = 0.004) -> trimesh.Trimesh:
    """The contact patch: a thin box 2a long, lying on the plane z = 0 (top at z = 0)."""
    box = trimesh.creation.box(extents=(2 * half_length, width, thickness))
    box.apply_translation((0, 0, -thickness / 2 + 0.001))
    return box
