/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    bodyMotion sixDoF (OpenFOAM's sixDoFRigidBodyMotion): a free body under
    a constant force follows the exact parabola; constrained to surge it
    follows swimFoam's own surge body (Newmark, beta 1/4, gamma 1/2) under
    the same force history; the moment about the origin is handed over as
    the torque about the centre of rotation; a body spinning about a
    principal axis carries points (and reports its rotation) by the
    closed-form rotation; the state
    round trip restarts exactly, coupling iterations (quasiNewton with and
    without reused pairs, relaxation) included; bad input.
\*---------------------------------------------------------------------------*/

#include <catch2/catch.hpp>
#include "testSupport.H"
#include "sixDoFBody.H"

using namespace Foam;

using swimTest::body;

namespace
{

const std::string rigid =
    "mass 2; centreOfMass (0.5 0.1 0); momentOfInertia (0.2 0.3 0.4);"
    " solver { type Newmark; }"
    " coupling { tolerance 1e-12; maxIterations 50; }";

//- Largest relative difference of two states' entries
scalar stateDifference(const bodyMotion& a, const bodyMotion& b)
{
    OStringStream osa, osb;
    a.writeState(osa);
    b.writeState(osb);
    const dictionary da(IStringStream(osa.str())());
    const dictionary db(IStringStream(osb.str())());
    scalar diff = 0;
    for (const word key : {"centreOfRotation", "velocity", "acceleration"})
    {
        const vector va(da.get<vector>(key));
        const vector vb(db.get<vector>(key));
        diff = max(diff, mag(va - vb)/max(mag(va), SMALL));
    }
    diff = max
    (
        diff,
        mag(da.get<tensor>("orientation") - db.get<tensor>("orientation"))
    );
    return diff;
}

}

TEST_CASE("bodyMotion sixDoF: constant force, exact parabola", "[bodyMotion][sixDoF]")
{
    // Starting at the force's acceleration, Newmark is exact for it
    const vector F(-3, 1, 0);
    const vector a = F/2.0;
    auto b = body
    (
        "body { type sixDoF; " + rigid + " velocity (-0.2 0 0);"
        " acceleration (-1.5 0.5 0); }"
    );
    CHECK(b->hasState());
    const scalar dt = 0.01;
    pointField p(1, point(0.5, 0.1, 0));
    for (label n = 1; n <= 200; ++n)
    {
        swimTest::runTime().setDeltaT(dt);
        b->update(n*dt, dt, F, point(0.5, 0.1, 0) ^ F, true);
    }
    const scalar t = 200*dt;
    const vector x = vector(-0.2, 0, 0)*t + 0.5*a*t*t;
    CHECK(b->position() == Approx(x & vector(-1, 0, 0)).epsilon(1e-12));
    CHECK(b->speed() == Approx((-0.2 + a.x()*t)*(-1)).epsilon(1e-12));
    CHECK(b->acceleration() == Approx(-a.x()).epsilon(1e-12));
    // a force through the centre of mass does not turn the body
    b->place(p);
    CHECK(mag(p[0] - (point(0.5, 0.1, 0) + x)) < 1e-12);
}

TEST_CASE("bodyMotion sixDoF: constrained to surge, matches the surge body", "[bodyMotion][sixDoF]")
{
    auto six = body
    (
        "body { type sixDoF; " + rigid +
        " constraints { surge { sixDoFRigidBodyMotionConstraint line;"
        " direction (1 0 0); } fixedOrientation {"
        " sixDoFRigidBodyMotionConstraint orientation; } } }"
    );
    auto surge = body
    (
        "body { type surge; mass 2;"
        " coupling { initialRelaxation 0.5; tolerance 1e-12;"
        " maxIterations 50; } }"
    );
    const scalar dt = 0.02;
    for (label n = 1; n <= 150; ++n)
    {
        const scalar t = n*dt;
        // the body's own force history, lateral part and moment constrained
        const vector F(-std::sin(3*t) - 0.5, 2*std::cos(t), 0);
        six->update(t, dt, F, vector(0, 0, 1), true);
        surge->update(t, dt, F, Zero, true);
    }
    INFO("sixDoF x = " << six->position() << ", surge x = " << surge->position());
    CHECK(six->position() == Approx(surge->position()).epsilon(1e-12));
    CHECK(six->speed() == Approx(surge->speed()).epsilon(1e-12));
    const auto& motion = refCast<const bodyMotions::sixDoFBody>(six()).motion();
    CHECK(mag(motion.centreOfRotation().y() - 0.1) < 1e-15);
    CHECK(mag(motion.orientation() - tensor::I) < 1e-15);
}

TEST_CASE("bodyMotion sixDoF: moment about the origin becomes the torque about the centre", "[bodyMotion][sixDoF]")
{
    auto b = body("body { type sixDoF; " + rigid + " }");
    // a force at r from the centre of mass: moment about the origin
    const point c(0.5, 0.1, 0);
    const vector r(0.3, 0, 0);
    const vector F(0, 2, 0);
    b->update(0.01, 0.01, F, (c + r) ^ F, true);
    const auto& motion = refCast<const bodyMotions::sixDoFBody>(b()).motion();
    CHECK(mag(motion.state().tau() - (r ^ F)) < 1e-15);
}

TEST_CASE("bodyMotion sixDoF: steady spin carries points by the closed-form rotation", "[bodyMotion][sixDoF]")
{
    // Torque-free rotation about the principal z axis: omega = pi_z/I_z
    const scalar Iz = 0.4, pz = 0.8;
    auto b = body
    (
        "body { type sixDoF; " + rigid + " angularMomentum (0 0 0.8); }"
    );
    const scalar dt = 0.005;
    const label steps = 400;
    for (label n = 1; n <= steps; ++n)
    {
        b->update(n*dt, dt, Zero, Zero, true);
    }
    const scalar angle = pz/Iz*steps*dt;
    const point c(0.5, 0.1, 0);
    const vector r(0.2, -0.1, 0.05);
    pointField p(1, c + r);
    b->place(p);
    const vector expected
    (
        std::cos(angle)*r.x() - std::sin(angle)*r.y(),
        std::sin(angle)*r.x() + std::cos(angle)*r.y(),
        r.z()
    );
    const scalar error = mag(p[0] - c - expected);
    INFO("rotated by " << angle << " rad: |error| = " << error);
    CHECK(error < 1e-12);
    const tensor Rz
    (
        std::cos(angle), -std::sin(angle), 0,
        std::sin(angle), std::cos(angle), 0,
        0, 0, 1
    );
    CHECK(mag(b->rotation() - Rz) < 1e-12);
}

TEST_CASE("bodyMotion sixDoF: state round trip restarts exactly", "[bodyMotion][sixDoF][restart]")
{
    // The quasiNewton coupling (default) with and without reused secant
    // pairs (written with the state), and the relaxation
    const std::string text = GENERATE
    (
        std::string("body { type sixDoF; " + rigid + " accelerationRelaxation 0.7; }"),
        std::string
        (
            "body { type sixDoF; mass 2; centreOfMass (0.5 0.1 0);"
            " momentOfInertia (0.2 0.3 0.4); solver { type Newmark; }"
            " accelerationRelaxation 0.7;"
            " coupling { tolerance 1e-12; maxIterations 50; reuse 2; } }"
        ),
        std::string
        (
            "body { type sixDoF; mass 2; centreOfMass (0.5 0.1 0);"
            " momentOfInertia (0.2 0.3 0.4); solver { type Newmark; }"
            " accelerationRelaxation 0.7;"
            " coupling { tolerance 1e-12; maxIterations 50; method relaxation; } }"
        )
    );
    INFO(text);
    auto force = [](const scalar t)
    {
        return vector(-std::cos(2*t), 0.3*std::sin(t), 0.1);
    };
    auto moment = [](const scalar t)
    {
        return vector(0.01*t, -0.02, 0.05*std::cos(t));
    };
    auto run = [&](bodyMotion& b, const label from, const label to)
    {
        const scalar dt = 0.01;
        for (label n = from; n <= to; ++n)
        {
            b.update(n*dt, dt, force(n*dt), moment(n*dt), true);
            for (label k = 1; k <= 3; ++k)
            {
                // coupling iterations with a force that depends on the trial
                b.update
                (
                    n*dt, dt, force(n*dt) - 0.1*b.acceleration()*vector(1, 0, 0),
                    moment(n*dt), false
                );
            }
        }
    };
    auto straight = body(text);
    run(straight(), 1, 40);

    auto first = body(text);
    run(first(), 1, 20);
    swimTest::runTime().setTime(0.2, 20);
    OStringStream os;
    first->writeState(os);
    auto restarted = body(text);
    restarted->readState(dictionary(IStringStream(os.str())()), 0.2);
    run(restarted(), 21, 40);

    const scalar diff = stateDifference(straight(), restarted());
    INFO("largest relative state difference " << diff);
    CHECK(diff <= 1e-14);
    CHECK(straight->couplingIterations() == 3);
}

TEST_CASE("bodyMotion sixDoF: bad input names the keyword", "[bodyMotion][sixDoF]")
{
    const std::string base =
        "centreOfMass (0 0 0); coupling { tolerance 1e-6; maxIterations 5; }";
    CHECK_THAT
    (
        swimTest::fatalMessage([&]{ body("body { type sixDoF; mass 0;"
            " momentOfInertia (1 1 1); solver { type Newmark; } " + base + " }"); }),
        Catch::Contains("'mass'")
    );
    CHECK_THAT
    (
        swimTest::fatalMessage([&]{ body("body { type sixDoF; mass 1;"
            " momentOfInertia (1 0 1); solver { type Newmark; } " + base + " }"); }),
        Catch::Contains("'momentOfInertia'")
    );
    CHECK_THAT
    (
        swimTest::fatalMessage([&]{ body("body { type sixDoF; mass 1;"
            " momentOfInertia (1 1 1); " + base + " }"); }),
        Catch::Contains("'solver'")
    );
    CHECK_THAT
    (
        swimTest::fatalMessage([&]{ body("body { type sixDoF; mass 1;"
            " momentOfInertia (1 1 1); solver { type Newmark; }"
            " accelerationRelaxation 1.5; " + base + " }"); }),
        Catch::Contains("'accelerationRelaxation'")
    );
}
