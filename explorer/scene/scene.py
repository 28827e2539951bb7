"""The SWIFT 3-D view as viser scene nodes: built once, then updated from ``FrameState``.

Works on any ``viser.SceneApi``: a browser tab's ``client.scene`` in the explorer, or a
private server's ``server.scene`` when recording a ``.viser`` file.
"""

from __future__ import annotations

from typing import cast

import numpy as np
import trimesh
import viser

from explorer.scene import geometry as g
from explorer.scene import layers as ly
from explorer.scene import poses as p

PLANE_COLOR = ly.PLANE_COLOR
PLANE_OPACITY = 0.5
PATCH_COLOR = ly.PATCH_COLOR
RING_COLOR = (70, 130, 190)
SPRING_COLOR = ly.SPRING_COLOR
BASIC_CURVE_COLOR = ly.BASIC_CURVE_COLOR
FOLLOWER_COLOR = ly.FOLLOWER_COLOR
PROFILE_COLOR = (60, 60, 56)
OVERLAY_LIFT = 0.001  # m: road-fixed overlay curves drawn this much above their height
TICK_COLOR = (235, 235, 230)


CAMERA_FOV = np.radians(40.0)  # vertical field of view


def side_view_camera(dims: g.TyreDimensions, x: float, z_axle: float, *,
                     look_ahead: float = 0.1,
                     aspect: float = 1.6) -> tuple[np.ndarray, np.ndarray]:
    """Camera position and look-at: from the −y side, slightly above and behind.

    Frames the whole tyre and a little road ahead of it (where the obstacle comes from)
    in a canvas of width/height ``aspect``: far enough for both the height and, on a
    narrow canvas between docked panels, the width.
    """
    r0 = dims.unloaded_radius
    look_at = np.array([x + look_ahead, 0.0, z_axle - 0.25 * r0])
    half_height = 1.9 * r0  # tyre, arrows and labels, with some road
    half_width = 1.25 * r0 + abs(look_ahead)
    tan_v = np.tan(CAMERA_FOV / 2)
    distance = max(half_height / tan_v, half_width / (tan_v * max(aspect, 0.2))) + 0.5 * r0
    elevation, azimuth = np.radians(14.0), np.radians(-12.0)
    offset = distance * np.array([np.cos(elevation) * np.sin(azimuth),
                                  -np.cos(elevation) * np.cos(azimuth),
                                  np.sin(elevation)])
    return look_at + offset, look_at


def closeup_camera(dims: g.TyreDimensions, x_contact: float, w: float,
                   plane_length: float, *, aspect: float = 1.6
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Camera position and look-at for the construction close-up: straight from the −y
    side, a little above the road, framing the contact region (the effective plane's
    length and the lower part of the tyre) around the belt centre's x."""
    r0 = dims.unloaded_radius
    # The construction in the middle of the picture, the tyre's lower part above it.
    look_at = np.array([x_contact, -(dims.width / 2 + p.OVERLAY_GAP), w + 0.06 * r0])
    half_width = 0.5 * plane_length + 0.1 * r0
    half_height = 0.35 * r0
    tan_v = np.tan(CAMERA_FOV / 2)
    distance = max(half_height / tan_v, half_width / (tan_v * max(aspect, 0.2)))
    elevation = np.radians(12.0)  # a little from above: the road's surface reads
    offset = distance * np.array([0.0, -np.cos(elevation), np.sin(elevation)])
    return look_at + offset, look_at


def _add_part(scene: viser.SceneApi, name: str, mesh: trimesh.Trimesh, *,
              color: g.Color | None = None, **kwargs):
    return scene.add_mesh_simple(name, np.asarray(mesh.vertices), np.asarray(mesh.faces),
                                 color=color or g.mesh_color(mesh), **kwargs)


class SwiftScene:
    """Owns the nodes under ``/swift`` on one scene.

    ``road_x``/``road_z`` is the profile to draw (the track the tyre runs on), already
    cut to the stretch the run covers.
    """

    def __init__(self, scene: viser.SceneApi, dims: g.TyreDimensions,
                 road_x: np.ndarray, road_z: np.ndarray, *, plane_length: float):
        self.scene = scene
        self.dims = dims
        self.handles: dict[str, viser.SceneNodeHandle] = {}
        self._road_handles: list[viser.SceneNodeHandle] = []
        self._visible: dict[str, bool] = {}  # as sent to the browser
        self._wanted: dict[str, bool] = {}  # as the frame wants it (before the layers)
        self._layers_off: set[str] = set()
        self._texts: dict[str, str] = {}
        # Explicit parent frames: removing the root removes every node of the view, and
        # the browser keeps no empty group of it behind.
        self.handles[p.ROOT] = scene.add_frame(p.ROOT, show_axes=False)
        self.handles[p.CONSTRUCTION] = scene.add_frame(p.CONSTRUCTION, show_axes=False)
        self._build_wheel()
        self._build_construction(plane_length)
        self.set_road(road_x, road_z)

    # -- building ---------------------------------------------------------------
    def _build_wheel(self) -> None:
        s, d, h = self.scene, self.dims, self.handles
        h[p.WHEEL] = s.add_frame(p.WHEEL, show_axes=False)
        h[p.RIM] = s.add_frame(p.RIM, show_axes=False)
        for part, mesh in g.rim_parts(d).items():
            h[f"{p.RIM}/{part}"] = _add_part(s, f"{p.RIM}/{part}", mesh, side="double")
        h[p.BELT] = s.add_frame(p.BELT, show_axes=False)
        for part, mesh in g.tyre_parts(d).items():
            h[f"{p.BELT}/{part}"] = _add_part(s, f"{p.BELT}/{part}", mesh,
                                              side="double", receive_shadow=False)
        # The rigid ring, drawn on the near sidewall as a circle under the tread.
        h[f"{p.BELT}/ring"] = s.add_line_segments(
            f"{p.BELT}/ring", g.circle_segments(d.ring_radius, y=-(d.width / 2 + 0.006)),
            RING_COLOR, thickness=0.008)
        h[p.CONTACT] = s.add_frame(p.CONTACT, show_axes=False)
        patch = g.patch_mesh(0.5, 1.08 * d.width)  # unit length: scaled to 2a per frame
        h[p.PATCH] = _add_part(s, p.PATCH, patch, color=PATCH_COLOR, cast_shadow=False)
        h[p.SPRING] = s.add_line_segments(p.SPRING, np.zeros((1, 2, 3)), SPRING_COLOR,
                                          thickness=0.003)

    def _build_construction(self, plane_length: float) -> None:
        s, d, h = self.scene, self.dims, self.handles
        plane = g.plane_mesh(1.0, 1.7 * d.width)  # unit length: scaled per run
        h[p.PLANE] = s.add_mesh_simple(p.PLANE, np.asarray(plane.vertices),
                                       np.asarray(plane.faces), color=PLANE_COLOR,
                                       opacity=PLANE_OPACITY, side="double",
                                       cast_shadow=False, receive_shadow=False)
        self.set_plane_length(plane_length)
        empty = np.zeros((1, 2, 3))
        h[p.SAMPLED_ROAD] = s.add_line_segments(p.SAMPLED_ROAD, empty, ly.SAMPLED_ROAD_COLOR,
                                                thickness=0.002)
        h[p.BASIC_FUNCTIONS] = s.add_line_segments(p.BASIC_FUNCTIONS, empty,
                                                   ly.BASIC_FUNCTION_COLORS[0],
                                                   thickness=0.006)
        h[p.BASIC_CURVE] = s.add_line_segments(p.BASIC_CURVE, empty, BASIC_CURVE_COLOR,
                                               thickness=0.004)
        for name in (p.FOLLOWER_REAR, p.FOLLOWER_FRONT):
            h[name] = s.add_icosphere(name, radius=0.007, color=FOLLOWER_COLOR,
                                      subdivisions=2, cast_shadow=False)
        h[p.FOLLOWER_LINE] = s.add_line_segments(p.FOLLOWER_LINE, empty, FOLLOWER_COLOR,
                                                 thickness=0.003)
        h[p.FORCES] = s.add_frame(p.FORCES, show_axes=False)
        for name, color in ((p.FORCE_FZ, p.FZ_COLOR), (p.FORCE_FX, p.FX_COLOR),
                            (p.FORCE_FY, p.FY_COLOR)):
            h[name] = s.add_arrows(name, np.array([[[0, 0, 0], [0, 0, 0.01]]]), color,
                                   shaft_radius=0.005, head_radius=0.012, head_length=0.03)
        for name in (p.LABEL_FZ, p.LABEL_FX, p.LABEL_FY):
            h[name] = s.add_label(name, "", anchor="bottom-left", font_screen_scale=0.8)
        h[p.LABEL_STATE] = s.add_label(p.LABEL_STATE, "", anchor="bottom-center")

    def set_plane_length(self, length: float) -> None:
        cast(viser.MeshHandle, self.handles[p.PLANE]).scale = (float(length), 1.0, 1.0)

    def set_road(self, road_x: np.ndarray, road_z: np.ndarray) -> None:
        """Draw (or redraw) the road: slab, its profile edge and distance ticks."""
        for handle in self._road_handles:
            handle.remove()
        s, d = self.scene, self.dims
        width = 4.0 * d.width
        mesh = g.road_mesh(road_x, road_z, width=width)
        road = s.add_mesh_trimesh(p.ROAD, mesh, cast_shadow=False)
        edge = np.stack([road_x, np.full(len(road_x), -width / 2 - 0.001), road_z], -1)
        profile = s.add_line_segments(p.ROAD_PROFILE, g.polyline_segments(edge),
                                      PROFILE_COLOR, thickness=0.004)
        # Transverse ticks every 0.1 m (every metre longer) so rolling reads as motion.
        ticks_x = np.arange(np.ceil(road_x[0] * 10), np.floor(road_x[-1] * 10) + 1) / 10
        tz = np.interp(ticks_x, road_x, road_z) + 0.0015
        major = np.isclose(ticks_x, np.round(ticks_x))
        half = np.where(major, 0.5, 0.42) * width
        ticks = np.stack([np.stack([ticks_x, -half, tz], -1),
                          np.stack([ticks_x, -half + np.where(major, 0.25, 0.06) * width,
                                    tz], -1)], axis=1)
        tick_handle = s.add_line_segments(p.ROAD_TICKS, ticks, TICK_COLOR,
                                          thickness=0.004)
        self._road_handles = [road, profile, tick_handle]
        for name, handle in zip((p.ROAD, p.ROAD_PROFILE, p.ROAD_TICKS), self._road_handles,
                                strict=True):
            self.handles[name] = handle
            self._visible.pop(name, None)
            self._wanted[name] = True
            if "road" in self._layers_off:
                self._apply(name)

    # -- layers (the switches of the legend) ----------------------------------------
    def set_layer(self, key: str, on: bool) -> None:
        """Show or hide one layer of :data:`explorer.scene.layers.LAYERS`."""
        layer = next(layer for layer in ly.LAYERS if layer.key == key)
        if on:
            self._layers_off.discard(key)
        else:
            self._layers_off.add(key)
        for name in layer.nodes:
            if name in self.handles:
                self._apply(name)

    def layer_on(self, key: str) -> bool:
        return key not in self._layers_off

    def shown(self, name: str) -> bool:
        """Whether node ``name`` is shown (its frame wants it and its layer is on)."""
        return self._visible.get(name, True)

    def _apply(self, name: str) -> None:
        visible = self._wanted.get(name, True) and (
            ly.LAYER_OF_NODE.get(name) not in self._layers_off)
        # Only on change: every assignment is a message, and the browser's scene tree
        # recomputes visibility for each.
        if self._visible.get(name) != visible:
            self.handles[name].visible = visible
            self._visible[name] = visible

    # -- per frame ----------------------------------------------------------------
    def set_basic_curves(self, basic_functions: np.ndarray, steps: np.ndarray,
                         basic_curve: np.ndarray, sampled: np.ndarray) -> None:
        """Draw the basic functions (each step's in its colour), the basic curve and the
        sampled road (road-fixed: once per run; :meth:`Prepared.overview`)."""
        lift = np.array([0.0, 0.0, OVERLAY_LIFT], dtype=np.float32)
        for name, segments in ((p.BASIC_FUNCTIONS, basic_functions),
                               (p.BASIC_CURVE, basic_curve), (p.SAMPLED_ROAD, sampled)):
            if len(segments) and name == p.BASIC_FUNCTIONS:
                # Points and per-segment colours change length together: a new node
                # (same name: it replaces the old one) rather than two updates.
                palette = np.asarray(ly.BASIC_FUNCTION_COLORS, dtype=np.uint8)
                colors = palette[np.asarray(steps, dtype=int) % len(palette)]
                self.handles[name] = self.scene.add_line_segments(
                    name, np.asarray(segments, dtype=np.float32) + lift,
                    np.repeat(colors[:, None, :], 2, axis=1), thickness=0.006)
                self._visible.pop(name, None)
            elif len(segments):
                cast(viser.LineSegmentsHandle, self.handles[name]).points = (
                    np.asarray(segments, dtype=np.float32) + lift)
            self._set_visible(name, len(segments) > 0)

    def _set_visible(self, name: str, visible: bool) -> None:
        self._wanted[name] = visible
        self._apply(name)

    def update(self, state: p.FrameState, *, half_length: float) -> None:
        """Copy one frame onto the nodes (viser merges updates: no backlog builds up)."""
        h = self.handles
        for name, pose in state.poses.items():
            handle = h.get(name)
            if handle is not None:
                handle.position = pose.position
                handle.wxyz = pose.wxyz
        cast(viser.MeshHandle, h[p.PATCH]).scale = (max(2.0 * half_length, 1e-3), 1.0, 1.0)
        self._set_visible(p.PATCH, half_length > 0.0)  # no patch while lifted off
        for name, segments in state.segments.items():
            if len(segments):
                cast(viser.LineSegmentsHandle, h[name]).points = segments.astype(np.float32)
            self._set_visible(name, len(segments) > 0)
        for name in (p.FORCE_FZ, p.FORCE_FX, p.FORCE_FY):
            points = state.arrows.get(name)
            if points is not None:
                cast(viser.ArrowsHandle, h[name]).points = points[None].astype(np.float32)
            self._set_visible(name, points is not None)
        for name in (p.LABEL_FZ, p.LABEL_FX, p.LABEL_FY, p.LABEL_STATE):
            label = cast(viser.LabelHandle, h[name])
            if name in state.labels:
                text, position = state.labels[name]
                if self._texts.get(name) != text:
                    label.text = text
                    self._texts[name] = text
                label.position = position
            self._set_visible(name, name in state.labels)

    def remove(self) -> None:
        """Take every node of the view off the scene (the root frame and all under it)."""
        root = self.handles.get(p.ROOT)
        if root is not None:
            root.remove()
        self.handles.clear()
        self._road_handles = []
