/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    planarMotionCheck: a kinematics frame or swimming direction that moves
    a 2D mesh's body along its empty direction is refused, naming the axis,
    the empty direction and the entry to change; in-plane frames pass.
\*---------------------------------------------------------------------------*/

#include <catch2/catch.hpp>
#include "testSupport.H"
#include "planarMotionCheck.H"

using namespace Foam;

// v1912's overPimpleDyMFoam/cylinder: a 2D mesh in the x-z plane, y empty
static const std::string heave =
    "type heavePitch; frequency 1; chord 1; heaveAmplitude 0.2;"
    "pitchAmplitude 0; longitudinal (1 0 0);";

static const pointField block({point(-0.5, 0, -0.5), point(0.5, 0, 0.5)});

TEST_CASE("planarMotionCheck: heave along the empty direction is refused", "[planarMotionCheck][input]")
{
    // vertical (0 0 1): eta = zeta ^ xi = (0 1 0), the empty direction
    auto k = swimTest::model(heave + "vertical (0 0 1);");
    const planarMotionCheck check(vector(0, 1, 0));
    const std::string msg = swimTest::fatalMessage([&]
    {
        check.checkKinematics(*k, block, 0);
    });
    CHECK(msg.find("empty direction (0 1 0)") != std::string::npos);
    CHECK(msg.find("lateral axis eta is along the empty direction") != std::string::npos);
    CHECK(msg.find("keyword 'vertical'") != std::string::npos);
    CHECK(msg.find("vertical (0 1 0)") != std::string::npos);
    CHECK(msg.find("testDict") != std::string::npos);
}

TEST_CASE("planarMotionCheck: the corrected frame and the x-y default pass", "[planarMotionCheck]")
{
    // The fix the message gives: vertical (0 1 0), heave along eta = (0 0 -1)
    auto k = swimTest::model(heave + "vertical (0 1 0);");
    CHECK(swimTest::fatalMessage([&]
    {
        planarMotionCheck(vector(0, -1, 0)).checkKinematics(*k, block, 0.3);
    }).empty());
    CHECK(mag(k->displacement(block, 0.25)()[0] - vector(0, 0, -0.2)) < 1e-15);

    // swimFoam's 2D tutorials: x-y plane, z empty, default frame
    auto xy = swimTest::model(heave);
    CHECK(swimTest::fatalMessage([&]
    {
        planarMotionCheck(vector(0, 0, 1)).checkKinematics(*xy, block, 0);
    }).empty());
}

TEST_CASE("planarMotionCheck: a longitudinal axis along the empty direction is refused", "[planarMotionCheck][input]")
{
    // Pitch about zeta rotates xi = (0 1 0) out of the x-z plane
    auto k = swimTest::model
    (
        "type heavePitch; frequency 1; chord 1; heaveAmplitude 0;"
        "pitchAmplitude 10; longitudinal (0 1 0); vertical (0 0 1);"
    );
    const std::string msg = swimTest::fatalMessage([&]
    {
        planarMotionCheck(vector(0, 1, 0))
            .checkKinematics(*k, pointField({point(0, 1, 0)}), 0);
    });
    CHECK(msg.find("longitudinal axis xi is along the empty direction") != std::string::npos);
    CHECK(msg.find("keyword 'longitudinal'") != std::string::npos);
}

TEST_CASE("planarMotionCheck: a still body and an in-plane direction pass, an out-of-plane direction is refused", "[planarMotionCheck][input]")
{
    auto still = swimTest::model
    (
        "type heavePitch; frequency 1; chord 1; heaveAmplitude 0;"
        "pitchAmplitude 0;"
    );
    const planarMotionCheck check(vector(0, 1, 0));
    CHECK(swimTest::fatalMessage([&]
    {
        check.checkKinematics(*still, block, 0);
    }).empty());

    const dictionary coeffs(swimTest::dict("body { type surge; }"));
    CHECK(swimTest::fatalMessage([&]
    {
        check.checkDirection(vector(-1, 0, 0), coeffs);
    }).empty());
    const std::string msg = swimTest::fatalMessage([&]
    {
        check.checkDirection(vector(-1, 1, 0), coeffs);
    });
    CHECK(msg.find("keyword 'direction'") != std::string::npos);
    CHECK(msg.find("empty direction (0 1 0)") != std::string::npos);
}
