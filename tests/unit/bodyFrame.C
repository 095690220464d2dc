/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    Body frame and start-up ramp shared by every model: a rotated, shifted
    frame maps the deformation to the expected global axes; ramp values and
    rates against their closed forms; frame input errors.
\*---------------------------------------------------------------------------*/

#include <catch2/catch.hpp>
#include "testSupport.H"
#include "mathematicalConstants.H"

using namespace Foam;
using constant::mathematical::pi;

TEST_CASE("bodyFrame: a rotated frame maps heave to its lateral axis", "[bodyFrame]")
{
    // xi along +y, zeta along +z: eta = zeta ^ xi = -x
    auto k = swimTest::model
    (
        "type heavePitch; frequency 1; chord 1; heaveAmplitude 0.1;"
        "pitchAmplitude 10; pitchAxis 0.5;"
        "origin (2 3 4); longitudinal (0 1 0); vertical (0 0 1);"
    );
    const pointField X({point(2, 3.5, 4), point(2.1, 4, 4.5)});
    const scalar t = 0.2;
    vectorField d, v;
    k->evaluate(X, t, d, v);

    const scalar h = 0.1*std::sin(2*pi*t);
    CHECK(d[0].x() == Approx(-h).epsilon(1e-13));
    CHECK(d[0].y() == Approx(0).margin(1e-15));
    CHECK(d[0].z() == Approx(0).margin(1e-15));

    // Rigid: distance between the two points preserved
    CHECK(mag((X[1] + d[1]) - (X[0] + d[0])) == Approx(mag(X[1] - X[0])).epsilon(1e-13));
    CHECK(k->frame().lateral().x() == Approx(-1).epsilon(1e-15));
}

TEST_CASE("bodyFrame: bad axes are rejected naming the keywords", "[bodyFrame][input]")
{
    const std::string zero = swimTest::fatalMessage([]
    {
        swimTest::model
        (
            "type heavePitch; frequency 1; chord 1; heaveAmplitude 0;"
            "pitchAmplitude 1; longitudinal (0 0 0);"
        );
    });
    CHECK(zero.find("longitudinal") != std::string::npos);

    const std::string skew = swimTest::fatalMessage([]
    {
        swimTest::model
        (
            "type heavePitch; frequency 1; chord 1; heaveAmplitude 0;"
            "pitchAmplitude 1; longitudinal (1 0 0); vertical (1 0 1);"
        );
    });
    CHECK(skew.find("perpendicular") != std::string::npos);
}

TEST_CASE("startupRamp: values and rates of the three shapes", "[ramp]")
{
    const std::string base =
        "type heavePitch; frequency 1; chord 1; heaveAmplitude 1;"
        "pitchAmplitude 0;";
    auto none = swimTest::model(base);
    auto rational = swimTest::model(base + "ramp { type rational; rate 10; }");
    auto cosine = swimTest::model(base + "ramp { type cosine; duration 0.5; }");

    for (const scalar t : {0.0, 0.01, 0.2, 0.49, 0.5, 3.0})
    {
        CHECK(none->ramp().value(t) == 1);
        CHECK(none->ramp().rate(t) == 0);

        CHECK(rational->ramp().value(t) == Approx(1 - 1/(1 + 10*t)).margin(1e-15));
        if (t > 0)
        {
            CHECK(rational->ramp().rate(t) == Approx(10/std::pow(1 + 10*t, 2)).epsilon(1e-14));
        }

        const scalar rc = t < 0.5 ? 0.5*(1 - std::cos(pi*t/0.5)) : 1.0;
        const scalar rcDot = t < 0.5 ? 0.5*pi/0.5*std::sin(pi*t/0.5) : 0.0;
        CHECK(cosine->ramp().value(t) == Approx(rc).margin(1e-15));
        CHECK(cosine->ramp().rate(t) == Approx(rcDot).margin(1e-13));
    }

    // The ramp scales the amplitude: heave at t is r(t) h0 sin(wt)
    const pointField X(1, point(0, 0, 0));
    const scalar t = 0.1;
    CHECK(rational->displacement(X, t)()[0].y() == Approx((1 - 1/(1 + 10*t))*std::sin(2*pi*t)).epsilon(1e-13));

    const std::string bad = swimTest::fatalMessage([&]
    {
        swimTest::model(base + "ramp { type rational; rate -1; }");
    });
    CHECK(bad.find("rate") != std::string::npos);
    const std::string badType = swimTest::fatalMessage([&]
    {
        swimTest::model(base + "ramp { type linear; }");
    });
    CHECK(badType.find("cosine") != std::string::npos);

    // A given ramp without its type, or as a bare word, is no ramp at all
    // (an impulsive start): refused, naming the keyword
    for (const std::string ramp : {"ramp cosine;", "ramp { duration 1; }"})
    {
        const std::string msg = swimTest::fatalMessage([&]
        {
            swimTest::model(base + ramp);
        });
        INFO(ramp);
        CHECK(msg.find("Keyword 'ramp'") != std::string::npos);
        CHECK(msg.find("type") != std::string::npos);
    }
}
