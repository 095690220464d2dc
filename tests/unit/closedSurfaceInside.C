/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    closedSurfaceInside (the overset stencil's hole classification): a cube
    and a faceted sphere against their exact insides, points on faces,
    edges and vertices, grid-aligned points that make rays graze edges,
    either orientation, two bodies at once, and a 2D extruded outline open
    at its ends.
\*---------------------------------------------------------------------------*/

#include <catch2/catch.hpp>
#include "closedSurfaceInside.H"
#include "mathematicalConstants.H"
#include "Random.H"

using namespace Foam;
using constant::mathematical::pi;

namespace
{

void addTri(DynamicList<point>& v, const point& a, const point& b, const point& c)
{
    v.append(a); v.append(b); v.append(c);
}

//- Unit cube [0,1]^3 offset by o, as 12 triangles
void addCube(DynamicList<point>& v, const vector& o = Zero)
{
    const point p[8] =
    {
        o + point(0,0,0), o + point(1,0,0), o + point(1,1,0), o + point(0,1,0),
        o + point(0,0,1), o + point(1,0,1), o + point(1,1,1), o + point(0,1,1)
    };
    const int q[6][4] =
    {
        {0,3,2,1}, {4,5,6,7}, {0,1,5,4}, {2,3,7,6}, {1,2,6,5}, {0,4,7,3}
    };
    for (const auto& f : q)
    {
        addTri(v, p[f[0]], p[f[1]], p[f[2]]);
        addTri(v, p[f[0]], p[f[2]], p[f[3]]);
    }
}

//- UV sphere of radius 1 (nTheta x nPhi facets)
pointField sphere(const label nTheta, const label nPhi)
{
    DynamicList<point> v;
    auto at = [&](label i, label j)
    {
        const scalar th = pi*i/nTheta;
        const scalar ph = 2*pi*j/nPhi;
        return point(std::sin(th)*std::cos(ph), std::sin(th)*std::sin(ph), std::cos(th));
    };
    for (label i = 0; i < nTheta; ++i)
    {
        for (label j = 0; j < nPhi; ++j)
        {
            const point a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if (i > 0) addTri(v, a, b, d);
            if (i < nTheta - 1) addTri(v, b, c, d);
        }
    }
    return pointField(std::move(v));
}

pointField flipped(const pointField& v)
{
    pointField f(v);
    for (label t = 0; t < v.size()/3; ++t)
    {
        std::swap(f[3*t + 1], f[3*t + 2]);
    }
    return f;
}

}


TEST_CASE("closedSurfaceInside: cube inside, outside and on the surface", "[overset]")
{
    DynamicList<point> v;
    addCube(v);
    const closedSurfaceInside cube{pointField(v)};
    CHECK(cube.size() == 12);

    CHECK(cube.classify(point(0.5, 0.5, 0.5)) == closedSurfaceInside::INSIDE);
    CHECK(cube.classify(point(0.01, 0.3, 0.99)) == closedSurfaceInside::INSIDE);
    CHECK(cube.classify(point(1.5, 0.5, 0.5)) == closedSurfaceInside::OUTSIDE);
    CHECK(cube.classify(point(-0.01, 0.5, 0.5)) == closedSurfaceInside::OUTSIDE);
    CHECK(cube.classify(point(0.5, 0.5, 1.0)) == closedSurfaceInside::ON_SURFACE);
    CHECK(cube.classify(point(1.0, 1.0, 0.5)) == closedSurfaceInside::ON_SURFACE);
    CHECK(cube.classify(point(1.0, 1.0, 1.0)) == closedSurfaceInside::ON_SURFACE);
    // The diagonal of a face's two triangles
    CHECK(cube.classify(point(0.3, 0.3, 0.0)) == closedSurfaceInside::ON_SURFACE);
    CHECK_FALSE(cube.inside(point(0.5, 0.5, 1.0)));

    // A grid aligned with the cube's edges and diagonals: rays from these
    // points graze edges of the triangulation
    label wrong = 0;
    for (label i = -2; i <= 12; ++i)
    for (label j = -2; j <= 12; ++j)
    for (label k = -2; k <= 12; ++k)
    {
        const point p(0.1*i + 0.05, 0.1*j + 0.05, 0.1*k + 0.05);
        const bool in = p.x() > 0 && p.x() < 1 && p.y() > 0 && p.y() < 1
            && p.z() > 0 && p.z() < 1;
        wrong += (cube.inside(p) != in);
    }
    CHECK(wrong == 0);
}


TEST_CASE("closedSurfaceInside: faceted sphere, either orientation", "[overset]")
{
    const pointField v = sphere(24, 48);
    const closedSurfaceInside s(v);
    const closedSurfaceInside sFlipped(flipped(v));

    // The facets lie between the inscribed radius cos(pi/24) ~ 0.9914
    // (approximately) and 1: points clear of that band are exact
    Random rnd(1234);
    label n = 0, wrong = 0, wrongFlipped = 0;
    while (n < 4000)
    {
        const point p(2.4*rnd.sample01<scalar>() - 1.2,
            2.4*rnd.sample01<scalar>() - 1.2, 2.4*rnd.sample01<scalar>() - 1.2);
        const scalar r = mag(p);
        if (r > 0.985 && r < 1.0)
        {
            continue;
        }
        ++n;
        wrong += (s.inside(p) != (r < 0.985));
        wrongFlipped += (sFlipped.inside(p) != (r < 0.985));
    }
    CHECK(wrong == 0);
    CHECK(wrongFlipped == 0);

    // Points on the axis and on the sphere's meridian planes (ray-edge
    // coincidences)
    for (label i = -11; i <= 11; ++i)
    {
        const scalar c = 0.1*i;
        for (const point& p : {point(c, 0, 0), point(0, c, 0), point(0, 0, c), point(c, c, 0)})
        {
            if (mag(p) < 0.985) CHECK(s.inside(p));
            if (mag(p) > 1.0) CHECK_FALSE(s.inside(p));
        }
    }
}


TEST_CASE("closedSurfaceInside: two bodies in one surface", "[overset]")
{
    DynamicList<point> v;
    addCube(v);
    addCube(v, vector(3, 0, 0));
    const closedSurfaceInside both{pointField(v)};
    CHECK(both.inside(point(0.5, 0.5, 0.5)));
    CHECK(both.inside(point(3.5, 0.5, 0.5)));
    CHECK_FALSE(both.inside(point(2.0, 0.5, 0.5)));
    CHECK_FALSE(both.inside(point(5.0, 0.5, 0.5)));
}


TEST_CASE("closedSurfaceInside: 2D outline extruded along the empty direction", "[overset]")
{
    // An ellipse (a = 0.5, b = 0.1) as 200 quads from z = 0 to 0.1, open at
    // both ends, as a 2D mesh's wall patch is
    const label n = 200;
    DynamicList<point> v;
    auto at = [&](label i, scalar z)
    {
        const scalar t = 2*pi*i/n;
        return point(0.5*std::cos(t), 0.1*std::sin(t), z);
    };
    for (label i = 0; i < n; ++i)
    {
        const point a = at(i, 0), b = at(i + 1, 0), c = at(i + 1, 0.1), d = at(i, 0.1);
        addTri(v, a, b, c);
        addTri(v, a, c, d);
    }
    const closedSurfaceInside outline(pointField(v), 2);

    Random rnd(99);
    label wrong = 0;
    for (label k = 0; k < 4000; ++k)
    {
        const point p(1.2*rnd.sample01<scalar>() - 0.6, 0.3*rnd.sample01<scalar>() - 0.15, 0.05);
        const scalar e = sqr(p.x()/0.5) + sqr(p.y()/0.1);
        if (e > 0.99 && e < 1.01)
        {
            continue;
        }
        wrong += (outline.inside(p) != (e < 1));
    }
    CHECK(wrong == 0);
    CHECK(outline.inside(point(0, 0, 0.05)));
    CHECK_FALSE(outline.inside(point(0.55, 0, 0.05)));
}


TEST_CASE("closedSurfaceInside: thin plate seen edge on, finely faceted", "[overset]")
{
    // A plate [0,1] x [0,1] x [0,0.01] with its large faces cut into
    // 40 x 40 squares (6,400 triangles, far more than the bins across its
    // thickness): the ray grids' bins are square whatever the direction,
    // and a ray still meets every triangle it crosses
    const label n = 40;
    const scalar t = 0.01;
    DynamicList<point> v;
    for (label i = 0; i < n; ++i)
    for (label j = 0; j < n; ++j)
    {
        const scalar x0 = scalar(i)/n, x1 = scalar(i + 1)/n;
        const scalar y0 = scalar(j)/n, y1 = scalar(j + 1)/n;
        for (const scalar z : {0.0, t})
        {
            addTri(v, point(x0, y0, z), point(x1, y0, z), point(x1, y1, z));
            addTri(v, point(x0, y0, z), point(x1, y1, z), point(x0, y1, z));
        }
    }
    const point c[4] = {point(0,0,0), point(1,0,0), point(1,1,0), point(0,1,0)};
    for (label k = 0; k < 4; ++k)
    {
        const point& a = c[k];
        const point& b = c[(k + 1) % 4];
        const vector up(0, 0, t);
        addTri(v, a, b, b + up);
        addTri(v, a, b + up, a + up);
    }
    const pointField vertices(v);
    const closedSurfaceInside plate(vertices);
    const closedSurfaceInside moved{pointField(vertices)};
    CHECK(plate.size() == 4*n*n + 8);

    Random rnd(7);
    label wrong = 0, inside = 0, differ = 0;
    for (label k = 0; k < 20000; ++k)
    {
        const point p
        (
            1.2*rnd.sample01<scalar>() - 0.1,
            1.2*rnd.sample01<scalar>() - 0.1,
            3*t*rnd.sample01<scalar>() - t
        );
        const scalar gap = min
        (
            min(mag(p.x()), mag(p.x() - 1)),
            min(min(mag(p.y()), mag(p.y() - 1)), min(mag(p.z()), mag(p.z() - t)))
        );
        if (gap < 1e-6)
        {
            continue;
        }
        const bool in = p.x() > 0 && p.x() < 1 && p.y() > 0 && p.y() < 1
            && p.z() > 0 && p.z() < t;
        inside += in;
        wrong += (plate.inside(p) != in);
        differ += (plate.classify(p) != moved.classify(p));
    }
    INFO("inside " << inside << " wrong " << wrong);
    CHECK(inside > 1000);
    CHECK(wrong == 0);
    CHECK(differ == 0);
}
