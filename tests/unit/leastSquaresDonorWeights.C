/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    leastSquaresDonorWeights (the overset stencil's weights): exact for
    constant and linear fields in 3D and 2D, weights summing to 1, second-
    order convergence on a smooth field, and the bounded inverse-distance
    fallback on degenerate donor sets.
\*---------------------------------------------------------------------------*/

#include <catch2/catch.hpp>
#include "leastSquaresDonorWeights.H"
#include "Random.H"

using namespace Foam;

namespace
{

//- A donor cell and its six face neighbours of a perturbed grid of spacing h
pointField donorSet(const point& centre, const scalar h, Random& rnd, const bool twoD)
{
    DynamicList<point> d;
    auto jitter = [&]()
    {
        return vector(rnd.sample01<scalar>() - 0.5, rnd.sample01<scalar>() - 0.5,
            twoD ? 0 : rnd.sample01<scalar>() - 0.5)*0.3*h;
    };
    d.append(centre + jitter());
    const label nDir = twoD ? 2 : 3;
    for (label k = 0; k < nDir; ++k)
    {
        vector e(Zero);
        e[k] = h;
        d.append(centre + e + jitter());
        d.append(centre - e + jitter());
    }
    return pointField(std::move(d));
}

scalar interpolate(const scalarList& w, const scalarField& f)
{
    scalar s = 0;
    forAll(w, i) s += w[i]*f[i];
    return s;
}

}


TEST_CASE("leastSquaresDonorWeights: exact for constant and linear fields", "[overset]")
{
    Random rnd(7);
    for (const bool twoD : {false, true})
    {
        const Vector<label> geometricD(1, 1, twoD ? -1 : 1);
        const leastSquaresDonorWeights lsq(geometricD);
        for (label trial = 0; trial < 200; ++trial)
        {
            const scalar h = 1e-3*(1 + 100*rnd.sample01<scalar>());
            const point c(rnd.sample01<scalar>(), rnd.sample01<scalar>(), twoD ? 0.05 : rnd.sample01<scalar>());
            const pointField d = donorSet(c, h, rnd, twoD);
            // The acceptor anywhere inside the donor cell
            const point s = c + vector(rnd.sample01<scalar>() - 0.5,
                rnd.sample01<scalar>() - 0.5, twoD ? 0 : rnd.sample01<scalar>() - 0.5)*h;

            scalarList w;
            REQUIRE(lsq.weights(s, d, w));
            REQUIRE(w.size() == d.size());
            scalar sum = 0;
            for (const scalar x : w) sum += x;
            CHECK(sum == Approx(1).margin(1e-12));

            const vector g(1.3, -2.1, twoD ? 0 : 0.7);
            scalarField f(d.size());
            forAll(d, i) f[i] = 4.2 + (g & d[i]);
            CHECK(interpolate(w, f) == Approx(4.2 + (g & s)).epsilon(1e-11));

            scalarField one(d.size(), 3.5);
            CHECK(interpolate(w, one) == Approx(3.5).epsilon(1e-12));
        }
    }
}


TEST_CASE("leastSquaresDonorWeights: second order on a smooth field", "[overset]")
{
    // Error of sin(x)cos(2y)exp(z) at a fixed offset in the donor cell,
    // stencils scaled by h: the error falls as h^2
    const leastSquaresDonorWeights lsq(Vector<label>(1, 1, 1));
    auto field = [](const point& p) { return std::sin(p.x())*std::cos(2*p.y())*std::exp(p.z()); };
    const point c(0.3, 0.2, 0.1);
    const vector offset(0.31, -0.22, 0.17);
    scalarList errors;
    for (const scalar h : {0.08, 0.04, 0.02, 0.01})
    {
        Random rnd(5);
        const pointField d = donorSet(c, h, rnd, false);
        const point s = c + h*offset;
        scalarList w;
        REQUIRE(lsq.weights(s, d, w));
        scalarField f(d.size());
        forAll(d, i) f[i] = field(d[i]);
        errors.append(mag(interpolate(w, f) - field(s)));
    }
    for (label i = 1; i < errors.size(); ++i)
    {
        const scalar order = std::log2(errors[i - 1]/errors[i]);
        CHECK(order > 1.8);
        CHECK(order < 2.3);
    }
}


TEST_CASE("leastSquaresDonorWeights: bounded fallback on degenerate donors", "[overset]")
{
    const leastSquaresDonorWeights lsq(Vector<label>(1, 1, 1));
    const point s(0.5, 0.1, 0.0);
    scalarList w;

    // Collinear donors cannot fit a 3D gradient
    const pointField line({point(0, 0, 0), point(1, 0, 0), point(2, 0, 0), point(3, 0, 0), point(-1, 0, 0)});
    CHECK_FALSE(lsq.weights(s, line, w));
    scalar sum = 0;
    for (const scalar x : w)
    {
        CHECK(x >= 0);
        CHECK(x <= 1);
        sum += x;
    }
    CHECK(sum == Approx(1).margin(1e-14));

    // Fewer donors than unknowns
    const pointField two({point(0, 0, 0), point(1, 0, 0)});
    CHECK_FALSE(lsq.weights(s, two, w));
    CHECK(w.size() == 2);
    CHECK(w[0] + w[1] == Approx(1).margin(1e-14));
    // Inverse distance: the nearer donor weighs more, in proportion
    const scalar d0 = mag(s - two[0]), d1 = mag(s - two[1]);
    CHECK(w[0]/w[1] == Approx(d1/d0).epsilon(1e-12));

    // A donor at the sample takes all the weight
    leastSquaresDonorWeights::inverseDistance(point(1, 0, 0), two, w);
    CHECK(w[0] == 0);
    CHECK(w[1] == 1);

    // A far extrapolation (sample far outside the donors) is refused
    const pointField box({point(0,0,0), point(1,0,0), point(0,1,0), point(0,0,1), point(1,1,1)});
    CHECK_FALSE(lsq.weights(point(20, 20, 20), box, w));
    for (const scalar x : w)
    {
        CHECK(x >= 0);
        CHECK(x <= 1);
    }
}
