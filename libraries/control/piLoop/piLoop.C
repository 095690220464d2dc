/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "piLoop.H"
#include "kinematicsInput.H"

#include <limits>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::piLoop::piLoop
(
    const scalar kp,
    const scalar ki,
    const scalar min,
    const scalar max,
    const scalar u0
)
:
    kp_(kp),
    ki_(ki),
    min_(min),
    max_(max),
    u0_(u0),
    integral_(0)
{}


Foam::piLoop::piLoop(const checkedDict& dict, const scalar u0)
:
    piLoop
    (
        dict.get<scalar>("kp"),
        dict.get<scalar>("ki"),
        dict.get<scalar>("min"),
        dict.get<scalar>("max"),
        u0
    )
{
    if (kp_*ki_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Keywords 'kp' " << kp_ << " and 'ki' " << ki_
            << " in dictionary " << dict.name() << ": need the same sign"
            << " (the sign of both sets which way the input acts)"
            << exit(FatalIOError);
    }
    if (!(min_ < max_))
    {
        FatalIOErrorInFunction(dict)
            << "Keywords 'min' " << min_ << " and 'max' " << max_
            << " in dictionary " << dict.name() << ": need min < max"
            << exit(FatalIOError);
    }
    if (u0_ < min_ || u0_ > max_)
    {
        FatalIOErrorInFunction(dict)
            << "The controlled input starts at " << u0_ << ", outside the"
            << " limits ['min', 'max'] = [" << min_ << ", " << max_
            << "] of dictionary " << dict.name() << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::piLoop::update
(
    const scalar e,
    const scalar dt,
    const scalar feed
)
{
    const scalar unclamped = u0_ + kp_*e + integral_ + feed;
    const scalar u = Foam::min(Foam::max(unclamped, min_), max_);

    // Conditional integration: no integration that drives a saturated
    // output further beyond its limit
    const bool windsUp =
        (unclamped > max_ && ki_*e > 0) || (unclamped < min_ && ki_*e < 0);
    if (!windsUp)
    {
        integral_ += ki_*e*dt;
    }
    return u;
}


void Foam::piLoop::writeState(Ostream& os, const word& name) const
{
    const auto oldPrecision =
        os.precision(std::numeric_limits<scalar>::max_digits10);
    os.writeEntry(name, integral_);
    os.precision(oldPrecision);
}


void Foam::piLoop::readState(const dictionary& dict, const word& name)
{
    integral_ = dict.get<scalar>(name);
}


// ************************************************************************* //
