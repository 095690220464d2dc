/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    followingBackground: the projector onto the followed directions (exact
    for one direction, the span of non-orthogonal ones, symmetric and
    idempotent), bad 'followDirections'; the body translations it follows:
    the surge body's displacement along its direction, the free sixDoF
    body's centre of mass on the exact parabola of a constant force.
\*---------------------------------------------------------------------------*/

#include <catch2/catch.hpp>
#include "testSupport.H"
#include "followingBackground.H"

using namespace Foam;

namespace
{

tensor projector(const List<vector>& d, const vector& n = Zero)
{
    return followingBackground::projector(d, swimTest::dict(""), n);
}

}


TEST_CASE("followingBackground: one direction, the translation along it", "[followingBackground]")
{
    const tensor P = projector(List<vector>({vector(-1, 0, 0)}));
    CHECK(P == tensor(1, 0, 0, 0, 0, 0, 0, 0, 0));
    CHECK((P & vector(3, 4, 5)) == vector(3, 0, 0));

    // an oblique direction: the component along it, to round-off
    const vector e = vector(1, 2, 0)/Foam::sqrt(5.0);
    const tensor Q = projector(List<vector>({vector(2, 4, 0)}));
    const vector T(0.3, -1.2, 0.7);
    CHECK(mag((Q & T) - (T & e)*e) < 1e-15);
}


TEST_CASE("followingBackground: the span of non-orthogonal directions", "[followingBackground]")
{
    const tensor P = projector(List<vector>({vector(1, 0, 0), vector(1, 1, 0)}));
    CHECK(mag(P - tensor(1, 0, 0, 0, 1, 0, 0, 0, 0)) < 1e-15);
    CHECK(mag((P & vector(3, 4, 5)) - vector(3, 4, 0)) < 1e-15);

    // a generic plane: symmetric, idempotent, trace 2, its normal removed
    const List<vector> d({vector(1, 2, 3), vector(-2, 0.5, 1)});
    const tensor Q = projector(d);
    const vector n = (d[0] ^ d[1])/mag(d[0] ^ d[1]);
    CHECK(mag(Q - Q.T()) < 1e-15);
    CHECK(mag((Q & Q) - Q) < 1e-15);
    CHECK(tr(Q) == Approx(2).epsilon(1e-15));
    CHECK(mag(Q & n) < 1e-15);
    CHECK(mag((Q & d[1]) - d[1]) < 1e-15);

    // three independent directions: everything is followed
    CHECK
    (
        mag
        (
            projector
            (
                List<vector>({vector(1, 1, 0), vector(0, 1, 1), vector(1, 0, 1)})
            ) - tensor::I
        ) < 1e-15
    );
}


TEST_CASE("followingBackground: bad followDirections", "[followingBackground]")
{
    CHECK_THAT
    (
        swimTest::fatalMessage([]{ projector(List<vector>()); }),
        Catch::Contains("'followDirections'") && Catch::Contains("empty")
    );
    CHECK_THAT
    (
        swimTest::fatalMessage([]{ projector(List<vector>({vector(1, 0, 0), vector::zero})); }),
        Catch::Contains("'followDirections'") && Catch::Contains("zero")
    );
    CHECK_THAT
    (
        swimTest::fatalMessage
        (
            []{ projector(List<vector>({vector(1, 0, 0), vector(-2, 0, 0)})); }
        ),
        Catch::Contains("'followDirections'") && Catch::Contains("independent")
    );
    // a 2D mesh in the x-y plane: no following along z
    CHECK_THAT
    (
        swimTest::fatalMessage
        (
            []{ projector(List<vector>({vector(1, 0, 0.1)}), vector(0, 0, 1)); }
        ),
        Catch::Contains("'followDirections'") && Catch::Contains("plane")
    );
    CHECK(projector(List<vector>({vector(1, 1, 0)}), vector(0, 0, 1)).xx() == Approx(0.5));
}


TEST_CASE("followingBackground: the body translations it follows", "[followingBackground][bodyMotion]")
{
    // A towed body: the translation is its position along its direction
    auto towed = swimTest::body
    (
        "body { type prescribed; speed constant 0.5; direction (-1 0 0); }"
    );
    towed->update(2, 0.1, Zero, Zero, true);
    CHECK(towed->translation() == vector(-1, 0, 0)*towed->position());
    CHECK(towed->position() == Approx(1).epsilon(1e-14));

    // A free sixDoF body under a constant force from rest (and at the
    // force's acceleration): the centre of mass on the exact parabola, in
    // all directions, not only along the swimming direction
    const vector F(-3, 1, 0);
    auto free = swimTest::body
    (
        "body { type sixDoF; mass 2; centreOfMass (0.5 0.1 0);"
        " momentOfInertia (0.2 0.3 0.4); solver { type Newmark; }"
        " coupling { tolerance 1e-12; maxIterations 50; }"
        " acceleration (-1.5 0.5 0); }"
    );
    const scalar dt = 0.01;
    for (label n = 1; n <= 100; ++n)
    {
        swimTest::runTime().setDeltaT(dt);
        free->update(n*dt, dt, F, point(0.5, 0.1, 0) ^ F, true);
    }
    const vector x = 0.5*(F/2.0)*sqr(100*dt);
    CHECK(mag(free->translation() - x) < 1e-12);
    CHECK(free->position() == Approx(x & vector(-1, 0, 0)).epsilon(1e-12));
}


// ************************************************************************* //
