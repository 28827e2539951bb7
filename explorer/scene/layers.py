"""The key of the SWIFT 3-D view: each construction element, its colour, its nodes.

One table (:data:`LAYERS`) that the scene (which nodes a switch shows or hides), the
legend in the tab (:func:`legend_html`) and the 2-D side view's colours all read, so a
colour or a name is said once. No viser here.
"""

from __future__ import annotations

import html
from dataclasses import dataclass

from explorer.scene import geometry as g
from explorer.scene import poses as p

Color = tuple[int, int, int]

# The two colours the basic functions alternate in, step by step along the road, so
# that neighbouring steps' functions (a cleat's up and down edge) read apart.
BASIC_FUNCTION_COLORS: tuple[Color, Color] = ((214, 39, 160), (20, 150, 160))
BASIC_CURVE_COLOR: Color = (100, 50, 200)
SAMPLED_ROAD_COLOR: Color = (120, 120, 120)
PLANE_COLOR: Color = (60, 170, 235)
FOLLOWER_COLOR: Color = (225, 50, 40)
PATCH_COLOR: Color = (255, 140, 0)
SPRING_COLOR: Color = (0, 120, 110)
LABEL_COLOR: Color = (40, 40, 40)


@dataclass(frozen=True)
class Layer:
    key: str
    label: str  # the legend's name and the switch's label
    colors: tuple[Color, ...]
    meaning: str  # one line in the legend
    nodes: tuple[str, ...]  # scene nodes the switch shows or hides


LAYERS: tuple[Layer, ...] = (
    Layer("road", "Road", (g.ROAD, g.ROAD_RAISED),
          "the road as given (slab, profile edge, 0.1 m ticks)",
          (p.ROAD, p.ROAD_PROFILE, p.ROAD_TICKS)),
    Layer("sampled", "Sampled road", (SAMPLED_ROAD_COLOR,),
          "what SWIFT sees: the road held at each ROAD_INCREMENT", (p.SAMPLED_ROAD,)),
    Layer("basic_functions", "Basic functions", BASIC_FUNCTION_COLORS,
          "one per step of the sampled road (quarter sine, λ_bf long, moved λ_os)",
          (p.BASIC_FUNCTIONS,)),
    Layer("basic_curve", "Basic curve", (BASIC_CURVE_COLOR,),
          "the sum of the basic functions over the base height", (p.BASIC_CURVE,)),
    Layer("followers", "Follower points", (FOLLOWER_COLOR,),
          "the two-point follower, λ_imp (227) apart on the basic curve",
          (p.FOLLOWER_REAR, p.FOLLOWER_FRONT)),
    Layer("plane", "Effective plane", (PLANE_COLOR,),
          "through the followers' midpoint at height w, inclined β", (p.PLANE,)),
    Layer("labels", "w and β labels", (LABEL_COLOR,),
          "effective height w and plane angle β now", (p.LABEL_STATE,)),
    Layer("patch", "Contact patch", (PATCH_COLOR,),
          "2a long (231), moved along the plane by ρrx", (p.PATCH,)),
    Layer("springs", "Springs", (SPRING_COLOR,),
          "residual spring patch → ring (ρrz true to scale)", (p.SPRING,)),
    Layer("forces", "Force arrows", (p.FZ_COLOR, p.FX_COLOR, p.FY_COLOR),
          "Fz, Fx (and Fy) on the tyre at the patch, with their values",
          (p.FORCE_FZ, p.FORCE_FX, p.FORCE_FY, p.LABEL_FZ, p.LABEL_FX, p.LABEL_FY)),
)

LAYER_OF_NODE: dict[str, str] = {node: layer.key for layer in LAYERS for node in layer.nodes}


def css(rgb: Color) -> str:
    return "#{:02x}{:02x}{:02x}".format(*rgb)


def legend_html() -> str:
    """The key as a compact HTML table: a swatch per colour, the name, what it is."""
    rows = []
    for layer in LAYERS:
        swatches = "".join(
            f'<span style="display:inline-block;width:14px;height:6px;margin-right:2px;'
            f'border-radius:2px;background:{css(c)}"></span>' for c in layer.colors)
        rows.append(
            f'<tr data-layer="{layer.key}"><td style="white-space:nowrap;padding:1px 6px 1px 0">'
            f'{swatches}</td><td style="white-space:nowrap;padding-right:6px">'
            f"<b>{html.escape(layer.label)}</b></td>"
            f'<td style="color:#555">{html.escape(layer.meaning)}</td></tr>')
    return ('<table class="swift-legend" style="font-size:12px;line-height:1.35;'
            'border-collapse:collapse;margin:2px 0">' + "".join(rows) + "</table>")
