/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    bodyMotion modes: fixed never moves, prescribed follows its Function1,
    surge under a constant force follows the closed-form start and parabola and a tethered
    surge body settles at F/k; the strong-coupling iterations converge to
    the solution of the combined (body + added) mass; restart of the state;
    bad input.
\*---------------------------------------------------------------------------*/

#include <catch2/catch.hpp>
#include "testSupport.H"
#include "bodyMotion.H"

using namespace Foam;

using swimTest::body;

namespace
{

//- A force F along the bodies' swimming direction (-1 0 0)
vector along(const scalar F)
{
    return vector(-F, 0, 0);
}

const std::string coupling =
    "coupling { initialRelaxation 0.5; tolerance 1e-12; maxIterations 50; }";

}

TEST_CASE("bodyMotion fixed: never moves, default without a body entry", "[bodyMotion]")
{
    auto b = body("");
    CHECK(b->type() == "fixed");
    for (label i = 1; i <= 10; ++i)
    {
        b->update(0.1*i, 0.1, along(123.0*i), Zero, true);
        CHECK(b->position() == 0);
        CHECK(b->speed() == 0);
        CHECK(mag(b->displacement()) == 0);
    }
    CHECK(!b->hasState());
    // Tethered (the base class answers for every body type)
    CHECK(b->tethered());
    CHECK_FALSE(body("body { type prescribed; speed constant 1; }")->tethered());
    CHECK_FALSE(body("body { type surge; mass 1; " + coupling + " }")->tethered());
}

TEST_CASE("bodyMotion prescribed: follows its Function1", "[bodyMotion]")
{
    // U(t) = 0.2 + 0.3 t: x = 0.2 t + 0.15 t^2
    auto b = body
    (
        "body { type prescribed; speed polynomial ((0.2 0) (0.3 1)); }"
    );
    for (const scalar t : {0.1, 0.7, 2.5})
    {
        b->update(t, 0.1, along(0), Zero, true);
        CHECK(b->speed() == Approx(0.2 + 0.3*t).epsilon(1e-15));
        CHECK(b->position() == Approx(0.2*t + 0.15*t*t).epsilon(1e-14));
        CHECK(b->acceleration() == Approx(0.3).epsilon(1e-6));
        CHECK(b->displacement().x() == Approx(-b->position()).epsilon(1e-15));
    }
}

TEST_CASE("bodyMotion prescribed: a table speed at the start time", "[bodyMotion]")
{
    auto b = body
    (
        "body { type prescribed; speed table ((0 0) (1 0.5) (2 0.5)); }"
    );
    b->update(0, 0.1, along(0), Zero, true);
    CHECK(b->position() == 0);
    b->update(1.5, 0.1, along(0), Zero, true);
    CHECK(b->position() == Approx(0.25 + 0.25).epsilon(1e-14));
}

TEST_CASE("bodyMotion surge: constant force after the start-up step", "[bodyMotion]")
{
    // Starting unaccelerated, the first step averages a = 0 and F/m; from
    // then on the trapezoidal rule is exact for constant acceleration
    auto b = body("body { type surge; mass 2; " + coupling + " }");
    const scalar F = 3, dt = 0.01, a = F/2;
    for (label n = 1; n <= 200; ++n)
    {
        b->update(n*dt, dt, along(F), Zero, true);
    }
    const scalar t = 200*dt;
    const scalar v1 = 0.5*dt*a, x1 = 0.25*dt*dt*a;
    CHECK(b->acceleration() == Approx(a).epsilon(1e-14));
    CHECK(b->speed() == Approx(a*(t - 0.5*dt)).epsilon(1e-12));
    CHECK(b->position() == Approx(x1 + v1*(t - dt) + 0.5*a*sqr(t - dt)).epsilon(1e-12));
}

TEST_CASE("bodyMotion surge: mass from volume and density", "[bodyMotion]")
{
    auto b = body("body { type surge; volume 0.5; density 4; " + coupling + " }");
    b->update(0.1, 0.1, along(2), Zero, true);
    b->update(0.2, 0.1, along(2), Zero, true);
    CHECK(b->acceleration() == Approx(1).epsilon(1e-14));
}

TEST_CASE("bodyMotion surge: tethered spring-damper settles at F/k", "[bodyMotion]")
{
    auto b = body
    (
        "body { type surge; mass 1; restraints { tether { type linearSpringDamper;"
        " stiffness 40; damping 4; } } " + coupling + " }"
    );
    const scalar F = 2, dt = 0.01;
    for (label n = 1; n <= 3000; ++n)
    {
        b->update(n*dt, dt, along(F), Zero, true);
    }
    CHECK(b->position() == Approx(F/40).epsilon(1e-9));
    CHECK(mag(b->speed()) < 1e-9);
}

TEST_CASE("bodyMotion surge: coupling iterations converge with added mass", "[bodyMotion][coupling]")
{
    // Fluid force of an added mass ma: F = T - ma a. The iterated body of
    // mass m must move as the body of mass m + ma under T. ma = 10 m is
    // where plain (explicit) iteration diverges.
    const scalar m = 0.1, ma = 1, T = 0.5, dt = 0.01;
    auto b = body("body { type surge; mass 0.1; " + coupling + " }");
    auto ref = body("body { type surge; mass 1.1; " + coupling + " }");

    label maxIterations = 0;
    for (label n = 1; n <= 50; ++n)
    {
        const scalar t = n*dt;
        b->update(t, dt, along(T - ma*b->acceleration()), Zero, true);
        while (!b->converged() && b->couplingIterations() < 50)
        {
            b->update(t, dt, along(T - ma*b->acceleration()), Zero, false);
        }
        maxIterations = max(maxIterations, b->couplingIterations());
        ref->update(t, dt, along(T), Zero, true);
        REQUIRE(b->converged());
    }
    INFO("coupling iterations per step at most " << maxIterations);
    CHECK(maxIterations <= 10);
    CHECK(b->speed() == Approx(ref->speed()).epsilon(1e-8));
    CHECK(b->acceleration() == Approx(T/(m + ma)).epsilon(1e-8));
}

TEST_CASE("bodyMotion surge: coupling stops at maxIterations", "[bodyMotion][coupling]")
{
    auto b = body
    (
        "body { type surge; mass 0.1; coupling { initialRelaxation 0.01;"
        " tolerance 1e-14; maxIterations 3; } }"
    );
    b->update(0.01, 0.01, along(1), Zero, true);
    for (label k = 0; k < 10; ++k)
    {
        b->update(0.01, 0.01, along(1 - 100*b->acceleration()), Zero, false);
    }
    CHECK(b->couplingIterations() == 3);
    CHECK(!b->converged());
}

TEST_CASE("bodyMotion surge: state round trip restarts exactly", "[bodyMotion][restart]")
{
    const std::string spec =
        "body { type surge; mass 1; restraints { d { type quadraticDrag;"
        " rho 1000; Cd 0.8; area 0.01; } } " + coupling + " }";
    auto straight = body(spec);
    auto first = body(spec);
    const scalar dt = 0.005;
    auto force = [](const scalar t) { return 5 + std::sin(7*t); };

    for (label n = 1; n <= 100; ++n)
    {
        straight->update(n*dt, dt, along(force(n*dt)), Zero, true);
        if (n <= 50)
        {
            first->update(n*dt, dt, along(force(n*dt)), Zero, true);
        }
    }

    OStringStream os;
    first->writeState(os);
    auto restarted = body(spec);
    restarted->readState(swimTest::dict(os.str()), 50*dt);
    for (label n = 51; n <= 100; ++n)
    {
        restarted->update(n*dt, dt, along(force(n*dt)), Zero, true);
    }
    CHECK(restarted->position() == straight->position());
    CHECK(restarted->speed() == straight->speed());
    CHECK(restarted->acceleration() == straight->acceleration());

    // A state of another time is refused
    const std::string msg = swimTest::fatalMessage([&]
    {
        body(spec)->readState(swimTest::dict(os.str()), 0.3);
    });
    CHECK(msg.find("restarts at") != std::string::npos);
}

TEST_CASE("bodyMotion: bad input names the keyword", "[bodyMotion][input]")
{
    CHECK(swimTest::fatalMessage([]{ body("body { type spinning; }"); })
        .find("surge") != std::string::npos);
    CHECK(swimTest::fatalMessage([&]{ body("body { type surge; mass 0; " + coupling + " }"); })
        .find("mass") != std::string::npos);
    CHECK(swimTest::fatalMessage([&]{ body("body { type surge; mass -3; " + coupling + " }"); })
        .find("mass") != std::string::npos);
    CHECK(swimTest::fatalMessage([&]
    {
        body("body { type surge; mass 1; restraints { t { type linearSpringDamper; } } " + coupling + " }");
    }).find("stiffness") != std::string::npos);
    CHECK(swimTest::fatalMessage([&]{ body("body { type surge; volume 1; " + coupling + " }"); })
        .find("density") != std::string::npos);
    CHECK(swimTest::fatalMessage([]{ body("body { type prescribed; }"); })
        .find("speed") != std::string::npos);

    // A speed that is not finite during the run, 1/t at the test time
    // database's start t = 0, is refused, naming the entry
    CHECK(swimTest::fatalMessage([]{ body("body { type prescribed; speed polynomial ((1 -1)); }"); })
        .find("Keyword 'speed'") != std::string::npos);

    // Two masses are ambiguous, none is missing
    for
    (
        const std::string masses
      : {"mass 2; volume 1; density 3;", "mass 2; volume 1;", "mass 2; density 3;", ""}
    )
    {
        const std::string msg = swimTest::fatalMessage([&]
        {
            body("body { type surge; " + masses + coupling + " }");
        });
        INFO(masses);
        CHECK(msg.find("'mass'") != std::string::npos);
        CHECK((msg.find("'volume'") != std::string::npos || msg.find("'density'") != std::string::npos));
    }
}
