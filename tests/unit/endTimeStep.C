/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    endTimeStep: the last one or two steps of an adjustable-step run land
    exactly on the end time, never longer than the step chosen; earlier
    steps are kept; a Courant-limited run that would stop half a step short
    of endTime ends on it, and its last period completes in cycleAverager.
\*---------------------------------------------------------------------------*/

#include <catch2/catch.hpp>
#include "endTimeStep.H"
#include "cycleAverager.H"
#include "scalarList.H"

#include <cmath>

using namespace Foam;

TEST_CASE("endTimeStep: one or two steps to the end time", "[endTimeStep]")
{
    const scalar dt = 0.004;
    // More than two steps away: the chosen step
    CHECK(endTimeStep::step(0.0081, dt) == dt);
    CHECK(endTimeStep::step(1, dt) == dt);
    // Between one and two steps: two equal steps of at most dt
    CHECK(endTimeStep::step(0.006, dt) == Approx(0.003).epsilon(1e-15));
    CHECK(endTimeStep::step(0.008, dt) == Approx(0.004).epsilon(1e-15));
    // At most one step: the remaining time itself
    CHECK(endTimeStep::step(0.0034, dt) == 0.0034);
    CHECK(endTimeStep::step(0.00034, dt) == 0.00034);
    // A remaining time a rounding above one step is one step
    CHECK(endTimeStep::step(dt*(1 + 1e-12), dt) == dt*(1 + 1e-12));
    // At or past the end: the chosen step
    CHECK(endTimeStep::step(0, dt) == dt);
    CHECK(endTimeStep::step(-1e-3, dt) == dt);
}


TEST_CASE("endTimeStep: a run ending on a period boundary completes it", "[endTimeStep]")
{
    // Steps of 0.0068 from t = 0.00366 (a restart off the grid): v1912
    // stops at the first time within half a step of endTime = 10 periods
    // of T = 1, 0.00034 short of it without the landing step
    const scalar period = 1, endTime = 10, dt = 0.0068;
    const scalarList one({1});
    for (const bool landing : {false, true})
    {
        cycleAverager averager(period, 1);
        scalar t = 0.00366, step = dt;
        label completed = 0;
        completed += averager.add(t, one).size();
        while (t < endTime - 0.5*step)
        {
            step = landing ? endTimeStep::step(endTime - t, dt) : dt;
            CHECK(step <= dt);
            t += step;
            completed += averager.add(t, one).size();
        }
        INFO("landing " << landing << ", last time " << t);
        if (landing)
        {
            CHECK(std::abs(t - endTime) < 1e-12);
            CHECK(completed == 9);
        }
        else
        {
            CHECK(t < endTime - 1e-4);
            CHECK(completed == 8);
        }
    }
}


// ************************************************************************* //
