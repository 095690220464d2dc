/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    bodyDivergenceCheck: a surge body of mass 1 kg under a force F has the
    acceleration F/m; above maxAcceleration, or with a non-finite force or
    moment, the check stops with the time, the acceleration, the force, the
    likely cause and the remedy; below it, or with a larger bound, it passes.
\*---------------------------------------------------------------------------*/

#include <catch2/catch.hpp>
#include "testSupport.H"
#include "bodyDivergenceCheck.H"
#include <limits>

using namespace Foam;

namespace
{

//- A surge body of 1 kg along (-1 0 0) after one step under the force F
autoPtr<bodyMotion> pushed(const scalar F)
{
    auto b = swimTest::body
    (
        "body { type surge; mass 1;"
        " coupling { initialRelaxation 0.5; tolerance 1e-12; maxIterations 5; } }"
    );
    b->update(0.1, 0.1, vector(-F, 0, 0), Zero, true);
    return b;
}

}


TEST_CASE("bodyDivergenceCheck: bound and finiteness", "[bodyDivergenceCheck]")
{
    const bodyDivergenceCheck byDefault(swimTest::dict(""));
    CHECK(byDefault.maxAcceleration() == bodyDivergenceCheck::defaultMaxAcceleration);

    // a = F/m exactly after the first step from rest
    auto slow = pushed(900);
    REQUIRE(slow->acceleration() == Approx(900).epsilon(1e-14));
    CHECK(byDefault.ok(*slow, vector(-900, 0, 0), Zero));
    CHECK_NOTHROW(byDefault.check(*slow, vector(-900, 0, 0), Zero, 0.1, "test"));

    auto fast = pushed(2e3);
    CHECK_FALSE(byDefault.ok(*fast, vector(-2e3, 0, 0), Zero));
    const std::string msg = swimTest::fatalMessage([&]
    {
        byDefault.check(*fast, vector(-2e3, 0, 0), Zero, 0.1, "test");
    });
    CHECK(msg.find("diverges at time 0.1") != std::string::npos);
    CHECK(msg.find("body acceleration 2000") != std::string::npos);
    CHECK(msg.find("fluid force (-2000 0 0)") != std::string::npos);
    CHECK(msg.find("explicitly") != std::string::npos);
    CHECK(msg.find("overSwimFoam") != std::string::npos);
    CHECK(msg.find("maxAcceleration") != std::string::npos);

    // A larger bound accepts the same body
    const bodyDivergenceCheck loose(swimTest::dict("maxAcceleration 1e4;"));
    CHECK(loose.ok(*fast, vector(-2e3, 0, 0), Zero));

    // A non-finite load stops also a body that does not move
    const scalar nan = std::numeric_limits<scalar>::quiet_NaN();
    const scalar inf = std::numeric_limits<scalar>::infinity();
    auto still = swimTest::body("");
    CHECK(byDefault.ok(*still, vector(1, 2, 3), vector(4, 5, 6)));
    CHECK_FALSE(byDefault.ok(*still, vector(nan, 0, 0), Zero));
    CHECK_FALSE(byDefault.ok(*still, Zero, vector(0, 0, inf)));

    CHECK(swimTest::fatalMessage([]{ bodyDivergenceCheck(swimTest::dict("maxAcceleration 0;")); })
        .find("Keyword 'maxAcceleration'") != std::string::npos);
}
