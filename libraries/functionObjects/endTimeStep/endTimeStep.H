/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::endTimeStep

Description
    The time step that lands an adjustable-step run exactly on its end
    time.

    v1912's Time stops the run at the first time within half a step of
    endTime (Time::run) and adjusts the step only to land on write times
    (writeControl adjustable). A run restarted from a time off the grid of
    its write interval then writes, and ends, off the grid too: its last
    step may stop short of endTime by up to half a step, and the kinematic
    period ending at endTime is never completed.

    With r the time remaining to endTime and dt the step the solver and
    Time chose: when the remaining time takes at most two steps of dt, the
    step becomes r/n, n = 1 or 2 the fewest steps of at most dt that cover
    r; otherwise dt is kept. The step is never longer than the one chosen
    (the Courant limit holds), the last one or two steps are shortened by
    at most half, and every earlier step is left as it was. A remaining
    time within 1e-9 of a step counts as one step.

Usage
    \verbatim
    const scalar dt = endTimeStep::step(endTime - t, deltaT);
    \endverbatim

SourceFiles
    endTimeStep.C

\*---------------------------------------------------------------------------*/

#ifndef endTimeStep_H
#define endTimeStep_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class endTimeStep
{
public:

    // Static Member Functions

        //- The step from the time remaining to endTime and the step chosen
        //  (both in s; a remaining time <= 0 keeps the step)
        static scalar step(const scalar remaining, const scalar deltaT);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
