"""A small SVG line-and-scatter figure for the study report (standard library only): linear axes
with round ticks and labelled units, polylines, point markers and a legend. Coordinates are data
units; the figure maps them to a fixed 640 x 420 canvas."""
import math
from xml.sax.saxutils import escape

WIDTH, HEIGHT = 640, 420
LEFT, RIGHT, TOP, BOTTOM = 70, 20, 40, 55


def nice_ticks(lo, hi, count=6):
    """Round tick values covering [lo, hi], about `count` of them."""
    raw = (hi - lo) / max(count - 1, 1)
    mag = 10 ** math.floor(math.log10(raw))
    step = next(m * mag for m in (1, 2, 2.5, 5, 10) if m * mag >= raw)
    first = math.ceil(lo / step - 1e-9) * step
    ticks, t = [], first
    while t <= hi + 1e-9 * step:
        ticks.append(round(t, 10))
        t += step
    return ticks


class Figure:
    def __init__(self, title, xlabel, ylabel, xlim, ylim, legend_at="top"):
        self.title, self.xlabel, self.ylabel = title, xlabel, ylabel
        self.legend_at = legend_at  # "top" (left) or "bottom" (right)
        self.xlim, self.ylim = xlim, ylim
        self.items, self.legend = [], []

    def _x(self, x):
        return LEFT + (x - self.xlim[0]) / (self.xlim[1] - self.xlim[0]) * (WIDTH - LEFT - RIGHT)

    def _y(self, y):
        return HEIGHT - BOTTOM - (y - self.ylim[0]) / (self.ylim[1] - self.ylim[0]) * (
            HEIGHT - TOP - BOTTOM)

    def line(self, xs, ys, color, label=None, dash=None):
        pts = " ".join(f"{self._x(x):.1f},{self._y(y):.1f}" for x, y in zip(xs, ys))
        style = f' stroke-dasharray="{dash}"' if dash else ""
        self.items.append(f'<polyline class="curve" points="{pts}" fill="none" stroke="{color}" '
                          f'stroke-width="2"{style}/>')
        if label:
            self.legend.append(("line", color, label, dash))

    def band(self, xs, lo, hi, color):
        upper = [f"{self._x(x):.1f},{self._y(y):.1f}" for x, y in zip(xs, hi)]
        lower = [f"{self._x(x):.1f},{self._y(y):.1f}" for x, y in zip(reversed(xs), reversed(lo))]
        self.items.append(f'<polygon class="band" points="{" ".join(upper + lower)}" '
                          f'fill="{color}" fill-opacity="0.18" stroke="none"/>')

    def points(self, xs, ys, color, label=None, hollow=False):
        for x, y in zip(xs, ys):
            fill = "white" if hollow else color
            self.items.append(f'<circle class="point" cx="{self._x(x):.1f}" cy="{self._y(y):.1f}" '
                              f'r="4" fill="{fill}" stroke="{color}" stroke-width="1.5"/>')
        if label:
            self.legend.append(("hollow" if hollow else "point", color, label, None))

    def svg(self):
        out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" '
               f'viewBox="0 0 {WIDTH} {HEIGHT}" font-family="sans-serif" font-size="12">',
               f'<rect width="{WIDTH}" height="{HEIGHT}" fill="white"/>',
               f'<text x="{WIDTH / 2}" y="22" text-anchor="middle" font-size="14">'
               f'{escape(self.title)}</text>']
        x0, x1 = self._x(self.xlim[0]), self._x(self.xlim[1])
        y0, y1 = self._y(self.ylim[0]), self._y(self.ylim[1])
        for t in nice_ticks(*self.xlim):
            x = self._x(t)
            out.append(f'<line x1="{x:.1f}" x2="{x:.1f}" y1="{y0}" y2="{y1}" stroke="#eee"/>')
            out.append(f'<text x="{x:.1f}" y="{y0 + 16}" text-anchor="middle">{t:g}</text>')
        for t in nice_ticks(*self.ylim):
            y = self._y(t)
            out.append(f'<line x1="{x0}" x2="{x1}" y1="{y:.1f}" y2="{y:.1f}" stroke="#eee"/>')
            out.append(f'<text x="{x0 - 6}" y="{y + 4:.1f}" text-anchor="end">{t:g}</text>')
        out.append(f'<rect x="{x0}" y="{y1}" width="{x1 - x0}" height="{y0 - y1}" fill="none" '
                   f'stroke="#444"/>')
        out.append(f'<text x="{(x0 + x1) / 2}" y="{HEIGHT - 14}" text-anchor="middle">'
                   f'{escape(self.xlabel)}</text>')
        out.append(f'<text transform="translate(18 {(y0 + y1) / 2}) rotate(-90)" '
                   f'text-anchor="middle">{escape(self.ylabel)}</text>')
        out.append(f'<clipPath id="plot"><rect x="{x0}" y="{y1}" width="{x1 - x0}" '
                   f'height="{y0 - y1}"/></clipPath><g clip-path="url(#plot)">')
        out.extend(self.items)
        out.append("</g>")
        for i, (kind, color, label, dash) in enumerate(self.legend):
            if self.legend_at == "top":
                ly, lx = y1 + 16 + 18 * i, x0 + 12
            else:
                ly, lx = y0 - 10 - 18 * (len(self.legend) - 1 - i), x1 - 330
            if kind == "line":
                style = f' stroke-dasharray="{dash}"' if dash else ""
                out.append(f'<line x1="{lx}" x2="{lx + 24}" y1="{ly - 4}" y2="{ly - 4}" '
                           f'stroke="{color}" stroke-width="2"{style}/>')
            else:
                fill = "white" if kind == "hollow" else color
                out.append(f'<circle cx="{lx + 12}" cy="{ly - 4}" r="4" fill="{fill}" '
                           f'stroke="{color}" stroke-width="1.5"/>')
            out.append(f'<text x="{lx + 32}" y="{ly}">{escape(label)}</text>')
        out.append("</svg>")
        return "\n".join(out) + "\n"
