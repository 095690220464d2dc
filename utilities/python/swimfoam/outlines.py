# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Symmetric 2D body outlines as half-width functions of x in [0, 1] (body
lengths from the snout), and the mass properties of the section they bound.

    naca(thickness)     NACA 00tt with the closed trailing edge
    eel(head_width)     the anguilliform outline of IBAMR's eel2d example
                        (Carling's swimmer as that peer code sets it up):
                        a circular snout w = sqrt(2 w_h x - x^2) up to
                        x = w_h, then a straight taper to w = 0 at the tail
    section_properties  area, centroid and second moments of an outline

Each outline is an Outline(name, half_width, breaks): half_width(x) the
half-width in body lengths, breaks the x where its formula changes (the
quadrature splits there). Pure Python: swimFoilCGrid builds its C-grid on
these.
"""

import collections
import math

Outline = collections.namedtuple("Outline", "name half_width breaks")


def naca(thickness):
    """NACA 00tt, t = thickness (chords), closed trailing edge (last
    coefficient 0.1036)."""
    if not 0 < thickness <= 0.3:
        raise ValueError("NACA thickness must be in (0, 0.3], not %g"
                         % thickness)

    def half_width(x):
        return 5*thickness*(
            0.2969*math.sqrt(x) - 0.1260*x - 0.3516*x**2
            + 0.2843*x**3 - 0.1036*x**4
        )

    return Outline("NACA 00%02.0f" % (100*thickness), half_width, ())


def eel(head_width=0.04):
    """The eel2d outline: w = sqrt(2 w_h x - x^2) for x <= w_h (a circle of
    radius w_h about (w_h, 0), so w(w_h) = w_h), then w_h (1 - x)/(1 - w_h)
    to the tail; w_h = head_width (body lengths)."""
    if not 0 < head_width < 0.5:
        raise ValueError("eel head width must be in (0, 0.5), not %g"
                         % head_width)
    wh = head_width

    def half_width(x):
        if x <= wh:
            return math.sqrt(max(2*wh*x - x*x, 0.0))
        return wh*(1 - x)/(1 - wh)

    return Outline("eel (head width %g)" % wh, half_width, (wh,))


SectionProperties = collections.namedtuple(
    "SectionProperties", "area centroid Jxx Jyy")


def section_properties(outline, intervals=2000):
    """Area A, centroid x_c (on the axis, by symmetry) and the second moments
    about the centroid, Jxx = int y^2 dA and Jyy = int (x - x_c)^2 dA, of the
    section |y| <= w(x), 0 <= x <= 1 (body lengths). Each piece between the
    breaks is integrated in theta with x = a + (b - a)(1 - cos theta)/2,
    which takes out the square-root behaviour of a round snout at its ends;
    Simpson's rule on 'intervals' (even) steps per piece."""
    if intervals < 2 or intervals % 2:
        raise ValueError("intervals must be even and >= 2, not %r"
                         % intervals)
    ends = [0.0] + sorted(outline.breaks) + [1.0]

    def integrate(f):
        total = 0.0
        for a, b in zip(ends[:-1], ends[1:]):
            h = math.pi/intervals
            s = 0.0
            for k in range(intervals + 1):
                theta = k*h
                x = a + 0.5*(b - a)*(1 - math.cos(theta))
                dx = 0.5*(b - a)*math.sin(theta)
                weight = 1 if k in (0, intervals) else (4 if k % 2 else 2)
                s += weight*f(x)*dx
            total += s*h/3
        return total

    w = outline.half_width
    area = integrate(lambda x: 2*w(x))
    centroid = integrate(lambda x: 2*w(x)*x)/area
    Jxx = integrate(lambda x: 2*w(x)**3/3)
    Jyy = integrate(lambda x: 2*w(x)*(x - centroid)**2)
    return SectionProperties(area, centroid, Jxx, Jyy)
