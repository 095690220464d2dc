/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "closedSurfaceInside.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::closedSurfaceInside::buildGrid(rayGrid& g) const
{
    const label nTri = size();

    // Projected bounding boxes of the triangles
    List<FixedList<scalar, 4>> box(nTri);
    scalar lo1 = GREAT, hi1 = -GREAT, lo2 = GREAT, hi2 = -GREAT;
    for (label t = 0; t < nTri; ++t)
    {
        FixedList<scalar, 4>& b = box[t];
        b = FixedList<scalar, 4>({GREAT, -GREAT, GREAT, -GREAT});
        for (label k = 0; k < 3; ++k)
        {
            const point& v = vertices_[3*t + k];
            const scalar c1 = v & g.e1;
            const scalar c2 = v & g.e2;
            b[0] = min(b[0], c1); b[1] = max(b[1], c1);
            b[2] = min(b[2], c2); b[3] = max(b[3], c2);
        }
        lo1 = min(lo1, b[0]); hi1 = max(hi1, b[1]);
        lo2 = min(lo2, b[2]); hi2 = max(hi2, b[3]);
    }

    // Square bins, one per eight triangles (at most 512 a side): a flat
    // body seen edge on gets few bins across its thickness, and a triangle
    // meets a few bins whatever the direction. (A ray can hit only the
    // triangles binned where it starts, whatever the bins.)
    const scalar pad = tolerance_ + SMALL;
    const scalar range1 = hi1 - lo1 + 2*pad;
    const scalar range2 = hi2 - lo2 + 2*pad;
    const scalar side = std::sqrt(8*range1*range2/nTri);
    auto bins = [&](const scalar range)
    {
        return
            side > VSMALL
          ? max(label(1), min(label(512), label(range/side)))
          : label(1);
    };
    g.n1 = bins(range1);
    g.n2 = bins(range2);
    g.min1 = lo1 - pad;
    g.min2 = lo2 - pad;
    g.delta1 = range1/g.n1;
    g.delta2 = range2/g.n2;

    auto binRange = [&](const FixedList<scalar, 4>& b, label r[4])
    {
        const label m1 = g.n1 - 1, m2 = g.n2 - 1;
        r[0] = max(label(0), min(m1, label((b[0] - pad - g.min1)/g.delta1)));
        r[1] = max(label(0), min(m1, label((b[1] + pad - g.min1)/g.delta1)));
        r[2] = max(label(0), min(m2, label((b[2] - pad - g.min2)/g.delta2)));
        r[3] = max(label(0), min(m2, label((b[3] + pad - g.min2)/g.delta2)));
    };

    // Two passes: count, then fill (compressed rows)
    const label n = g.n2;
    labelList count(g.n1*g.n2, Zero);
    for (label t = 0; t < nTri; ++t)
    {
        label r[4];
        binRange(box[t], r);
        for (label i = r[0]; i <= r[1]; ++i)
        {
            for (label j = r[2]; j <= r[3]; ++j)
            {
                ++count[i*n + j];
            }
        }
    }
    g.offsets.setSize(g.n1*g.n2 + 1);
    g.offsets[0] = 0;
    forAll(count, b)
    {
        g.offsets[b + 1] = g.offsets[b] + count[b];
    }
    g.triangles.setSize(g.offsets.last());
    count = Zero;
    for (label t = 0; t < nTri; ++t)
    {
        label r[4];
        binRange(box[t], r);
        for (label i = r[0]; i <= r[1]; ++i)
        {
            for (label j = r[2]; j <= r[3]; ++j)
            {
                const label b = i*n + j;
                g.triangles[g.offsets[b] + count[b]++] = t;
            }
        }
    }
}


Foam::label Foam::closedSurfaceInside::crossings
(
    const rayGrid& g,
    const point& p,
    bool& onSurface
) const
{
    const label i = label(((p & g.e1) - g.min1)/g.delta1);
    const label j = label(((p & g.e2) - g.min2)/g.delta2);
    if (i < 0 || i >= g.n1 || j < 0 || j >= g.n2)
    {
        return 0;
    }

    // Moeller-Trumbore ray-triangle intersection
    const vector& d = g.dir;
    label n = 0;
    const label b = i*g.n2 + j;
    for (label k = g.offsets[b]; k < g.offsets[b + 1]; ++k)
    {
        const label t = g.triangles[k];
        const point& a = vertices_[3*t];
        const vector e1 = vertices_[3*t + 1] - a;
        const vector e2 = vertices_[3*t + 2] - a;
        const vector pv = d ^ e2;
        const scalar det = e1 & pv;
        if (mag(det) < VSMALL)
        {
            continue;
        }
        const vector tv = p - a;
        const scalar u = (tv & pv)/det;
        if (u < 0 || u > 1)
        {
            continue;
        }
        const vector qv = tv ^ e1;
        const scalar v = (d & qv)/det;
        if (v < 0 || u + v > 1)
        {
            continue;
        }
        const scalar dist = (e2 & qv)/det;
        if (mag(dist) <= tolerance_)
        {
            onSurface = true;
        }
        else if (dist > 0)
        {
            ++n;
        }
    }
    return n;
}


void Foam::closedSurfaceInside::buildGrids(const label emptyDir)
{
    // Fixed, mutually skew directions: no mesh is aligned with them
    FixedList<vector, 3> dirs;
    if (emptyDir < 0)
    {
        dirs[0] = vector(0.8917, 0.3817, 0.2433);
        dirs[1] = vector(-0.3121, 0.8629, 0.3976);
        dirs[2] = vector(0.2347, -0.4409, 0.8665);
    }
    else
    {
        // In the plane of the mesh: the two other axes
        const label a = (emptyDir + 1) % 3;
        const label b = (emptyDir + 2) % 3;
        const scalar angles[3] = {0.4157, 2.5311, 4.4893};
        for (label k = 0; k < 3; ++k)
        {
            vector d(Zero);
            d[a] = std::cos(angles[k]);
            d[b] = std::sin(angles[k]);
            dirs[k] = d;
        }
    }

    forAll(grids_, k)
    {
        rayGrid& g = grids_[k];
        g.dir = dirs[k]/mag(dirs[k]);
        // Any unit vector not parallel to dir spans the normal plane
        const vector trial =
            mag(g.dir.x()) < 0.9 ? vector(1, 0, 0) : vector(0, 1, 0);
        g.e1 = trial - (trial & g.dir)*g.dir;
        g.e1 /= mag(g.e1);
        g.e2 = g.dir ^ g.e1;
        if (size())
        {
            buildGrid(g);
        }
        else
        {
            g.offsets.setSize(2, Zero);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::closedSurfaceInside::closedSurfaceInside
(
    const pointField& triangleVertices,
    const label emptyDir,
    const scalar relTolerance
)
:
    vertices_(triangleVertices),
    bounds_(vertices_, false),
    tolerance_(relTolerance*max(bounds_.mag(), SMALL))
{
    buildGrids(emptyDir);
}


Foam::closedSurfaceInside::closedSurfaceInside
(
    pointField&& triangleVertices,
    const label emptyDir,
    const scalar relTolerance
)
:
    vertices_(std::move(triangleVertices)),
    bounds_(vertices_, false),
    tolerance_(relTolerance*max(bounds_.mag(), SMALL))
{
    buildGrids(emptyDir);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::closedSurfaceInside::location
Foam::closedSurfaceInside::classify(const point& p) const
{
    if (!size() || !bounds_.contains(p))
    {
        return OUTSIDE;
    }

    label votes = 0;
    for (const rayGrid& g : grids_)
    {
        bool onSurface = false;
        const label n = crossings(g, p, onSurface);
        if (onSurface)
        {
            return ON_SURFACE;
        }
        votes += n % 2;
    }
    return votes >= 2 ? INSIDE : OUTSIDE;
}


// ************************************************************************* //
