/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    heavePitch: rigid motion, closed-form heave and pitch, analytic velocity,
    bad input.
\*---------------------------------------------------------------------------*/

#include <catch2/catch.hpp>
#include "testSupport.H"
#include "mathematicalConstants.H"

using namespace Foam;
using constant::mathematical::pi;

static const std::string foil =
    "type heavePitch; frequency 2; chord 1; heaveAmplitude 0.25;"
    "pitchAmplitude 20; phase 90; pitchAxis 0.25;";

TEST_CASE("heavePitch: pitch axis follows the heave, body stays rigid", "[heavePitch]")
{
    auto k = swimTest::model(foil);
    // No travelling wave: the base class's answer
    CHECK(k->waveSpeed() == 0);
    const pointField X({point(0.25, 0, 0), point(0, 0.03, 0), point(1, -0.01, 0)});
    const scalar t = 0.1;
    const pointField x(X + k->displacement(X, t));

    // Pitch axis: pure heave h0 sin(wt)
    const scalar w = 2*pi*2;
    CHECK(x[0].x() == Approx(0.25).margin(1e-14));
    CHECK(x[0].y() == Approx(0.25*std::sin(w*t)).epsilon(1e-13));

    // Rigid: distances preserved
    CHECK(mag(x[1] - x[2]) == Approx(mag(X[1] - X[2])).epsilon(1e-13));

    // Pitch angle of the chord line through the axis
    const vector c = x[2] - x[0];
    const vector c0 = X[2] - X[0];
    const scalar angle = std::atan2(c.y(), c.x()) - std::atan2(c0.y(), c0.x());
    CHECK(angle == Approx(20*pi/180*std::sin(w*t + pi/2)).epsilon(1e-12));
}

TEST_CASE("heavePitch: analytic velocity equals the time derivative", "[heavePitch]")
{
    auto k = swimTest::model(foil + "ramp { type cosine; duration 0.7; }");
    const pointField X({point(0, 0, 0), point(1, 0.02, 0.5), point(0.5, -0.1, 0)});
    for (const scalar t : {0.05, 0.31, 0.9})
    {
        vectorField d, v;
        k->evaluate(X, t, d, v);
        const vectorField vFD(swimTest::fdVelocity(*k, X, t, 1e-5));
        CHECK(swimTest::maxDiff(v, vFD) < 1e-7*max(mag(v)));
    }
}

TEST_CASE("heavePitch: bad input names the keyword", "[heavePitch][input]")
{
    const std::string msg = swimTest::fatalMessage([]
    {
        swimTest::model
        (
            "type heavePitch; frequency 1; chord 1; heaveAmplitude 0.1;"
            "pitchAmplitude 95;"
        );
    });
    CHECK(msg.find("pitchAmplitude") != std::string::npos);
    CHECK(msg.find("[0, 90)") != std::string::npos);

    const std::string msgF = swimTest::fatalMessage([]
    {
        swimTest::model
        (
            "type heavePitch; frequency -1; chord 1; heaveAmplitude 0.1;"
            "pitchAmplitude 5;"
        );
    });
    CHECK(msgF.find("frequency") != std::string::npos);

    const std::string msgT = swimTest::fatalMessage([]
    {
        swimTest::model("type noSuchModel; frequency 1;");
    });
    CHECK(msgT.find("heavePitch") != std::string::npos);
}
