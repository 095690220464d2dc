/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "headingPI.H"
#include "mathematicalConstants.H"
#include "unitConversion.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace swimControllers
{
    defineTypeNameAndDebug(headingPI, 0);
    addToRunTimeSelectionTable(swimController, headingPI, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::swimControllers::headingPI::headingPI
(
    const checkedDict& dict,
    const controlledGait& gait,
    const Time&
)
:
    piController(dict, gait, gait.nominal().bias),
    yaw_(dict.function1<scalar>("yaw")),
    kd_(dict.getOrDefault<scalar>("kd", 0))
{
    const scalar kp = pi_.kp();
    if (!std::isfinite(kd_) || kd_*kp < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'kd' " << kd_ << " in dictionary " << dict.name()
            << ": needs the sign of 'kp' (" << kp << ") or 0 (the rate"
            << " term opposes the turn the gains drive)"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::swimControllers::headingPI::wrap(const scalar angle)
{
    using constant::mathematical::pi;
    using constant::mathematical::twoPi;
    scalar a = std::fmod(angle + pi, twoPi);
    if (a <= 0)
    {
        a += twoPi;
    }
    return a - pi;
}


Foam::controlledGait::inputs Foam::swimControllers::headingPI::update
(
    const swimObservation& obs,
    const scalar dt
)
{
    const scalar e = wrap(degToRad(yaw_->value(obs.time)) - obs.yaw);

    controlledGait::inputs target = gait_.target();
    target.bias = pi_.update(e, dt, -kd_*obs.yawRate);
    return target;
}



// ************************************************************************* //
